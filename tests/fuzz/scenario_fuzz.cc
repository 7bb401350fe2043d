// Scenario files (core/mission/scenario) with their inline exploration options
// (core/explore/explore_options): loaded or rejected with an io::InputError.
#include "core/io/input_error.h"
#include "core/mission/scenario.h"
#include "tests/fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace otslam;
  static const fuzzing::ScratchFile file("scenario.yaml");
  try {
    const mission::Scenario scenario = mission::LoadScenario(file.Write(data, size));
    std::string why;
    FUZZ_CHECK(scenario.explore.IsValid(&why));
  } catch (const io::InputError&) {
  }
  return 0;
}
