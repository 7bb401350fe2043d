#include "core/markers/local_threshold.h"

#include <algorithm>
#include <cassert>
#include <cstdint>
#include <vector>

namespace otslam::markers {

cv::Mat ThresholdDark(const cv::Mat& grey, const LocalThresholdOptions& options) {
  cv::Mat dark;
  ThresholdDark(grey, options, &dark);
  return dark;
}

void ThresholdDark(const cv::Mat& grey, const LocalThresholdOptions& options, cv::Mat* dark) {
  assert(grey.type() == CV_8UC1 && options.tile_px > 0);
  const int t = options.tile_px;
  const int cols = grey.cols, rows = grey.rows;
  const int tiles_x = (cols + t - 1) / t, tiles_y = (rows + t - 1) / t;
  const int n = tiles_x * tiles_y;
  // Each tile's extremes (the last row and column of tiles may be cut by the image's edge),
  // then those of its 3x3-tile neighbourhood (clamped at the edges). Per tile row, the rows'
  // column-wise extremes first: plain loops over bytes that the compiler vectorises.
  // Kept from one image to the next (per thread); raw pointers into them in the loops.
  thread_local std::vector<uint8_t> buffer;
  buffer.resize(6 * static_cast<size_t>(n) + 2 * static_cast<size_t>(cols));
  uint8_t* const tile_min = buffer.data();
  uint8_t* const tile_max = tile_min + n;
  uint8_t* const across_min = tile_max + n;
  uint8_t* const across_max = across_min + n;
  uint8_t* const near_min = across_max + n;
  uint8_t* const near_max = near_min + n;
  uint8_t* const column_min = near_max + n;
  uint8_t* const column_max = column_min + cols;
  for (int ty = 0; ty < tiles_y; ++ty) {
    const int y0 = ty * t, y1 = std::min(rows, y0 + t);
    const uint8_t* first = grey.ptr<uint8_t>(y0);
    std::copy(first, first + cols, column_min);
    std::copy(first, first + cols, column_max);
    for (int y = y0 + 1; y < y1; ++y) {
      const uint8_t* row = grey.ptr<uint8_t>(y);
      for (int x = 0; x < cols; ++x) {
        column_min[x] = std::min(column_min[x], row[x]);
        column_max[x] = std::max(column_max[x], row[x]);
      }
    }
    for (int tx = 0; tx < tiles_x; ++tx) {
      const int x0 = tx * t, x1 = std::min(cols, x0 + t);
      uint8_t lo = column_min[x0], hi = column_max[x0];
      for (int x = x0 + 1; x < x1; ++x) {
        lo = std::min(lo, column_min[x]);
        hi = std::max(hi, column_max[x]);
      }
      tile_min[ty * tiles_x + tx] = lo;
      tile_max[ty * tiles_x + tx] = hi;
    }
  }
  // The neighbourhood's extremes: across (three tiles of a row), then down (three rows).
  for (int ty = 0; ty < tiles_y; ++ty) {
    const uint8_t* lo = tile_min + ty * tiles_x;
    const uint8_t* hi = tile_max + ty * tiles_x;
    uint8_t* lo_across = across_min + ty * tiles_x;
    uint8_t* hi_across = across_max + ty * tiles_x;
    for (int tx = 0; tx < tiles_x; ++tx) {
      const int left = std::max(0, tx - 1), right = std::min(tiles_x - 1, tx + 1);
      lo_across[tx] = std::min({lo[left], lo[tx], lo[right]});
      hi_across[tx] = std::max({hi[left], hi[tx], hi[right]});
    }
  }
  for (int ty = 0; ty < tiles_y; ++ty) {
    const int up = std::max(0, ty - 1) * tiles_x, down = std::min(tiles_y - 1, ty + 1) * tiles_x;
    const int here = ty * tiles_x;
    for (int tx = 0; tx < tiles_x; ++tx) {
      near_min[here + tx] =
          std::min({across_min[up + tx], across_min[here + tx], across_min[down + tx]});
      near_max[here + tx] =
          std::max({across_max[up + tx], across_max[here + tx], across_max[down + tx]});
    }
  }

  // Thresholds of contrasty tiles, then a breadth-first spread into the flat ones (the queue
  // holds tile coordinates: no division per step).
  struct Tile {
    int x, y;
  };
  thread_local std::vector<int> threshold_buffer;
  thread_local std::vector<Tile> queue_buffer;
  std::vector<int>& threshold = threshold_buffer;
  std::vector<Tile>& queue = queue_buffer;
  threshold.assign(n, -1);
  queue.clear();
  queue.reserve(n);
  for (int ty = 0; ty < tiles_y; ++ty) {
    for (int tx = 0; tx < tiles_x; ++tx) {
      const int i = ty * tiles_x + tx;
      const int low = near_min[i], high = near_max[i];
      if (high - low >= options.min_contrast) {
        threshold[i] = (low + high + 1) / 2;
        queue.push_back({tx, ty});
      }
    }
  }
  dark->create(grey.size(), CV_8UC1);
  if (queue.empty()) {
    dark->setTo(0);
    return;
  }
  for (size_t head = 0; head < queue.size(); ++head) {
    const int tx = queue[head].x, ty = queue[head].y;
    const int from = threshold[ty * tiles_x + tx];
    const Tile neighbours[4] = {{tx - 1, ty}, {tx + 1, ty}, {tx, ty - 1}, {tx, ty + 1}};
    for (const Tile& nb : neighbours) {
      if (nb.x < 0 || nb.x >= tiles_x || nb.y < 0 || nb.y >= tiles_y) continue;
      const int j = nb.y * tiles_x + nb.x;
      if (threshold[j] >= 0) continue;
      threshold[j] = from;
      queue.push_back(nb);
    }
  }
  // Every pixel against its tile's threshold (at most 255, so it fits 8 bits), a tile row's
  // thresholds spread over the pixels of a row first.
  uint8_t* const row_threshold = column_min;  // free again
  for (int ty = 0; ty < tiles_y; ++ty) {
    for (int tx = 0; tx < tiles_x; ++tx) {
      const uint8_t value = static_cast<uint8_t>(threshold[ty * tiles_x + tx]);
      for (int x = tx * t; x < std::min(cols, tx * t + t); ++x) row_threshold[x] = value;
    }
    for (int y = ty * t; y < std::min(rows, ty * t + t); ++y) {
      const uint8_t* in = grey.ptr<uint8_t>(y);
      uint8_t* out = dark->ptr<uint8_t>(y);
      for (int x = 0; x < cols; ++x) out[x] = in[x] < row_threshold[x] ? 255 : 0;
    }
  }
}

}  // namespace otslam::markers
