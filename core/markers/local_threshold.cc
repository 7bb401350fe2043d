#include "core/markers/local_threshold.h"

#include <algorithm>
#include <cassert>
#include <opencv2/imgproc.hpp>
#include <vector>

namespace otslam::markers {

cv::Mat ThresholdDark(const cv::Mat& grey, const LocalThresholdOptions& options) {
  assert(grey.type() == CV_8UC1 && options.tile_px > 0);
  const int t = options.tile_px;
  const int tiles_x = (grey.cols + t - 1) / t, tiles_y = (grey.rows + t - 1) / t;
  // Whole tiles (a replicated border changes no tile's extremes). Each tile's minimum and
  // maximum: erosion and dilation by the tile anchored at its top-left pixel, read every t pixels
  // (OpenCV's separable, vectorised morphology beats a scalar loop over tiles).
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

  // Thresholds of contrasty tiles, then a breadth-first spread into the flat ones.
  const int n = tiles_x * tiles_y;
  std::vector<int> threshold(n, -1);
  std::vector<int> queue;
  queue.reserve(n);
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
  // Every pixel against its tile's threshold (at most 255, so it fits 8 bits).
  cv::Mat tile_threshold(tiles_y, tiles_x, CV_8UC1), full;
  for (int i = 0; i < n; ++i) tile_threshold.data[i] = static_cast<uint8_t>(threshold[i]);
  cv::resize(tile_threshold, full, padded.size(), 0, 0, cv::INTER_NEAREST);
  cv::compare(grey, full(cv::Rect(0, 0, grey.cols, grey.rows)), dark, cv::CMP_LT);
  return dark;
}

}  // namespace otslam::markers
