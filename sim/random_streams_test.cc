#include "sim/random_streams.h"

#include <gtest/gtest.h>

namespace otslam::sim {
namespace {

TEST(RandomStreams, SameSeedAndNameSameNumbersOtherwiseOthers) {
  auto first = [](std::uint64_t seed, std::string_view name) {
    std::mt19937_64 rng = RandomStream(seed, name);
    return rng();
  };
  EXPECT_EQ(first(1, kMotionStream), first(1, kMotionStream));
  EXPECT_NE(first(1, kMotionStream), first(2, kMotionStream));
  EXPECT_NE(first(1, kMotionStream), first(1, kCameraStream));
  // The seed's high half counts too.
  EXPECT_NE(first(1, kMotionStream), first(1 + (std::uint64_t{1} << 32), kMotionStream));
  // The documented rule, spelled out: FNV-1a-64 of "" is its offset basis 0xcbf29ce484222325.
  std::seed_seq rule{1u, 0u, 0x84222325u, 0xcbf29ce4u};
  EXPECT_EQ(first(1, ""), std::mt19937_64(rule)());
}

}  // namespace
}  // namespace otslam::sim
