// A simulated world: the arena's walls, the boxes, the markers stuck on them and the lighting,
// resolved from a world file (worlds/README.md documents the schema) into world-frame geometry
// (docs/conventions.md: x, y on the floor, z up, metres, radians).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <filesystem>
#include <string>
#include <vector>

#include "core/geometry/pose2.h"

namespace otslam::sim {

struct Walls {
  // Inner outline of the arena, counter-clockwise, closed implicitly (last to first).
  std::vector<Eigen::Vector2d> polygon;
  double height_m = 0.30;
  double thickness_m = 0.02;
};

struct Box {
  std::string name;
  geometry::Pose2 pose;  // centre of the footprint and heading of its x side
  Eigen::Vector3d size_m = Eigen::Vector3d(0.2, 0.2, 0.2);  // along its x, y, and height
};

struct PlacedMarker {
  int id = 1;            // the printed marker: 1..4 (Table 2.1)
  double side_m = 0.10;  // black square's side
  double quiet_zone_m = 0.025;
  std::string surface;  // where it sits, as written in the file ("wall 3", "box b1 +x")
  // Marker frame (centre of the black square; z into the surface) in the world frame.
  Eigen::Isometry3d T_world_marker = Eigen::Isometry3d::Identity();
};

struct World {
  std::filesystem::path file;  // where it was loaded from, for messages
  std::string name;
  Walls walls;
  std::vector<Box> boxes;
  std::vector<PlacedMarker> markers;
  // Lighting, textures: added by the renderer's work (see worlds/README.md).

  // True when `p` (floor, metres) lies strictly inside the walls' inner outline.
  bool IsInsideWalls(const Eigen::Vector2d& p) const;
};

}  // namespace otslam::sim
