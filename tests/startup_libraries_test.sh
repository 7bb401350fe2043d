#!/usr/bin/env bash
# Proves that the otslam program does not load OpenCV's image codecs or video I/O, nor libcamera,
# when it starts (they come as modules, loaded by the commands that read photos or open a camera),
# and prints how many shared libraries it does load.
# Usage: startup_libraries_test.sh OTSLAM_BINARY
set -u
libraries=$(ldd "$1") || { echo "FAIL: ldd $1"; exit 1; }
if hits=$(grep -E 'opencv_(imgcodecs|videoio)|libgdal|libgst|libavcodec|libcamera|liblttng' <<<"$libraries"); then
  echo "FAIL: $1 loads at start:"
  echo "$hits"
  exit 1
fi
echo "ok: $(wc -l <<<"$libraries") shared libraries at start, no image codecs, video I/O or libcamera"
