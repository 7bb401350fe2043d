// The kidnapped robot in the thesis arena, end to end: the simulated robot is put down at 10
// random poses, photographs with its rendered camera, turns and moves as LookAndRelocalise
// decides, and must find where it is within 5 cm and 5 degrees from at least 9 of them, and never
// be confidently wrong (issue 7's quality bar). The map is the world's own markers.
#include "core/navigate/look_around.h"

#include <gtest/gtest.h>

#include <cstdio>

#include "core/navigate/navigate_options.h"
#include "tests/navigate/sim_rig.h"

namespace otslam {
namespace {

const std::filesystem::path kSource = OTSLAM_SOURCE_DIR;

bool Correct(const geometry::Pose2& a, const geometry::Pose2& b) {
  return std::hypot(a.x - b.x, a.y - b.y) < 0.05 &&
         std::abs(geometry::WrapAngle(a.yaw - b.yaw)) < 5.0 * M_PI / 180.0;
}

TEST(LookAround, NineOfTenRandomPosesNeverConfidentlyWrong) {
  testing::SimRig rig(kSource / "worlds/thesis-arena.yaml");
  const navigate::MapView map = rig.TrueMap();
  const navigate::NavigateOptions options = navigate::LoadNavigateOptions(
      io::YamlField::LoadFile(kSource / "scenarios/navigate-sim.yaml"));
  const navigate::OccupancyGrid grid(map.layout, options.grid);
  std::mt19937 pick(2022);
  std::uniform_real_distribution<double> x(0.0, 2.0), y(0.0, 1.2), yaw(-M_PI, M_PI);
  int correct = 0, wrong = 0, refused = 0;
  for (int trial = 0; trial < 10; ++trial) {
    geometry::Pose2 start;
    do {
      start = {x(pick), y(pick), yaw(pick)};
    } while (!grid.SafeAt({start.x, start.y}));
    rig.robot().PlaceRobot(start);
    const size_t collisions = rig.robot().ground_truth().collisions.size();
    const navigate::LookResult look =
        navigate::LookAndRelocalise(rig.robot(), rig.Detector(), map, options.follow.look);
    ASSERT_TRUE(look.status.ok()) << look.status.ToString();
    const geometry::Pose2 truth = rig.robot().ground_truth().pose;
    for (size_t k = collisions; k < rig.robot().ground_truth().collisions.size(); ++k) {
      const sim::Collision& c = rig.robot().ground_truth().collisions[k];
      ADD_FAILURE() << "collided while looking: " << c.what << " at (" << c.point.x() << ", "
                    << c.point.y() << "), " << c.speed_mps << " m/s";
    }
    for (const std::string& line : look.log) std::printf("  %s\n", line.c_str());
    std::printf("pose %d from (%.2f, %.2f, %.0f deg), %d photos, %d half turns, %d moves: %s\n",
                trial, start.x, start.y, start.yaw * 180 / M_PI, look.photos, look.half_turns,
                look.moves, look.decision.why.c_str());
    const navigate::Candidate* chosen = look.decision.chosen();
    if (!chosen) {
      ++refused;
    } else if (Correct(chosen->pose, truth)) {
      ++correct;
    } else {
      ++wrong;
      ADD_FAILURE() << "confidently wrong: truth (" << truth.x << ", " << truth.y << ", "
                    << truth.yaw << ")";
    }
  }
  std::printf("correct %d, refused %d, wrong %d of 10\n", correct, refused, wrong);
  EXPECT_GE(correct, 9);
  EXPECT_EQ(wrong, 0);
}

}  // namespace
}  // namespace otslam
