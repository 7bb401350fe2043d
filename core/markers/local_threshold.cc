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
  cv::Mat tile_min(tiles_y, tiles_x, CV_8UC1, cv::Scalar(255));
  cv::Mat tile_max(tiles_y, tiles_x, CV_8UC1, cv::Scalar(0));
  for (int y = 0; y < grey.rows; ++y) {
    const uint8_t* row = grey.ptr<uint8_t>(y);
    uint8_t* lo = tile_min.ptr<uint8_t>(y / t);
    uint8_t* hi = tile_max.ptr<uint8_t>(y / t);
    for (int tx = 0; tx < tiles_x; ++tx) {
      const int x_end = std::min(grey.cols, (tx + 1) * t);
      uint8_t a = lo[tx], b = hi[tx];
      for (int x = tx * t; x < x_end; ++x) {
        a = std::min(a, row[x]);
        b = std::max(b, row[x]);
      }
      lo[tx] = a;
      hi[tx] = b;
    }
  }
  const cv::Mat kernel = cv::Mat::ones(3, 3, CV_8UC1);
  cv::erode(tile_min, tile_min, kernel, cv::Point(-1, -1), 1, cv::BORDER_REPLICATE);
  cv::dilate(tile_max, tile_max, kernel, cv::Point(-1, -1), 1, cv::BORDER_REPLICATE);

  // Thresholds of contrasty tiles, then a breadth-first spread into the flat ones.
  const int n = tiles_x * tiles_y;
  std::vector<int> threshold(n, -1);
  std::vector<int> queue;
  queue.reserve(n);
  for (int i = 0; i < n; ++i) {
    const int lo = tile_min.data[i], hi = tile_max.data[i];
    if (hi - lo >= options.min_contrast) {
      threshold[i] = (lo + hi + 1) / 2;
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
  for (int y = 0; y < grey.rows; ++y) {
    const uint8_t* row = grey.ptr<uint8_t>(y);
    uint8_t* out = dark.ptr<uint8_t>(y);
    const int* thr = threshold.data() + (y / t) * tiles_x;
    for (int x = 0; x < grey.cols; ++x) out[x] = row[x] < thr[x / t] ? 255 : 0;
  }
  return dark;
}

}  // namespace otslam::markers
