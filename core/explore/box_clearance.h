// Ours: how near the boxes the map knows of pass beside the robot's path. A box shows its
// obstacle marker on one face only, and the thesis's lateral adjust keeps clear only of markers
// in the photo: in the L-shaped room the robot drives north between the east wall and box b4,
// whose marked faces look away from it, and it passed the box's corner within 0.2-8 cm on every
// seed of 1-20 (touching it on seeds 14 and 19). The map placed the box's marker from the south
// wall, though: the box behind it (a square, the marker in the middle of one side, as
// navigate::LayoutFromMap draws it) is known wherever the robot stands.
#pragma once

#include <array>
#include <vector>

#include "core/geometry/pose2.h"
#include "core/localise/map_fix.h"

namespace otslam::explore {

struct BoxClearanceOptions {
  int wall_marker_id = 1;    // markers of other IDs are on boxes
  double box_side_m = 0.20;  // the square behind each obstacle marker
  double half_width_m = 0.08;
  double reach_m = 0.35;  // how far ahead of the robot's centre the path counts
};

// The least gap (metres) between the robot's left and right sides and the boxes behind the
// `known` obstacle markers, over the path from the robot's centre to reach_m straight ahead;
// infinity on a side no box comes near. Box parts within the robot's width ahead are left to
// the ultrasonic and the evasion.
std::array<double, 2> BoxGapsBesidePath(const geometry::Pose2& robot,
                                        const std::vector<localise::KnownMarker>& known,
                                        const BoxClearanceOptions& options);

}  // namespace otslam::explore
