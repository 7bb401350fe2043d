// The shortest safe path on the occupancy grid (A*, eight neighbours), reduced to the few
// waypoints a robot driven by timed turns and advances can follow: from each waypoint the next
// is the farthest point of the path still reachable in a straight, safe line. Cells close to
// obstacles cost more, so the path keeps off walls where the room allows it.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/navigate/occupancy_grid.h"

namespace otslam::navigate {

struct PlanOptions {
  // A step through a cell with clearance c < preferred_clearance_m costs
  // 1 + clearance_weight * (preferred - c) / preferred times its length.
  double preferred_clearance_m = 0.30;
  double clearance_weight = 2.0;
  // A straight leg between waypoints is at most this long (a long leg would be driven blind,
  // and the thesis re-localised at every stop anyway).
  double max_leg_m = 1.0;
  bool IsValid(std::string* error) const;
};

struct Plan {
  bool found = false;
  std::string why;                         // when not found
  std::vector<Eigen::Vector2d> path;       // cell centres from start to goal (start, goal exact)
  std::vector<Eigen::Vector2d> waypoints;  // after the start, ending at the goal
  double length_m = 0.0;                   // along the waypoints
};

// Precondition: options.IsValid(). A start in an unsafe cell (the robot stopped close to a
// wall) leaves by the nearest safe cell, which becomes the first waypoint; a goal in an unsafe
// cell is refused.
Plan PlanPath(const OccupancyGrid& grid, const Eigen::Vector2d& start, const Eigen::Vector2d& goal,
              const PlanOptions& options);

}  // namespace otslam::navigate
