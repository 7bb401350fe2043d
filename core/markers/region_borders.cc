#include "core/markers/region_borders.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>

namespace otslam::markers {
namespace {

// Chain codes: 0 is +x, counting anticlockwise on screen (y down), as OpenCV's.
constexpr int kDx[8] = {1, 1, 0, -1, -1, -1, 0, 1};
constexpr int kDy[8] = {0, -1, -1, -1, 0, 1, 1, 1};

constexpr uint8_t kOutside = 0, kUnvisited = 1, kOnBorder = 2, kRightEnd = 3;

}  // namespace

cv::Mat RegionBorders::PointsOf(const RegionBorder& border) const {
  return cv::Mat(border.point_count, 1, CV_32SC2,
                 const_cast<cv::Point*>(points_.data() + border.first_point));
}

void RegionBorders::Find(const cv::Mat& binary, Points points) {
  CV_Assert(binary.type() == CV_8UC1);
  if (points == Points::kAll) {
    FindImpl<true>(binary);
  } else {
    FindImpl<false>(binary);
  }
}

template <bool kAllPoints>
int64_t RegionBorders::Follow(int start, bool is_hole, int id, bool keep_points) {
  int delta[16];
  for (int k = 0; k < 8; ++k) delta[k] = delta[k + 8] = kDx[k] + kDy[k] * stride_;
  uint8_t* state = state_.data();
  int32_t* label = label_.data();
  cv::Point pt(start % stride_ - 1, start / stride_ - 1);

  int64_t twice_area = 0;
  cv::Point first = pt, last = pt;
  bool any = false;
  auto emit = [&](const cv::Point& p) {
    if (keep_points) points_.push_back(p);
    if (any) {
      twice_area += static_cast<int64_t>(last.x) * p.y - static_cast<int64_t>(last.y) * p.x;
    } else {
      first = p;
      any = true;
    }
    last = p;
  };

  // The first neighbour, turning clockwise from the pixel to the left (outer border) or to the
  // right (hole border), that is inside.
  int s = is_hole ? 0 : 4;
  const int s_first_end = s;
  int i1;
  do {
    s = (s - 1) & 7;
    i1 = start + delta[s];
  } while (state[i1] == kOutside && s != s_first_end);

  if (s == s_first_end) {  // a region of one pixel
    state[start] = kRightEnd;
    label[start] = id;
    emit(pt);
  } else {
    int i3 = start, i4 = start;
    int prev_s = s ^ 4;
    for (;;) {
      // Anticlockwise from the direction we came from, the next inside neighbour.
      const int s_end = s;
      while (s < 15) {
        i4 = i3 + delta[++s];
        if (state[i4] != kOutside) break;
      }
      s &= 7;
      // The pixel to the right was looked at and is outside: a right-hand end.
      if (static_cast<unsigned>(s - 1) < static_cast<unsigned>(s_end)) {
        state[i3] = kRightEnd;
        label[i3] = id;
      } else if (state[i3] == kUnvisited) {
        state[i3] = kOnBorder;
        label[i3] = id;
      }
      if (kAllPoints || s != prev_s) emit(pt);
      prev_s = s;
      pt.x += kDx[s];
      pt.y += kDy[s];
      if (i4 == start && i3 == i1) break;
      i3 = i4;
      s = (s + 4) & 7;
    }
  }
  twice_area += static_cast<int64_t>(last.x) * first.y - static_cast<int64_t>(last.y) * first.x;
  return twice_area;
}

// 8 bytes -> 1 in each byte that is non-zero, 0 in the others.
inline uint64_t NonZeroBytes(uint64_t w) {
  constexpr uint64_t kLow7 = 0x7f7f7f7f7f7f7f7fULL;
  return ((((w & kLow7) + kLow7) | w) >> 7) & 0x0101010101010101ULL;
}

// Bytes of 0 or 1 -> their low bits packed, byte i to bit i (the products land in the top byte
// without carries). Byte i is the i-th pixel on little-endian machines only (x86-64, arm64 and
// armhf, the targets).
static_assert(std::endian::native == std::endian::little);
inline uint64_t PackBytes(uint64_t ones) { return (ones * 0x0102040810204080ULL) >> 56; }

template <bool kAllPoints>
void RegionBorders::FindImpl(const cv::Mat& binary) {
  width_ = binary.cols;
  height_ = binary.rows;
  stride_ = width_ + 2;
  const int words = (width_ + 63) / 64;
  state_.resize(static_cast<size_t>(stride_) * (height_ + 2));
  label_.resize(state_.size());
  inside_bits_.assign(static_cast<size_t>(words) * height_, 0);
  std::fill(state_.begin(), state_.begin() + stride_, kOutside);
  std::fill(state_.end() - stride_, state_.end(), kOutside);
  // The image into state_ (0 or 1) and into one bit per pixel, eight pixels at a time.
  for (int y = 0; y < height_; ++y) {
    const uint8_t* src = binary.ptr<uint8_t>(y);
    uint8_t* dst = state_.data() + static_cast<size_t>(y + 1) * stride_;
    uint64_t* bits = inside_bits_.data() + static_cast<size_t>(y) * words;
    dst[0] = kOutside;
    dst[width_ + 1] = kOutside;
    int x = 0;
    for (; x + 8 <= width_; x += 8) {
      uint64_t w;
      std::memcpy(&w, src + x, 8);
      const uint64_t ones = NonZeroBytes(w);
      std::memcpy(dst + 1 + x, &ones, 8);
      bits[x / 64] |= PackBytes(ones) << (x % 64);
    }
    for (; x < width_; ++x) {
      dst[1 + x] = src[x] != 0 ? kUnvisited : kOutside;
      bits[x / 64] |= static_cast<uint64_t>(src[x] != 0) << (x % 64);
    }
  }
  region_of_.clear();
  found_.clear();
  points_.clear();

  // Row by row, as findContours' scanner: an outer border starts at an inside pixel not yet on
  // a border whose left neighbour is outside; a hole's border at an inside pixel whose right
  // neighbour is outside and which is not a right-hand end of a border already followed. Only
  // the changes between inside and outside matter, found a word of bits at a time.
  const uint8_t* state = state_.data();
  for (int y = 1; y <= height_; ++y) {
    const int row = y * stride_;
    const uint64_t* bits = inside_bits_.data() + static_cast<size_t>(y - 1) * words;
    int run_border = -1;  // the border through the first pixel of the current run of inside
    uint64_t carry = 0;   // the last pixel of the previous word
    for (int w = 0; w < words; ++w) {
      uint64_t changes = bits[w] ^ ((bits[w] << 1) | carry);
      carry = bits[w] >> 63;
      // No change after the last pixel: the scanner stops there.
      if (w == words - 1 && width_ % 64 != 0) changes &= (uint64_t{1} << (width_ % 64)) - 1;
      while (changes != 0) {
        const int bit = std::countr_zero(changes);
        changes &= changes - 1;
        const int at = row + 64 * w + bit + 1;  // padded pixel
        if ((bits[w] >> bit) & 1) {
          if (state[at] == kUnvisited) {
            const int id = static_cast<int>(region_of_.size());
            region_of_.push_back(static_cast<int>(found_.size()));
            RegionBorder border;
            border.first_point = static_cast<int>(points_.size());
            const int64_t twice_area = Follow<kAllPoints>(at, false, id, true);
            border.point_count = static_cast<int>(points_.size()) - border.first_point;
            border.area = std::abs(0.5 * static_cast<double>(twice_area));
            found_.push_back(border);
          }
          run_border = label_[at];
        } else if (state[at - 1] != kRightEnd) {
          const int id = static_cast<int>(region_of_.size());
          const int outer = region_of_[run_border];
          region_of_.push_back(outer);
          const double area =
              std::abs(0.5 * static_cast<double>(Follow<kAllPoints>(at - 1, true, id, false)));
          double& smallest = found_[outer].smallest_hole_area;
          if (area > 0.0 && area < smallest) smallest = area;
        }
      }
    }
  }
  outer_.assign(found_.rbegin(), found_.rend());
}

}  // namespace otslam::markers
