#include "sim/square_room.h"

namespace otslam::sim {

World MakeSquareRoom(const Eigen::Vector2d& min, const Eigen::Vector2d& max) {
  World world;
  world.name = "square room";
  world.file = "(built in code: square room)";
  world.walls.polygon = {min, {max.x(), min.y()}, max, {min.x(), max.y()}};
  return world;
}

}  // namespace otslam::sim
