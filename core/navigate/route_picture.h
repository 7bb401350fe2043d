// The route as a person checks it, drawn on the occupancy grid from above in the map frame
// (x to the right, y up): obstacles black, the band the robot's centre must keep out of grey,
// the map's markers with their IDs, every planned path (thin blue, the first solid, replans
// dashed) with its waypoints, the trajectory the robot estimated at its stops (orange dots) and,
// from the simulator, the true one (green), the start and the goal. PNG, written atomically.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/geometry/pose2.h"
#include "core/navigate/layout.h"
#include "core/navigate/occupancy_grid.h"

namespace otslam::navigate {

struct RoutePicture {
  std::string title;
  std::vector<MapMarkerPose> markers;
  std::vector<std::vector<Eigen::Vector2d>> paths;      // planned, the first first
  std::vector<std::vector<Eigen::Vector2d>> waypoints;  // per path
  std::vector<geometry::Pose2> estimated;               // at the stops
  std::vector<geometry::Pose2> truth;                   // dense; empty: none
  std::optional<Eigen::Vector2d> goal;
  int pixels_per_metre = 400;
};

// Throws std::system_error when the file cannot be written.
void WriteRoutePicture(const OccupancyGrid& grid, const RoutePicture& picture,
                       const std::filesystem::path& png);

}  // namespace otslam::navigate
