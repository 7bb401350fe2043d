#include "core/markers/local_threshold.h"

#include <algorithm>
#include <cassert>
#include <cstdint>
#include <vector>

namespace otslam::markers {
namespace {

// The whole threshold for tiles of kTile pixels (0: options.tile_px, read at run time; the
// detector's 4 is compiled on its own so that the loops over a tile's pixels unroll).
template <int kTile>
void ThresholdDarkTiled(const cv::Mat& grey, const LocalThresholdOptions& options, cv::Mat* dark) {
  const int t = kTile > 0 ? kTile : options.tile_px;
  const int cols = grey.cols, rows = grey.rows;
  const int tiles_x = (cols + t - 1) / t, tiles_y = (rows + t - 1) / t;
  const int full_tiles_x = cols / t;  // not cut by the image's right edge
  const int n = tiles_x * tiles_y;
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

  // Each tile's extremes (the last row and column of tiles may be cut by the image's edge): per
  // row of tiles, the column-wise extremes of its rows first (plain loops over bytes that the
  // compiler vectorises), then those of each tile's columns.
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
    uint8_t* lo = tile_min + ty * tiles_x;
    uint8_t* hi = tile_max + ty * tiles_x;
    for (int tx = 0; tx < full_tiles_x; ++tx) {
      const uint8_t* cmin = column_min + tx * t;
      const uint8_t* cmax = column_max + tx * t;
      uint8_t low = cmin[0], high = cmax[0];
      for (int k = 1; k < t; ++k) {
        low = std::min(low, cmin[k]);
        high = std::max(high, cmax[k]);
      }
      lo[tx] = low;
      hi[tx] = high;
    }
    if (full_tiles_x < tiles_x) {
      uint8_t low = column_min[full_tiles_x * t], high = column_max[full_tiles_x * t];
      for (int x = full_tiles_x * t + 1; x < cols; ++x) {
        low = std::min(low, column_min[x]);
        high = std::max(high, column_max[x]);
      }
      lo[full_tiles_x] = low;
      hi[full_tiles_x] = high;
    }
  }
  // Those of its 3x3-tile neighbourhood, clamped at the edges: across (three tiles of a row),
  // then down (three rows).
  for (int ty = 0; ty < tiles_y; ++ty) {
    const uint8_t* lo = tile_min + ty * tiles_x;
    const uint8_t* hi = tile_max + ty * tiles_x;
    uint8_t* lo_across = across_min + ty * tiles_x;
    uint8_t* hi_across = across_max + ty * tiles_x;
    const int last = tiles_x - 1;
    lo_across[0] = std::min(lo[0], lo[std::min(1, last)]);
    hi_across[0] = std::max(hi[0], hi[std::min(1, last)]);
    for (int tx = 1; tx < last; ++tx) {
      lo_across[tx] = std::min(std::min(lo[tx - 1], lo[tx]), lo[tx + 1]);
      hi_across[tx] = std::max(std::max(hi[tx - 1], hi[tx]), hi[tx + 1]);
    }
    lo_across[last] = std::min(lo[last], lo[std::max(0, last - 1)]);
    hi_across[last] = std::max(hi[last], hi[std::max(0, last - 1)]);
  }
  for (int ty = 0; ty < tiles_y; ++ty) {
    const uint8_t* lo_up = across_min + std::max(0, ty - 1) * tiles_x;
    const uint8_t* hi_up = across_max + std::max(0, ty - 1) * tiles_x;
    const uint8_t* lo_here = across_min + ty * tiles_x;
    const uint8_t* hi_here = across_max + ty * tiles_x;
    const uint8_t* lo_down = across_min + std::min(tiles_y - 1, ty + 1) * tiles_x;
    const uint8_t* hi_down = across_max + std::min(tiles_y - 1, ty + 1) * tiles_x;
    uint8_t* lo = near_min + ty * tiles_x;
    uint8_t* hi = near_max + ty * tiles_x;
    for (int tx = 0; tx < tiles_x; ++tx) {
      lo[tx] = std::min(std::min(lo_up[tx], lo_here[tx]), lo_down[tx]);
      hi[tx] = std::max(std::max(hi_up[tx], hi_here[tx]), hi_down[tx]);
    }
  }

  // Thresholds of contrasty tiles, then a breadth-first spread into the flat ones. The grid of
  // thresholds has a frame of one tile around it that counts as set, so a step needs no bounds
  // checks; the queue holds grid indices.
  const int stride = tiles_x + 2;
  thread_local std::vector<int> threshold_buffer, queue_buffer;
  std::vector<int>& threshold = threshold_buffer;
  std::vector<int>& queue = queue_buffer;
  threshold.assign(static_cast<size_t>(stride) * (tiles_y + 2), 0);
  queue.clear();
  queue.reserve(n);
  for (int ty = 0; ty < tiles_y; ++ty) {
    int* cell = threshold.data() + (ty + 1) * stride + 1;
    const uint8_t* lo = near_min + ty * tiles_x;
    const uint8_t* hi = near_max + ty * tiles_x;
    for (int tx = 0; tx < tiles_x; ++tx) {
      const int low = lo[tx], high = hi[tx];
      if (high - low >= options.min_contrast) {
        cell[tx] = (low + high + 1) / 2;
        queue.push_back((ty + 1) * stride + tx + 1);
      } else {
        cell[tx] = -1;
      }
    }
  }
  dark->create(grey.size(), CV_8UC1);
  if (queue.empty()) {
    dark->setTo(0);
    return;
  }
  int* const grid = threshold.data();
  for (size_t head = 0; head < queue.size(); ++head) {
    const int i = queue[head];
    const int from = grid[i];
    for (const int j : {i - 1, i + 1, i - stride, i + stride}) {  // left, right, up, down
      if (grid[j] >= 0) continue;
      grid[j] = from;
      queue.push_back(j);
    }
  }
  // Every pixel against its tile's threshold (at most 255, so it fits 8 bits), a tile row's
  // thresholds spread over the pixels of a row first.
  uint8_t* const row_threshold = column_min;  // free again
  for (int ty = 0; ty < tiles_y; ++ty) {
    const int* cell = grid + (ty + 1) * stride + 1;
    for (int tx = 0; tx < full_tiles_x; ++tx) {
      const uint8_t value = static_cast<uint8_t>(cell[tx]);
      for (int k = 0; k < t; ++k) row_threshold[tx * t + k] = value;
    }
    for (int x = full_tiles_x * t; x < cols; ++x) {
      row_threshold[x] = static_cast<uint8_t>(cell[full_tiles_x]);
    }
    for (int y = ty * t; y < std::min(rows, ty * t + t); ++y) {
      const uint8_t* in = grey.ptr<uint8_t>(y);
      uint8_t* out = dark->ptr<uint8_t>(y);
      for (int x = 0; x < cols; ++x) out[x] = in[x] < row_threshold[x] ? 255 : 0;
    }
  }
}

}  // namespace

cv::Mat ThresholdDark(const cv::Mat& grey, const LocalThresholdOptions& options) {
  cv::Mat dark;
  ThresholdDark(grey, options, &dark);
  return dark;
}

void ThresholdDark(const cv::Mat& grey, const LocalThresholdOptions& options, cv::Mat* dark) {
  assert(grey.type() == CV_8UC1 && options.tile_px > 0);
  if (options.tile_px == 4) {
    ThresholdDarkTiled<4>(grey, options, dark);
  } else {
    ThresholdDarkTiled<0>(grey, options, dark);
  }
}

}  // namespace otslam::markers
