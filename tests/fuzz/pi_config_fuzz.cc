// The Pi's pin config (hal/pi/pi_config): accepted only when valid (no line used twice, ranges
// held), otherwise an io::InputError.
#include "core/io/input_error.h"
#include "hal/pi/pi_config.h"
#include "tests/fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace otslam;
  pi::PiConfig config;
  try {
    config = pi::ParsePiConfig(fuzzing::AsText(data, size), "fuzz.yaml");
  } catch (const io::InputError&) {
    return 0;
  }
  FUZZ_CHECK(config.IsValid(nullptr));
  return 0;
}
