// What is in the robot's way, as flat shapes on the floor of the frame it navigates in: wall
// segments and box footprints. The map (markers only) says where walls and boxes are through the
// markers stuck on them, so LayoutFromMap rebuilds them the way the thesis draws its final map
// (Fig. 4.3: a wall along each wall marker's face, a box of known size behind each obstacle
// marker), joining the wall lines at their corners. The simulator's own world gives the true
// layout (sim/nav_layout.h). Metres, map frame M (docs/conventions.md).
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/map/map.h"

namespace otslam::navigate {

struct Segment {
  Eigen::Vector2d a = Eigen::Vector2d::Zero();
  Eigen::Vector2d b = Eigen::Vector2d::Zero();
};

struct Layout {
  std::vector<Segment> walls;
  std::vector<std::vector<Eigen::Vector2d>> boxes;  // convex footprints, counter-clockwise

  // Bounding box of every wall end and box corner; empty layouts give lo > hi.
  void Bounds(Eigen::Vector2d* lo, Eigen::Vector2d* hi) const;
};

struct LayoutOptions {
  int wall_marker_id = 1;  // thesis: the set P of wall markers
  // Wall markers on one wall: facings within this angle and faces within this distance of the
  // wall's line. The thesis arena's walls meet at right angles, so the gates can be wide.
  double same_wall_angle_rad = 20.0 * M_PI / 180.0;
  double same_wall_offset_m = 0.06;
  // A wall line runs past its outermost markers to where it meets a crossing wall line, if one
  // crosses within this distance; otherwise it stops this far past them.
  double wall_reach_m = 1.0;
  double wall_overhang_m = 0.30;
  // Obstacle markers sit in the middle of a box face; the box behind is a square of this side
  // (worlds/thesis-arena.yaml: 0.20 m boxes).
  double box_side_m = 0.20;
  bool IsValid(std::string* error) const;
};

struct MapMarkerPose {
  int key = 0;  // the map node's key
  int id = 1;
  Eigen::Isometry3d T_map_marker = Eigen::Isometry3d::Identity();
};
std::vector<MapMarkerPose> MarkersOf(const map::MarkerMap& map);

// Precondition: options.IsValid().
Layout LayoutFromMarkers(const std::vector<MapMarkerPose>& markers, const LayoutOptions& options);

// The square footprint behind an obstacle marker (its face in the middle of one side).
std::vector<Eigen::Vector2d> BoxBehindMarker(const Eigen::Isometry3d& T_map_marker, double side_m);

}  // namespace otslam::navigate
