// Route following against the real simulator: the map may lack an obstacle (here the east box
// was moved after mapping, into the route), and the robot must stop before it on the
// ultrasonic's word, without touching it, and say why.
#include "core/navigate/route_follower.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/navigate/navigate_options.h"
#include "tests/navigate/sim_rig.h"

namespace otslam {
namespace {

const std::filesystem::path kSource = OTSLAM_SOURCE_DIR;

TEST(RouteFollower, StopsBeforeAnObstacleTheMapLacks) {
  // The map is the arena as it was; in the world the east box now stands at (1.3, 0.3), on the
  // straight line from the start to the waypoint.
  testing::SimRig as_mapped(kSource / "worlds/thesis-arena.yaml");
  const navigate::MapView map = as_mapped.TrueMap();
  const geometry::Pose2 start{0.55, 0.30, 0.0};
  testing::SimRig rig(kSource / "worlds/thesis-arena-box-moved.yaml", start);
  const navigate::NavigateOptions options = navigate::LoadNavigateOptions(
      io::YamlField::LoadFile(kSource / "scenarios/navigate-sim.yaml"));
  navigate::RouteFollower follower(rig.robot(), rig.Detector(), map, nullptr, options.follow);
  const navigate::FollowResult result = follower.Follow(start, {{1.75, 0.30}}, std::nullopt);
  EXPECT_FALSE(result.reached);
  EXPECT_THAT(result.why, ::testing::HasSubstr("ultrasonic"));
  EXPECT_TRUE(rig.truth().collisions.empty());
  EXPECT_GT(result.advances, 0);  // it drove up to the box before stopping
  EXPECT_LT(rig.truth().pose.x, 1.2 - 0.05);
}

}  // namespace
}  // namespace otslam
