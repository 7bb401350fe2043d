// Procedural surface looks (tiles, planks, wood grain, cardboard) so that rendered photos have the
// texture of a real floor and real walls: the detector must find markers among edges and noise,
// not on flat grey. Every value comes from an integer hash of the seed and the position, so the
// same world file always gives the same pixels, on any machine.
#pragma once

#include <Eigen/Core>
#include <cstdint>

#include "sim/world.h"

namespace otslam::sim {

// Smooth value noise in [0, 1] over the plane, period-free, from a seed.
double ValueNoise(double x, double y, std::uint64_t seed);

// Albedo (r, g, b in 0..1) of a surface with `texture` at surface coordinates `ab` (metres):
// a runs along the surface (floor x, a wall's length, a box face's width), b across it (floor y,
// height). `seed` tells surfaces apart.
Eigen::Vector3d Albedo(const SurfaceTexture& texture, std::uint64_t seed,
                       const Eigen::Vector2d& ab);

}  // namespace otslam::sim
