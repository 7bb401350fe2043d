#include "sim/world.h"

#include <gtest/gtest.h>

namespace otslam::sim {
namespace {

TEST(World, InsideWallsOfAnLShapedRoom) {
  World world;
  world.walls.polygon = {{0, 0}, {4, 0}, {4, 1.5}, {2, 1.5}, {2, 3}, {0, 3}};
  EXPECT_TRUE(world.IsInsideWalls({1.0, 1.0}));
  EXPECT_TRUE(world.IsInsideWalls({1.0, 2.5}));
  EXPECT_FALSE(world.IsInsideWalls({3.0, 2.5}));  // the missing quarter
  EXPECT_FALSE(world.IsInsideWalls({-0.1, 1.0}));
}

}  // namespace
}  // namespace otslam::sim
