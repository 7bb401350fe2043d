// World files (sim/world_loader): any text either loads into a world the physics and the
// renderer can use, or is rejected with an io::InputError.
#include <cmath>

#include "sim/world_loader.h"
#include "tests/fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace otslam;
  sim::World world;
  try {
    world = sim::ParseWorld(io::YamlField::LoadString(fuzzing::AsText(data, size), "fuzz.yaml"));
  } catch (const io::InputError&) {
    return 0;
  }
  FUZZ_CHECK(world.walls.polygon.size() >= 3);
  FUZZ_CHECK(!world.markers.empty());
  for (const sim::Box& box : world.boxes) {
    for (const Eigen::Vector2d& corner : box.Footprint()) FUZZ_CHECK(world.IsInsideWalls(corner));
  }
  for (const sim::PlacedMarker& m : world.markers) {
    FUZZ_CHECK(m.id >= 1 && m.id <= 4);
    FUZZ_CHECK(m.side_m > 0 && std::isfinite(m.side_m));
    FUZZ_CHECK(m.T_world_marker.matrix().allFinite());
  }
  return 0;
}
