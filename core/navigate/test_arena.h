// Test data for core/navigate: the thesis arena's markers (worlds/thesis-arena.yaml) written out
// by hand in the world frame, taken as the map frame, so the core's tests need no simulator.
// The same room rendered and detected is tested in tests/navigate.
#pragma once

#include <vector>

#include "core/navigate/layout.h"

namespace otslam::navigate::testing {

// An upright marker 0.13 m above floor point (x, y), its face turned toward `facing_yaw`.
MapMarkerPose Marker(int key, int id, double x, double y, double facing_yaw);

// 2.0 x 1.2 m, ten wall markers (keys 0..9), two 0.2 m boxes centred at (0.7, 0.6) and
// (1.3, 0.6) with obstacle markers 2 (key 10: east box, west face), 3 (key 11: west box, east
// face) and 4 (key 12: west box, south face).
std::vector<MapMarkerPose> ThesisArena();

}  // namespace otslam::navigate::testing
