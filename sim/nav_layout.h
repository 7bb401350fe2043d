// The simulated world as navigation sees a layout: its walls and boxes as floor shapes, its
// markers as a map in the world frame. Ground truth: for tests, for planning on the true room
// and for checking what the map-built layout got wrong; never for the robot's own decisions.
#pragma once

#include <vector>

#include "core/navigate/layout.h"
#include "sim/world.h"

namespace otslam::sim {

navigate::Layout LayoutOfWorld(const World& world);
// Keys are the markers' indices in world.markers.
std::vector<navigate::MapMarkerPose> MarkersOfWorld(const World& world);

}  // namespace otslam::sim
