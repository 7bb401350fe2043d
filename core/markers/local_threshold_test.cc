// ThresholdDark is written as plain loops over tiles for speed; this holds it to the formulation
// it replaced, OpenCV's morphology (tile extremes by erosion and dilation, 3x3-tile
// neighbourhoods the same way, thresholds spread breadth-first), pixel for pixel, on images of
// every kind of edge: sizes that are not whole tiles, flat images, speckle, steps and gradients.
#include "core/markers/local_threshold.h"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>
#include <random>
#include <vector>

namespace otslam::markers {
namespace {

cv::Mat MorphologyThresholdDark(const cv::Mat& grey, const LocalThresholdOptions& options) {
  const int t = options.tile_px;
  const int tiles_x = (grey.cols + t - 1) / t, tiles_y = (grey.rows + t - 1) / t;
  cv::Mat padded;
  cv::copyMakeBorder(grey, padded, 0, tiles_y * t - grey.rows, 0, tiles_x * t - grey.cols,
                     cv::BORDER_REPLICATE);
  const cv::Mat tile_kernel = cv::Mat::ones(t, t, CV_8UC1);
  cv::Mat lo, hi, tile_min, tile_max;
  cv::erode(padded, lo, tile_kernel, cv::Point(0, 0));
  cv::dilate(padded, hi, tile_kernel, cv::Point(0, 0));
  cv::resize(lo, tile_min, cv::Size(tiles_x, tiles_y), 0, 0, cv::INTER_NEAREST);
  cv::resize(hi, tile_max, cv::Size(tiles_x, tiles_y), 0, 0, cv::INTER_NEAREST);
  const cv::Mat kernel = cv::Mat::ones(3, 3, CV_8UC1);
  cv::erode(tile_min, tile_min, kernel, cv::Point(-1, -1), 1, cv::BORDER_REPLICATE);
  cv::dilate(tile_max, tile_max, kernel, cv::Point(-1, -1), 1, cv::BORDER_REPLICATE);
  const int n = tiles_x * tiles_y;
  std::vector<int> threshold(n, -1), queue;
  for (int i = 0; i < n; ++i) {
    const int low = tile_min.data[i], high = tile_max.data[i];
    if (high - low >= options.min_contrast) {
      threshold[i] = (low + high + 1) / 2;
      queue.push_back(i);
    }
  }
  cv::Mat dark(grey.size(), CV_8UC1, cv::Scalar(0));
  if (queue.empty()) return dark;
  for (size_t head = 0; head < queue.size(); ++head) {
    const int i = queue[head], tx = i % tiles_x, ty = i / tiles_x;
    const int neighbours[4][2] = {{tx - 1, ty}, {tx + 1, ty}, {tx, ty - 1}, {tx, ty + 1}};
    for (const auto& nb : neighbours) {
      if (nb[0] < 0 || nb[0] >= tiles_x || nb[1] < 0 || nb[1] >= tiles_y) continue;
      const int j = nb[1] * tiles_x + nb[0];
      if (threshold[j] >= 0) continue;
      threshold[j] = threshold[i];
      queue.push_back(j);
    }
  }
  cv::Mat tile_threshold(tiles_y, tiles_x, CV_8UC1), full;
  for (int i = 0; i < n; ++i) tile_threshold.data[i] = static_cast<uint8_t>(threshold[i]);
  cv::resize(tile_threshold, full, padded.size(), 0, 0, cv::INTER_NEAREST);
  cv::compare(grey, full(cv::Rect(0, 0, grey.cols, grey.rows)), dark, cv::CMP_LT);
  return dark;
}

// Squares, discs and a lighting gradient over noise: edges at every offset within a tile.
cv::Mat TestImage(int cols, int rows, std::mt19937& rng) {
  std::uniform_int_distribution<int> grey(0, 255), x(0, cols - 1), y(0, rows - 1), size(1, 40);
  cv::Mat image(rows, cols, CV_8UC1);
  const int low = grey(rng) / 2;
  const int high = 128 + grey(rng) / 2;
  cv::RNG noise_rng(rng());  // not cv::randu's global generator: each image from its seed
  noise_rng.fill(image, cv::RNG::UNIFORM, low, high);
  for (int k = 0; k < 12; ++k) {
    const cv::Point at(x(rng), y(rng));
    if (k % 2) {
      cv::rectangle(image, at, at + cv::Point(size(rng), size(rng)), grey(rng), cv::FILLED);
    } else {
      cv::circle(image, at, size(rng), grey(rng), cv::FILLED);
    }
  }
  cv::Mat ramp(rows, cols, CV_8UC1);
  for (int r = 0; r < rows; ++r) ramp.row(r).setTo(r * 100 / rows);
  cv::subtract(image, ramp, image);
  cv::GaussianBlur(image, image, cv::Size(3, 3), 0.8);
  return image;
}

TEST(ThresholdDark, EqualsTheMorphologyFormulation) {
  std::mt19937 rng(5);
  for (int tile : {4, 2, 8}) {
    for (int min_contrast : {40, 24, 1}) {
      for (const cv::Size size :
           {cv::Size(320, 240), cv::Size(77, 53), cv::Size(16, 17), cv::Size(5, 23)}) {
        const LocalThresholdOptions options{tile, min_contrast};
        const cv::Mat image = TestImage(size.width, size.height, rng);
        const cv::Mat expected = MorphologyThresholdDark(image, options);
        cv::Mat dark(7, 3, CV_8UC1, cv::Scalar(99));  // a buffer of another size is replaced
        ThresholdDark(image, options, &dark);
        EXPECT_EQ(cv::countNonZero(expected != dark), 0)
            << "tile " << tile << " contrast " << min_contrast << " size " << size;
        EXPECT_EQ(cv::countNonZero(ThresholdDark(image, options) != expected), 0);
        if (size.area() > 1000) {
          EXPECT_GT(cv::countNonZero(expected), 0);  // not vacuous
        }
      }
    }
  }
  // Flat: no tile has contrast, nothing is dark.
  const cv::Mat flat(48, 64, CV_8UC1, cv::Scalar(90));
  EXPECT_EQ(cv::countNonZero(ThresholdDark(flat, {4, 40})), 0);
}

}  // namespace
}  // namespace otslam::markers
