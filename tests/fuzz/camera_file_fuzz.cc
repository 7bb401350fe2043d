// Camera calibration files (core/camera/camera_model, written by otslam calibrate): OpenCV
// FileStorage YAML (read with yaml-cpp), loaded into a valid camera model or rejected with an
// io::InputError.
#include "core/camera/camera_model.h"
#include "core/io/input_error.h"
#include "tests/fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace otslam;
  static const fuzzing::ScratchFile file("camera.yaml");
  try {
    const camera::CameraModel model = camera::LoadCameraModel(file.Write(data, size));
    FUZZ_CHECK(model.IsValid(nullptr));
  } catch (const io::InputError&) {
  }
  return 0;
}
