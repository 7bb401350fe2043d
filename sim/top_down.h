// The ground-truth map of a world, drawn from above for people: the floor with a metric grid,
// walls, boxes, and each marker as a bar on its face with its label and an arrow the way it
// faces. Used by `otslam render --top` and beside the maps the robot builds.
#pragma once

#include <opencv2/core.hpp>

#include "sim/world.h"

namespace otslam::sim {

// BGR. World x to the right, world y up; `pixels_per_metre` sets the scale.
cv::Mat DrawTopDown(const World& world, double pixels_per_metre);

}  // namespace otslam::sim
