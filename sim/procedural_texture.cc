#include "sim/procedural_texture.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace otslam::sim {
namespace {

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

// Three octaves of value noise, in [0, 1].
double Fractal(double x, double y, std::uint64_t seed) {
  return (4.0 * ValueNoise(x, y, seed) + 2.0 * ValueNoise(2.03 * x, 2.03 * y, seed + 1) +
          ValueNoise(4.07 * x, 4.07 * y, seed + 2)) /
         7.0;
}

// Brightness factor of each pattern around 1; `c` is the texture's contrast.
double Tiles(double a, double b, double side, double c, std::uint64_t seed) {
  thread_local LastHash tile_hash;
  const std::int64_t ia = Floor(a / side), ib = Floor(b / side);
  const double grout = 0.004;  // m
  const double ea = a - static_cast<double>(ia) * side, eb = b - static_cast<double>(ib) * side;
  const bool in_grout = std::min({ea, eb, side - ea, side - eb}) < grout / 2;
  const double tile = 1.0 + c * (tile_hash(ia, ib, seed) - 0.5);
  const double mottle = 1.0 + c * (Fractal(a / 0.04, b / 0.04, seed + 7) - 0.5);
  return (in_grout ? 0.7 : tile) * mottle;
}

double WoodGrain(double a, double b, double spacing, double c, std::uint64_t seed) {
  // Grain lines run along a and waver slowly; stretched noise adds the fine streaks.
  const double drift = 3.0 * spacing * Fractal(a / 0.5, b / 0.2, seed);
  const double line = 0.5 + 0.5 * std::sin(2.0 * std::numbers::pi * (b + drift) / spacing);
  const double streak = Fractal(a / 0.3, b / 0.002, seed + 3);
  const double tone = Fractal(a / 0.8, b / 0.4, seed + 4);
  return 1.0 + c * (0.8 * (line * line - 0.5) + 0.8 * (streak - 0.5) + 0.8 * (tone - 0.5));
}

double Planks(double a, double b, double width, double c, std::uint64_t seed) {
  const std::int64_t r = Floor(b / width);
  const double row = static_cast<double>(r);
  const double length = 1.2;  // m, boards staggered per row
  thread_local LastHash row_hash, board_hash;
  const double shifted = a + row_hash(r, 17, seed) * length;
  const std::int64_t board = Floor(shifted / length);
  const double eb = b - row * width, ea = shifted - static_cast<double>(board) * length;
  if (std::min(eb, width - eb) < 0.0015 || std::min(ea, length - ea) < 0.0015) return 0.55;
  const double tone = 1.0 + 1.2 * c * (board_hash(r, board, seed + 5) - 0.5);
  return tone * WoodGrain(a, b, width / 9.0, 0.6 * c, seed + static_cast<std::uint64_t>(r));
}

double Cardboard(double a, double b, double flute, double c, std::uint64_t seed) {
  const double ridges = 0.25 * std::sin(2.0 * std::numbers::pi * a / flute);
  const double blotch = Fractal(a / 0.08, b / 0.08, seed) - 0.5;
  const double speckle = Hash(Floor(a / 0.0015), Floor(b / 0.0015), seed + 9) - 0.5;
  return 1.0 + c * (ridges + 1.2 * blotch + 0.5 * speckle);
}

}  // namespace

double ValueNoise(double x, double y, std::uint64_t seed) {
  const std::int64_t i = Floor(x), j = Floor(y);
  const double u = Fade(x - static_cast<double>(i)), v = Fade(y - static_cast<double>(j));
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
  return (a + (b - a) * u) * (1.0 - v) + (c + (d - c) * u) * v;
}

Eigen::Vector3d Albedo(const SurfaceTexture& texture, std::uint64_t seed,
                       const Eigen::Vector2d& ab) {
  const double a = ab.x(), b = ab.y(), s = texture.scale_m, c = texture.contrast;
  double factor = 1.0;
  switch (texture.pattern) {
    case SurfaceTexture::Pattern::kPlain:
      factor = 1.0 + 0.3 * c * (Fractal(a / 0.1, b / 0.1, seed) - 0.5);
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
      factor = Cardboard(a, b, s, c, seed);
      break;
  }
  return (texture.colour_rgb * factor).cwiseMax(0.0).cwiseMin(1.0);
}

}  // namespace otslam::sim
