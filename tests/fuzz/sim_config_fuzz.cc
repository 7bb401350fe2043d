// The `sim:` section of a scenario (sim/sim_config): read or rejected with an io::InputError.
#include <cmath>

#include "core/io/input_error.h"
#include "sim/sim_config.h"
#include "tests/fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace otslam;
  static const fuzzing::ScratchFile file("scenario.yaml");
  try {
    const sim::SimConfig config = sim::LoadSimConfig(file.Write(data, size));
    FUZZ_CHECK(std::isfinite(config.start.x) && std::isfinite(config.start.y) &&
               std::isfinite(config.start.yaw));
  } catch (const io::InputError&) {
  }
  return 0;
}
