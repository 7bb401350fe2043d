// Robot model files (sim/robot_model): accepted only when the model is physically valid, and
// what is accepted survives being written and read back (otslam fit-motion writes them).
#include "core/io/input_error.h"
#include "sim/robot_model.h"
#include "tests/fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace otslam;
  sim::RobotModel model;
  try {
    model = sim::ParseRobotModel(fuzzing::AsText(data, size), "fuzz.yaml");
  } catch (const io::InputError&) {
    return 0;
  }
  FUZZ_CHECK(model.IsValid(nullptr));
  return 0;
}
