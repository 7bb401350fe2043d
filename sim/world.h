// A simulated world: the arena's walls, the boxes, the markers stuck on them and the lighting,
// resolved from a world file (worlds/README.md documents the schema) into world-frame geometry
// (docs/conventions.md: x, y on the floor, z up, metres, radians).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cstdint>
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

  // Footprint corners in the world, counter-clockwise, starting at the box's (-x, -y) corner, so
  // that edge k runs from corner k to corner k+1: 0 is the -y face, 1 +x, 2 +y, 3 -x.
  std::array<Eigen::Vector2d, 4> Footprint() const;
};

struct PlacedMarker {
  int id = 1;            // the printed marker: 1..4 (Table 2.1)
  double side_m = 0.10;  // black square's side
  double quiet_zone_m = 0.025;
  std::string surface;  // where it sits, as written in the file ("wall 3", "box b1 +x")
  std::string name;     // optional label from the file ("P0"), for pictures and reports
  // Marker frame (centre of the black square; z into the surface) in the world frame.
  Eigen::Isometry3d T_world_marker = Eigen::Isometry3d::Identity();
};

// Light reaching a surface, as a fraction of what makes a white surface read full scale at gain 1.
struct Light {
  enum class Kind { kDirectional, kSpot };
  Kind kind = Kind::kDirectional;
  // Directional: the way the light travels (unit), e.g. (0, 0, -1) straight down.
  Eigen::Vector3d direction = Eigen::Vector3d(0.0, 0.0, -1.0);
  // Spot: where the lamp is and the point it aims at (world, metres).
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Vector3d aim = Eigen::Vector3d::Zero();
  double cone_half_angle_rad = 0.8;  // spot: full intensity inside
  double softness_rad = 0.3;         // spot: fades to zero over this much beyond the cone
  // Directional: irradiance on a surface facing the light. Spot: irradiance on the axis at 1 m
  // (falls with the square of the distance).
  double intensity = 0.5;
};

// A brightness gain that varies linearly across the floor (x, y) from `from` to `to` and stays
// constant beyond them: the uneven light under which the thesis saw detection fail.
struct BrightnessGradient {
  Eigen::Vector2d from = Eigen::Vector2d::Zero();
  Eigen::Vector2d to = Eigen::Vector2d(1.0, 0.0);
  double gain_from = 1.0;
  double gain_to = 1.0;

  double GainAt(const Eigen::Vector2d& floor_point) const;
};

struct Lighting {
  double ambient = 0.45;  // irradiance everywhere, on every surface
  std::vector<Light> lights;
  BrightnessGradient gradient;
  double background = 0.35;  // grey level (0..1) of what lies beyond and above the walls
};

// A procedural surface look, generated deterministically from the world's texture seed.
struct SurfaceTexture {
  enum class Pattern { kPlain, kTiles, kPlanks, kWood, kCardboard };
  Pattern pattern = Pattern::kPlain;
  Eigen::Vector3d colour_rgb = Eigen::Vector3d(0.7, 0.7, 0.7);  // mean albedo, 0..1 per channel
  double contrast = 0.1;  // relative amplitude of the pattern's brightness variation
  double scale_m = 0.3;   // the pattern's size: tile side, plank width, grain spacing
};

struct Textures {
  std::uint64_t seed = 1;
  SurfaceTexture floor{SurfaceTexture::Pattern::kTiles, Eigen::Vector3d(0.62, 0.6, 0.56), 0.1, 0.3};
  SurfaceTexture walls{SurfaceTexture::Pattern::kWood, Eigen::Vector3d(0.76, 0.63, 0.45), 0.15,
                       0.012};
  SurfaceTexture boxes{SurfaceTexture::Pattern::kCardboard, Eigen::Vector3d(0.66, 0.52, 0.36), 0.08,
                       0.008};
};

struct World {
  std::filesystem::path file;  // where it was loaded from, for messages
  std::string name;
  Walls walls;
  std::vector<Box> boxes;
  std::vector<PlacedMarker> markers;
  Lighting lighting;
  Textures textures;

  // True when `p` (floor, metres) lies strictly inside the walls' inner outline.
  bool IsInsideWalls(const Eigen::Vector2d& p) const;
};

}  // namespace otslam::sim
