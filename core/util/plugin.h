// otslam's own plugin modules: shared objects built with the program and loaded only when a
// command needs them, so that what a simulated run never uses is never loaded. OpenCV's image
// codecs and video I/O alone bring about 190 shared libraries (GDAL, GStreamer, FFmpeg...), and
// loading and relocating them took a fifth of a whole thesis-test1 run.
//
// A module libotslam_<name>.so exports one C function, `otslam_<name>_api`, returning a pointer
// to a struct of function pointers declared in a header both sides include. Modules are looked
// for in <program's directory>/../lib/otslam (the installed layout, and tools/otslam in a build
// tree), then in the build tree's lib/otslam (tests and benchmarks run from elsewhere).
#pragma once

#include <string>

namespace otslam::util {

// The struct `otslam_<name>_api()` returns, loaded once per process; throws std::runtime_error
// naming the module and the places looked in when it cannot be loaded.
const void* PluginApi(const std::string& name);

}  // namespace otslam::util
