// Map files (core/map/map_file, docs/map-format.md): any text either loads into a map that
// writes back to the same document, or is rejected with an io::InputError.
#include "core/io/input_error.h"
#include "core/map/map_file.h"
#include "tests/fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace otslam;
  std::string written;
  try {
    written = map::MapToJson(map::MapFromJson(fuzzing::AsText(data, size), "fuzz.json"));
  } catch (const io::InputError&) {
    return 0;
  }
  // What a run saves, a resumed run reads back unchanged.
  FUZZ_CHECK(map::MapToJson(map::MapFromJson(written, "written.json")) == written);
  return 0;
}
