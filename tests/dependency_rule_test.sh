#!/usr/bin/env bash
# Proves the layering: core/ and the hal/ interfaces know nothing of Box2D, OSMesa/GL, libgpiod,
# libcamera, the simulator, the Pi backend or the tools, in their sources or in what they link.
set -u
src=$1
core_binary=$2
status=0

forbidden='#include *[<"](box2d/|GL/|gpiod|libcamera/|sim/|hal/pi/|hal/remote/|tools/)'
if hits=$(grep -rnE "$forbidden" "$src/core" $(ls "$src"/hal/*.h "$src"/hal/*.cc)); then
  echo "FAIL: the core or the HAL interfaces include a backend:"
  echo "$hits"
  status=1
fi

needed=$(readelf -d "$core_binary" | grep NEEDED)
if hits=$(echo "$needed" | grep -iE 'box2d|osmesa|libGL|gpiod|camera'); then
  echo "FAIL: $core_binary (core only) links a backend library:"
  echo "$hits"
  status=1
fi
[ $status = 0 ] && echo "ok: core and hal interfaces are free of backends ($(echo "$needed" | wc -l) libraries linked)"
exit $status
