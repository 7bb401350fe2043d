#include "core/optimise/optimised_file.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>

#include "core/map/synthetic_scene.h"

namespace otslam::optimise {
namespace {

// The file holds what the optimisation found, pose for pose, and names the photos it belongs to.
TEST(OptimisedFile, HoldsTheResultAndReadsBack) {
  const map::SyntheticScene scene = map::MakeScene(map::SceneOptions{});
  const map::MarkerMap built = map::BuildMap(scene);
  const OptimisedMap result = OptimiseJoint(built, scene.options.camera);
  const std::filesystem::path file = std::filesystem::path(::testing::TempDir()) /
                                     ("otslam_map_joint." + std::to_string(getpid()) + ".json");
  SaveOptimisedMap(file, result, built);
  std::ifstream in(file);
  const nlohmann::json j = nlohmann::json::parse(in);
  std::filesystem::remove(file);
  EXPECT_EQ(j["format"], "otslam-optimised-map");
  EXPECT_EQ(j["format_version"], kOptimisedMapFormatVersion);
  EXPECT_EQ(j["method"], "joint");
  EXPECT_EQ(j["summary"]["iterations"], result.summary.iterations);
  ASSERT_EQ(j["markers"].size(), result.markers.size());
  const OptimisedMarker& last = result.markers.back();
  const nlohmann::json& m = j["markers"].back();
  EXPECT_EQ(m["key"], last.key);
  for (int i = 0; i < 3; ++i) {
    EXPECT_DOUBLE_EQ(m["T_map_marker"]["t"][i].get<double>(), last.T_map_marker.translation()[i]);
  }
  EXPECT_DOUBLE_EQ(m["sigma_xy_m"][0].get<double>(), last.sigma_xy_m.x());
  ASSERT_EQ(j["robot"].size(), built.Photos().size());
  EXPECT_EQ(j["robot"].back()["photo"], built.Photos().back().number);
  EXPECT_DOUBLE_EQ(j["robot"].back()["robot"][2].get<double>(), result.robot.back().yaw);
}

}  // namespace
}  // namespace otslam::optimise
