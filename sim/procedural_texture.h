// Procedural surface looks (tiles, planks, wood grain, cardboard) so that rendered photos have the
// texture of a real floor and real walls: the detector must find markers among edges and noise,
// not on flat grey. Every value comes from an integer hash of the seed and the position, so the
// same world file always gives the same pixels, on any machine.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <span>
#include <vector>

#include "sim/world.h"

namespace otslam::sim {

// Smooth value noise in [0, 1] over the plane, period-free, from a seed.
double ValueNoise(double x, double y, std::uint64_t seed);

// Albedo (r, g, b in 0..1) of a surface with `texture` at surface coordinates `ab` (metres):
// a runs along the surface (floor x, a wall's length, a box face's width), b across it (floor y,
// height). `seed` tells surfaces apart.
Eigen::Vector3d Albedo(const SurfaceTexture& texture, std::uint64_t seed,
                       const Eigen::Vector2d& ab);

// Albedo over a grid, row by row: Row(b, out) gives out[i] = Albedo(texture, seed, {a[i], b}),
// the same values. What each pattern computes from a alone (its lattice cells, fractions and
// fades, a ripple) is computed once per column, and from b alone once per row, instead of at
// every texel: baking asks for a patch's texels row by row.
class AlbedoGrid {
 public:
  AlbedoGrid(const SurfaceTexture& texture, std::uint64_t seed, std::span<const double> a);
  void Row(double b, std::span<Eigen::Vector3d> out) const;

  // One coordinate's floor and faded fraction on the noise lattice.
  struct Lattice {
    std::int64_t cell = 0;
    double fade = 0.0;
  };
  // What a pattern needs of one coordinate (along a or b); which fields hold what depends on
  // the pattern (procedural_texture.cc, AxisOf).
  struct Axis {
    double value = 0.0;       // the coordinate itself, metres
    std::int64_t cell = 0;    // a tile's, a plank row's or a speckle's index
    double offset = 0.0;      // the position within that tile or row
    double ripple = 0.0;      // cardboard's ridges
    Lattice octaves[3][3]{};  // up to three fractal noises, three octaves each
  };

 private:
  const SurfaceTexture& texture_;
  std::uint64_t seed_;
  std::vector<Axis> columns_;
};

}  // namespace otslam::sim
