// How much light reaches a point of the world, from the world file's lighting (worlds/README.md):
// ambient, directional lights and spots, all scaled by the brightness gradient across the floor.
// The renderer bakes this into the static surfaces' textures and evaluates it at the corners of
// markers and moving bodies; no shadows.
#pragma once

#include <Eigen/Core>

#include "sim/world.h"

namespace otslam::sim {

// Irradiance at `point` on a surface with outward unit `normal` (toward the viewer), in units
// where 1 makes a white surface read full scale at exposure 1.
double Irradiance(const Lighting& lighting, const Eigen::Vector3d& point,
                  const Eigen::Vector3d& normal);

}  // namespace otslam::sim
