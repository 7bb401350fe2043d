#include "sim/nav_layout.h"

namespace otslam::sim {

navigate::Layout LayoutOfWorld(const World& world) {
  navigate::Layout layout;
  const std::vector<Eigen::Vector2d>& outline = world.walls.polygon;
  for (size_t k = 0; k < outline.size(); ++k)
    layout.walls.push_back({outline[k], outline[(k + 1) % outline.size()]});
  for (const Box& box : world.boxes) {
    const std::array<Eigen::Vector2d, 4> corners = box.Footprint();
    layout.boxes.emplace_back(corners.begin(), corners.end());
  }
  return layout;
}

std::vector<navigate::MapMarkerPose> MarkersOfWorld(const World& world) {
  std::vector<navigate::MapMarkerPose> markers;
  for (size_t k = 0; k < world.markers.size(); ++k)
    markers.push_back({static_cast<int>(k), world.markers[k].id, world.markers[k].T_world_marker});
  return markers;
}

}  // namespace otslam::sim
