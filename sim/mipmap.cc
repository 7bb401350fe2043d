#include "sim/mipmap.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdint>

namespace otslam::sim {
namespace {

// Where destination pixel i of `to` reads the source of `from` pixels: the two source texels and
// the second's weight in 256ths. llvmpipe's blit reads the source at the destination pixel's
// centre in normalised coordinates, (i + 0.5) / to in single precision, scales that by 256 times
// the source's size, rounds to an integer and takes half a texel (128) off; clamped to the edge.
struct Tap {
  int first = 0, second = 0, weight = 0;
};

std::vector<Tap> Taps(int from, int to) {
  std::vector<Tap> taps(static_cast<size_t>(to));
  for (int i = 0; i < to; ++i) {
    const float s = (static_cast<float>(i) + 0.5f) / static_cast<float>(to);
    const int fixed = static_cast<int>(std::lrint(s * static_cast<float>(from * 256))) - 128;
    const int first = fixed >> 8;  // floor: the shift is arithmetic
    taps[static_cast<size_t>(i)] = {std::clamp(first, 0, from - 1),
                                    std::clamp(first + 1, 0, from - 1), fixed & 255};
  }
  return taps;
}

// llvmpipe's 8-bit lerp: a + (b - a) w / 256, rounded half up.
int Lerp(int a, int b, int weight) { return a + (((b - a) * weight + 128) >> 8); }

}  // namespace

cv::Mat HalveLevel(const cv::Mat& level) {
  assert(level.depth() == CV_8U);
  const int channels = level.channels();
  const int width = std::max(1, level.cols / 2), height = std::max(1, level.rows / 2);
  const std::vector<Tap> across = Taps(level.cols, width), down = Taps(level.rows, height);
  cv::Mat next(height, width, level.type());
  for (int j = 0; j < height; ++j) {
    const Tap& row = down[static_cast<size_t>(j)];
    const std::uint8_t* top = level.ptr<std::uint8_t>(row.first);
    const std::uint8_t* bottom = level.ptr<std::uint8_t>(row.second);
    std::uint8_t* out = next.ptr<std::uint8_t>(j);
    for (int i = 0; i < width; ++i) {
      const Tap& column = across[static_cast<size_t>(i)];
      const int a = column.first * channels, b = column.second * channels;
      for (int c = 0; c < channels; ++c) {
        const int upper = Lerp(top[a + c], top[b + c], column.weight);
        const int lower = Lerp(bottom[a + c], bottom[b + c], column.weight);
        out[i * channels + c] = static_cast<std::uint8_t>(Lerp(upper, lower, row.weight));
      }
    }
  }
  return next;
}

std::vector<cv::Mat> MipmapLevels(const cv::Mat& base) {
  std::vector<cv::Mat> levels;
  cv::Mat above = base;  // a header: no copy of the pixels
  while (above.cols > 1 || above.rows > 1) {
    levels.push_back(HalveLevel(above));
    above = levels.back();
  }
  return levels;
}

}  // namespace otslam::sim
