// The simulated robot still does what scenarios/navigate-sim.yaml's motion tables say: a short,
// a middle and a long duration of each timed primitive, three runs each from rest on the open
// floor (as they were measured), land within 10 % (and at least 1 cm or 3 degrees) of the table.
// When the simulator's physics change, this says the tables must be measured again.
#include <gtest/gtest.h>

#include "core/navigate/navigate_options.h"
#include "tests/navigate/sim_rig.h"

namespace otslam {
namespace {

const std::filesystem::path kSource = OTSLAM_SOURCE_DIR;

TEST(NavigationMotionTables, TheSimulatedRobotMatchesTheConfig) {
  const navigate::NavigateOptions options = navigate::LoadNavigateOptions(
      io::YamlField::LoadFile(kSource / "scenarios/navigate-sim.yaml"));
  testing::SimRig rig(kSource / "worlds/open-floor.yaml");
  const auto check = [&](hal::Motion motion, const explore::MotionTable& table, double floor) {
    for (const explore::MotionTable::Row& row : {table.rows[1], table.rows[4], table.rows.back()}) {
      double sum = 0.0;
      for (int run = 0; run < 3; ++run) {
        rig.robot().PlaceRobot({0, 0, 0});
        ASSERT_TRUE(rig.robot().clock().WaitFor(hal::Seconds(0.5)).ok());  // at rest
        ASSERT_TRUE(rig.robot().drive().Run(motion, hal::Seconds(row.seconds)).ok());
        ASSERT_TRUE(rig.robot().clock().WaitFor(hal::Seconds(0.5)).ok());  // settle
        const geometry::Pose2 p = rig.robot().ground_truth().pose;
        const double yaw = motion == hal::Motion::kTurnRight ? -p.yaw : p.yaw;
        // Past a half turn the heading wraps: unwrap it by the table's sign.
        const double turned = yaw < -M_PI / 2 && row.amount > M_PI / 2 ? yaw + 2 * M_PI : yaw;
        sum += motion == hal::Motion::kForward ? p.x : turned;
      }
      EXPECT_NEAR(sum / 3, row.amount, std::max(floor, 0.1 * row.amount))
          << hal::MotionName(motion) << " for " << row.seconds << " s";
    }
  };
  check(hal::Motion::kForward, options.follow.look.tables.advance, 0.01);
  check(hal::Motion::kTurnLeft, options.follow.look.tables.turn, 3.0 * M_PI / 180);
  check(hal::Motion::kTurnRight, options.follow.look.tables.turn, 3.0 * M_PI / 180);
}

}  // namespace
}  // namespace otslam
