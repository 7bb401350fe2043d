#!/usr/bin/env bash
# Proves the layering: core/ and the hal/ interfaces know nothing of Box2D, OSMesa/GL, libgpiod,
# libcamera, the simulator, the Pi or remote backends or the tools, neither in the headers they
# include nor in the libraries they link.
# Usage: dependency_rule_test.sh SOURCE_DIR LINKS_FILE
set -u
src=$1
links=$2
status=0

forbidden='#include *[<"](box2d/|GL/|gpiod|libcamera/|sim/|hal/pi/|hal/remote/|tools/)'
if hits=$(grep -rnE "$forbidden" "$src/core" "$src"/hal/*.h "$src"/hal/*.cc); then
  echo "FAIL: the core or the HAL interfaces include a backend:"
  echo "$hits"
  status=1
fi
if hits=$(grep -iE 'box2d|osmesa|PkgConfig::GL|OpenGL|gpiod|camera|otslam_sim|otslam_pi|otslam_remote' "$links"); then
  echo "FAIL: the core or the HAL links a backend:"
  echo "$hits"
  status=1
fi
[ $status = 0 ] && echo "ok: core and HAL interfaces are free of backends" && cat "$links"
exit $status
