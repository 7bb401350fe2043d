#include "sim/procedural_texture.h"

#include <gtest/gtest.h>

#include <cstring>
#include <vector>

namespace otslam::sim {
namespace {

using Pattern = SurfaceTexture::Pattern;

SurfaceTexture TextureOf(Pattern pattern, double scale_m) {
  SurfaceTexture t;
  t.pattern = pattern;
  t.colour_rgb = Eigen::Vector3d(0.6, 0.5, 0.4);
  t.contrast = 0.15;
  t.scale_m = scale_m;
  return t;
}

struct Case {
  Pattern pattern;
  double scale_m;
  std::uint64_t fnv;  // of the albedos' bytes over the grid below
};
// Made by session 13's Albedo (each texel on its own, before AlbedoGrid): the values a world's
// textures had then, which the photos of every earlier figure were drawn from.
constexpr Case kCases[] = {{Pattern::kPlain, 0.1, 0xee09ec27cf69f92full},
                           {Pattern::kTiles, 0.30, 0x1b0a8ad6bfede38dull},
                           {Pattern::kPlanks, 0.15, 0x1870d9bce8a0ff9cull},
                           {Pattern::kWood, 0.012, 0x9f5c9834b76ccc25ull},
                           {Pattern::kCardboard, 0.008, 0x59025f180edcb1e2ull}};

// 400 x 300 points about the origin (negative coordinates too), 2.1 x 2.3 mm apart.
constexpr int kColumns = 400, kRows = 300;
double A(int i) { return -0.3 + (i + 0.5) * 0.0021; }
double B(int j) { return -0.1 + (j + 0.5) * 0.0023; }

void Fnv(const Eigen::Vector3d& v, std::uint64_t& h) {
  unsigned char bytes[sizeof(double) * 3];
  std::memcpy(bytes, v.data(), sizeof bytes);
  for (const unsigned char c : bytes) {
    h ^= c;
    h *= 1099511628211ull;
  }
}

TEST(Albedo, EveryPatternKeepsItsValues) {
  for (const Case& c : kCases) {
    const SurfaceTexture texture = TextureOf(c.pattern, c.scale_m);
    std::uint64_t h = 1469598103934665603ull;
    for (int j = 0; j < kRows; ++j) {
      for (int i = 0; i < kColumns; ++i) Fnv(Albedo(texture, 7, {A(i), B(j)}), h);
    }
    EXPECT_EQ(h, c.fnv) << "pattern " << static_cast<int>(c.pattern);
  }
}

TEST(AlbedoGrid, RowsGiveAlbedosValues) {
  std::vector<double> a(kColumns);
  for (int i = 0; i < kColumns; ++i) a[i] = A(i);
  std::vector<Eigen::Vector3d> row(kColumns);
  for (const Case& c : kCases) {
    const SurfaceTexture texture = TextureOf(c.pattern, c.scale_m);
    const AlbedoGrid grid(texture, 7, a);
    std::uint64_t h = 1469598103934665603ull;
    for (int j = 0; j < kRows; ++j) {
      grid.Row(B(j), row);
      for (const Eigen::Vector3d& albedo : row) Fnv(albedo, h);
    }
    EXPECT_EQ(h, c.fnv) << "pattern " << static_cast<int>(c.pattern);
  }
}

}  // namespace
}  // namespace otslam::sim
