#include "sim/procedural_texture.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <numbers>

namespace otslam::sim {
namespace {

using Lattice = AlbedoGrid::Lattice;
using Axis = AlbedoGrid::Axis;

// splitmix64's finaliser: a well-mixed 64-bit hash.
std::uint64_t Mix(std::uint64_t z) {
  z += 0x9e3779b97f4a7c15ull;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

// Uniform in [0, 1) for an integer lattice point.
double Hash(std::int64_t i, std::int64_t j, std::uint64_t seed) {
  const std::uint64_t h = Mix(
      seed ^ Mix(static_cast<std::uint64_t>(i) ^ Mix(static_cast<std::uint64_t>(j) + 0x51ed27ull)));
  return static_cast<double>(h >> 11) * 0x1.0p-53;
}

// std::floor to an integer, the same value: without SSE4.1 (x86-64's baseline, which this build
// targets) std::floor is a call into libm, and baking calls it two to eight times per texel.
// Exact for |x| < 2^63 (a texture's lattice coordinates are far smaller).
std::int64_t Floor(double x) {
  const auto i = static_cast<std::int64_t>(x);  // toward zero
  return i - (x < static_cast<double>(i) ? 1 : 0);
}

// Hash again of the lattice point asked for last: a tile or a board spans a hundred texels and
// more, and baking asks for its hash at every one of them.
struct LastHash {
  double operator()(std::int64_t at_i, std::int64_t at_j, std::uint64_t of_seed) {
    if (!filled || at_i != i || at_j != j || of_seed != seed) {
      *this = {true, at_i, at_j, of_seed, Hash(at_i, at_j, of_seed)};
    }
    return value;
  }
  bool filled = false;
  std::int64_t i = 0, j = 0;
  std::uint64_t seed = 0;
  double value = 0.0;
};

double Fade(double t) { return t * t * (3.0 - 2.0 * t); }

Lattice LatticeOf(double x) {
  const std::int64_t i = Floor(x);
  return {i, Fade(x - static_cast<double>(i))};
}

// Value noise at lattice coordinates (x, y).
double Noise(const Lattice& x, const Lattice& y, std::uint64_t seed) {
  const std::int64_t i = x.cell, j = y.cell;
  // The four corners' hashes are most of a texture's baking (12 of splitmix's rounds per octave),
  // and neighbouring texels mostly fall in the same lattice cell: each cell's corners are kept in
  // a small cache, indexed by the cell and the seed, so they are hashed once per cell and stream
  // of noise instead of once per texel. The values are the same either way.
  struct Cell {
    std::int64_t i = 0, j = 0;
    std::uint64_t seed = 0;
    bool filled = false;
    double corners[4];
  };
  thread_local Cell cache[256];
  const std::uint64_t key = static_cast<std::uint64_t>(i) * 0x9e3779b97f4a7c15ull +
                            static_cast<std::uint64_t>(j) * 0xc2b2ae3d27d4eb4full +
                            seed * 0x165667b19e3779f9ull;
  Cell& cell = cache[key >> 56];  // the multiplicative hash's top 8 bits
  if (!cell.filled || cell.i != i || cell.j != j || cell.seed != seed) {
    cell = {
        i,
        j,
        seed,
        true,
        {Hash(i, j, seed), Hash(i + 1, j, seed), Hash(i, j + 1, seed), Hash(i + 1, j + 1, seed)}};
  }
  const double a = cell.corners[0], b = cell.corners[1], c = cell.corners[2], d = cell.corners[3];
  const double u = x.fade, v = y.fade;
  return (a + (b - a) * u) * (1.0 - v) + (c + (d - c) * u) * v;
}

// A fractal noise's three octaves of one coordinate: x, 2.03 x and 4.07 x on the lattice.
void OctavesOf(double x, Lattice (&octaves)[3]) {
  octaves[0] = LatticeOf(x);
  octaves[1] = LatticeOf(2.03 * x);
  octaves[2] = LatticeOf(4.07 * x);
}

// Three octaves of value noise, in [0, 1].
double Fractal(const Lattice (&x)[3], const Lattice (&y)[3], std::uint64_t seed) {
  return (4.0 * Noise(x[0], y[0], seed) + 2.0 * Noise(x[1], y[1], seed + 1) +
          Noise(x[2], y[2], seed + 2)) /
         7.0;
}

// Wood grain's three noises: their scales along a and across (b).
constexpr double kGrainA[3] = {0.5, 0.3, 0.8}, kGrainB[3] = {0.2, 0.002, 0.4};

// What each pattern below reads of one coordinate `v` (a when `along`, else b).
Axis AxisOf(const SurfaceTexture& texture, double v, bool along) {
  const double s = texture.scale_m;
  Axis axis;
  axis.value = v;
  switch (texture.pattern) {
    case SurfaceTexture::Pattern::kPlain:
      OctavesOf(v / 0.1, axis.octaves[0]);
      break;
    case SurfaceTexture::Pattern::kTiles:
      axis.cell = Floor(v / s);
      axis.offset = v - static_cast<double>(axis.cell) * s;
      OctavesOf(v / 0.04, axis.octaves[0]);
      break;
    case SurfaceTexture::Pattern::kPlanks:
      if (!along) {
        axis.cell = Floor(v / s);
        axis.offset = v - static_cast<double>(axis.cell) * s;
      }
      [[fallthrough]];  // and the wood grain's
    case SurfaceTexture::Pattern::kWood:
      for (int k = 0; k < 3; ++k) OctavesOf(v / (along ? kGrainA : kGrainB)[k], axis.octaves[k]);
      break;
    case SurfaceTexture::Pattern::kCardboard:
      if (along) axis.ripple = 0.25 * std::sin(2.0 * std::numbers::pi * v / s);
      OctavesOf(v / 0.08, axis.octaves[0]);
      axis.cell = Floor(v / 0.0015);
      break;
  }
  return axis;
}

// Brightness factor of each pattern around 1; `c` is the texture's contrast.
double Tiles(const Axis& a, const Axis& b, double side, double c, std::uint64_t seed) {
  thread_local LastHash tile_hash;
  const double grout = 0.004;  // m
  const double ea = a.offset, eb = b.offset;
  const bool in_grout = std::min({ea, eb, side - ea, side - eb}) < grout / 2;
  const double tile = 1.0 + c * (tile_hash(a.cell, b.cell, seed) - 0.5);
  const double mottle = 1.0 + c * (Fractal(a.octaves[0], b.octaves[0], seed + 7) - 0.5);
  return (in_grout ? 0.7 : tile) * mottle;
}

double WoodGrain(const Axis& a, const Axis& b, double spacing, double c, std::uint64_t seed) {
  // Grain lines run along a and waver slowly; stretched noise adds the fine streaks.
  const double drift = 3.0 * spacing * Fractal(a.octaves[0], b.octaves[0], seed);
  const double line = 0.5 + 0.5 * std::sin(2.0 * std::numbers::pi * (b.value + drift) / spacing);
  const double streak = Fractal(a.octaves[1], b.octaves[1], seed + 3);
  const double tone = Fractal(a.octaves[2], b.octaves[2], seed + 4);
  return 1.0 + c * (0.8 * (line * line - 0.5) + 0.8 * (streak - 0.5) + 0.8 * (tone - 0.5));
}

double Planks(const Axis& a, const Axis& b, double width, double c, std::uint64_t seed) {
  const std::int64_t r = b.cell;
  const double length = 1.2;  // m, boards staggered per row
  thread_local LastHash row_hash, board_hash;
  const double shifted = a.value + row_hash(r, 17, seed) * length;
  const std::int64_t board = Floor(shifted / length);
  const double eb = b.offset, ea = shifted - static_cast<double>(board) * length;
  if (std::min(eb, width - eb) < 0.0015 || std::min(ea, length - ea) < 0.0015) return 0.55;
  const double tone = 1.0 + 1.2 * c * (board_hash(r, board, seed + 5) - 0.5);
  return tone * WoodGrain(a, b, width / 9.0, 0.6 * c, seed + static_cast<std::uint64_t>(r));
}

double Cardboard(const Axis& a, const Axis& b, double c, std::uint64_t seed) {
  const double blotch = Fractal(a.octaves[0], b.octaves[0], seed) - 0.5;
  const double speckle = Hash(a.cell, b.cell, seed + 9) - 0.5;
  return 1.0 + c * (a.ripple + 1.2 * blotch + 0.5 * speckle);
}

Eigen::Vector3d AlbedoAt(const SurfaceTexture& texture, std::uint64_t seed, const Axis& a,
                         const Axis& b) {
  const double s = texture.scale_m, c = texture.contrast;
  double factor = 1.0;
  switch (texture.pattern) {
    case SurfaceTexture::Pattern::kPlain:
      factor = 1.0 + 0.3 * c * (Fractal(a.octaves[0], b.octaves[0], seed) - 0.5);
      break;
    case SurfaceTexture::Pattern::kTiles:
      factor = Tiles(a, b, s, c, seed);
      break;
    case SurfaceTexture::Pattern::kPlanks:
      factor = Planks(a, b, s, c, seed);
      break;
    case SurfaceTexture::Pattern::kWood:
      factor = WoodGrain(a, b, s, c, seed);
      break;
    case SurfaceTexture::Pattern::kCardboard:
      factor = Cardboard(a, b, c, seed);
      break;
  }
  return (texture.colour_rgb * factor).cwiseMax(0.0).cwiseMin(1.0);
}

}  // namespace

double ValueNoise(double x, double y, std::uint64_t seed) {
  return Noise(LatticeOf(x), LatticeOf(y), seed);
}

Eigen::Vector3d Albedo(const SurfaceTexture& texture, std::uint64_t seed,
                       const Eigen::Vector2d& ab) {
  return AlbedoAt(texture, seed, AxisOf(texture, ab.x(), true), AxisOf(texture, ab.y(), false));
}

AlbedoGrid::AlbedoGrid(const SurfaceTexture& texture, std::uint64_t seed, std::span<const double> a)
    : texture_(texture), seed_(seed) {
  columns_.reserve(a.size());
  for (const double v : a) columns_.push_back(AxisOf(texture, v, true));
}

void AlbedoGrid::Row(double b, std::span<Eigen::Vector3d> out) const {
  assert(out.size() == columns_.size());
  const Axis row = AxisOf(texture_, b, false);
  for (size_t i = 0; i < columns_.size(); ++i) out[i] = AlbedoAt(texture_, seed_, columns_[i], row);
}

}  // namespace otslam::sim
