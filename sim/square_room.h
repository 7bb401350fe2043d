// A bare rectangular room built in code: the open floor of the motion characterisation (the
// thesis measured its tables on an empty floor) and a fixture for physics tests.
#pragma once

#include <Eigen/Core>

#include "sim/world.h"

namespace otslam::sim {

// Walls along the rectangle [min, max] (metres), no boxes, no markers.
World MakeSquareRoom(const Eigen::Vector2d& min, const Eigen::Vector2d& max);

}  // namespace otslam::sim
