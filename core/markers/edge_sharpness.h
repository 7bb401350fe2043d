// How sharp a detected marker's square is in its photo. A photo smeared by motion (the robot
// still shaking, a long exposure) keeps the marker detectable, but its corners move along the
// smear by up to half its length, and a pose from them is off by as much as a few degrees: the
// map must not take such a view as a sharp one. The square's outer edges are a step from black
// to the white quiet zone; a smear of length L at angle phi to an edge's normal widens that step
// to about L |cos phi| pixels, so the widest of the four edges is at least L cos 45 deg whatever
// the smear's direction, while a sharp photo's edges are one to two pixels wide (the lens and
// the sensor's pixels).
#pragma once

#include <opencv2/core/mat.hpp>
#include <optional>

#include "core/markers/detection.h"

namespace otslam::markers {

// The width in pixels of the widest of the detection's four square edges: each edge's step
// (its dark-to-light rise over the steepest gradient, the width of a linear ramp of the same
// rise) is the median over profiles across it, at a few places along it. Nullopt when the
// detection is not of a known ID (1-4), or no edge could be measured (the square too small or
// at the photo's border). `grey` is 8-bit, one channel.
std::optional<double> WidestSquareEdgePx(const cv::Mat& grey, const MarkerDetection& detection);

}  // namespace otslam::markers
