#include "sim/camera_warp.h"

#include <algorithm>
#include <cassert>
#include <climits>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <opencv2/core/hal/intrin.hpp>
#include <opencv2/imgproc.hpp>
#if defined(__x86_64__)
#include <immintrin.h>
#endif

namespace otslam::sim {
namespace {

// A pixel whose undistorted ray projects back farther than this has no ray (the lens folds).
constexpr double kMaxReprojectionPx = 0.02;

bool HasDistortion(const camera::CameraModel& camera) {
  return std::any_of(camera.distortion.begin(), camera.distortion.end(),
                     [](double d) { return d != 0.0; });
}

// cv::remap's fixed-point maps of the rays through `pinhole`: what cv::convertMaps(CV_16SC2)
// makes of the float map (fx x + cx, fy y + cy), in one pass without that map, which for a 2x2
// supersampled photo is 10 MB of memory to fault in and write. Each coordinate in 1/32 px
// (INTER_TAB_SIZE), rounded to nearest even as convertMaps rounds; map1 holds the whole pixels,
// map2 the index of the fractions' bilinear weights.
void FixedPointMaps(const cv::Mat& rays, const camera::CameraModel& pinhole, cv::Mat& map1,
                    cv::Mat& map2) {
  map1.create(rays.size(), CV_16SC2);
  map2.create(rays.size(), CV_16UC1);
  constexpr int kBits = cv::INTER_BITS, kTab = cv::INTER_TAB_SIZE;
  for (int v = 0; v < rays.rows; ++v) {
    const cv::Vec2f* xy = rays.ptr<cv::Vec2f>(v);
    cv::Vec2s* whole = map1.ptr<cv::Vec2s>(v);
    std::uint16_t* fraction = map2.ptr<std::uint16_t>(v);
    for (int u = 0; u < rays.cols; ++u) {
      const float x = static_cast<float>(pinhole.fx * xy[u][0] + pinhole.cx);
      const float y = static_cast<float>(pinhole.fy * xy[u][1] + pinhole.cy);
      const int ix = cv::saturate_cast<int>(x * kTab), iy = cv::saturate_cast<int>(y * kTab);
      whole[u] = {cv::saturate_cast<short>(ix >> kBits), cv::saturate_cast<short>(iy >> kBits)};
      fraction[u] = static_cast<std::uint16_t>((iy & (kTab - 1)) * kTab + (ix & (kTab - 1)));
    }
  }
}

// Whether every bilinear read of map1 (its pixel, the next one right and down) lies inside a
// width x height image: what cv::remap calls inliers, which it reads without the border.
// CameraWarp::block_lo and block_hi of `map1`.
void BlockBounds(const cv::Mat& map1, cv::Mat& lo, cv::Mat& hi) {
  constexpr int kBlock = CameraWarp::kBoundsBlock;
  const int blocks = map1.cols / kBlock;
  lo.create(map1.rows, blocks, CV_16SC2);
  hi.create(map1.rows, blocks, CV_16SC2);
  for (int v = 0; v < map1.rows; ++v) {
    const cv::Vec2s* row = map1.ptr<cv::Vec2s>(v);
    for (int b = 0; b < blocks; ++b) {
      cv::Vec2s l = row[b * kBlock], h = l;
      for (int u = b * kBlock + 1; u < (b + 1) * kBlock; ++u) {
        for (int c = 0; c < 2; ++c) {
          l[c] = std::min(l[c], row[u][c]);
          h[c] = std::max(h[c], row[u][c]);
        }
      }
      lo.at<cv::Vec2s>(v, b) = l;
      hi.at<cv::Vec2s>(v, b) = h;
    }
  }
}

bool ReadsInside(const cv::Mat& map1, int width, int height) {
  for (int v = 0; v < map1.rows; ++v) {
    const cv::Vec2s* row = map1.ptr<cv::Vec2s>(v);
    for (int u = 0; u < map1.cols; ++u) {
      if (row[u][0] < 0 || row[u][0] > width - 2 || row[u][1] < 0 || row[u][1] > height - 2) {
        return false;
      }
    }
  }
  return true;
}

#if defined(__x86_64__)
// RemapGreyInside's arithmetic on eight pixels at a time, their reads by two AVX2 gathers of 32
// bits (each read's pixel pair and two bytes after it, unused) instead of sixteen scalar loads:
// the same bits, BM_DistortionRemap 0.39 instead of 0.47 ms. From pixel `u` of a row of `width`;
// returns the first pixel it leaves to the 128-bit loop, which takes over where a gather could
// read beyond the image's `size` bytes (the last row's last pixels).
__attribute__((target("avx2"))) int RemapRowAvx2(const std::uint8_t* pixels, int step, size_t size,
                                                 const short* xy, const std::uint16_t* fraction,
                                                 std::uint8_t* out, int u, int width) {
  const __m256i to_offset = _mm256_set1_epi32(1 | (step << 16));
  const __m256i low_bits = _mm256_set1_epi32(cv::INTER_TAB_SIZE - 1);
  const __m256i whole = _mm256_set1_epi32(cv::INTER_TAB_SIZE);
  const __m256i half = _mm256_set1_epi32(1 << 9);
  // Bytes 0 and 1 of each 32-bit lane to its two 16-bit halves.
  const __m256i pair = _mm256_setr_epi8(0, -1, 1, -1, 4, -1, 5, -1, 8, -1, 9, -1, 12, -1, 13, -1, 0,
                                        -1, 1, -1, 4, -1, 5, -1, 8, -1, 9, -1, 12, -1, 13, -1);
  const __m256i last = _mm256_set1_epi32(static_cast<int>(size) - 4 - step);
  const __m256i down = _mm256_set1_epi32(step);
  for (; u + 8 <= width; u += 8) {
    const __m256i at = _mm256_madd_epi16(
        _mm256_loadu_si256(reinterpret_cast<const __m256i*>(xy + 2 * u)), to_offset);
    const __m256i beyond = _mm256_cmpgt_epi32(at, last);
    if (!_mm256_testz_si256(beyond, beyond)) break;
    const int* base = reinterpret_cast<const int*>(pixels);
    const __m256i top = _mm256_shuffle_epi8(_mm256_i32gather_epi32(base, at, 1), pair);
    const __m256i bottom =
        _mm256_shuffle_epi8(_mm256_i32gather_epi32(base, _mm256_add_epi32(at, down), 1), pair);
    const __m256i f =
        _mm256_cvtepu16_epi32(_mm_loadu_si128(reinterpret_cast<const __m128i*>(fraction + u)));
    const __m256i fx = _mm256_and_si256(f, low_bits), fy = _mm256_srli_epi32(f, cv::INTER_BITS);
    const __m256i gx = _mm256_sub_epi32(whole, fx), gy = _mm256_sub_epi32(whole, fy);
    // (gx, fx) times gy and times fy in each lane's 16-bit halves: the four weights as pairs.
    const __m256i x_weights = _mm256_or_si256(gx, _mm256_slli_epi32(fx, 16));
    const __m256i top_w =
        _mm256_mullo_epi16(x_weights, _mm256_or_si256(gy, _mm256_slli_epi32(gy, 16)));
    const __m256i bottom_w =
        _mm256_mullo_epi16(x_weights, _mm256_or_si256(fy, _mm256_slli_epi32(fy, 16)));
    const __m256i sum = _mm256_srli_epi32(
        _mm256_add_epi32(
            _mm256_add_epi32(_mm256_madd_epi16(top, top_w), _mm256_madd_epi16(bottom, bottom_w)),
            half),
        2 * cv::INTER_BITS);
    const __m128i words =
        _mm_packus_epi32(_mm256_castsi256_si128(sum), _mm256_extracti128_si256(sum, 1));
    _mm_storel_epi64(reinterpret_cast<__m128i*>(out + u), _mm_packus_epi16(words, words));
  }
  return u;
}
#endif

// cv::remap(INTER_LINEAR) of a grey image whose reads all lie inside it, to the same bits in
// about half the time (0.33 against 0.72 ms for a 640x480 photo on this machine): remap weighs
// the four pixels by (32 - fx)(32 - fy), fx (32 - fy), (32 - fx) fy and fx fy for the fraction
// (fx, fy) of map2 in 1/32 px, times 32 (its table; they sum to 2^15), adds half and shifts;
// here eight pixels at a time, their gathers the only scalar part.
void RemapGreyInside(const cv::Mat& src, const cv::Mat& map1, const cv::Mat& map2, cv::Mat& dst) {
  assert(src.type() == CV_8UC1 && map1.type() == CV_16SC2 && map2.type() == CV_16UC1);
  dst.create(map1.size(), CV_8UC1);
  const int step = static_cast<int>(src.step);
  assert(step < (1 << 15));  // a read's offset y * step + x as one 16-bit multiply-add
  const std::uint8_t* pixels = src.data;
  const cv::v_int16x8 to_offset = cv::v_reinterpret_as_s16(cv::v_setall_s32(1 | (step << 16)));
  const cv::v_uint16x8 low_bits = cv::v_setall_u16(cv::INTER_TAB_SIZE - 1);
  const cv::v_uint16x8 whole = cv::v_setall_u16(cv::INTER_TAB_SIZE);
  const cv::v_int32x4 half = cv::v_setall_s32(1 << 9);
  auto pair_at = [&](int offset) {
    std::uint16_t two;
    std::memcpy(&two, pixels + offset, 2);
    return two;
  };
#if defined(__x86_64__)
  static const bool avx2 = __builtin_cpu_supports("avx2");
  const size_t size = src.step * (src.rows - 1) + src.cols;
#endif
  for (int v = 0; v < dst.rows; ++v) {
    const short* xy = map1.ptr<short>(v);
    const std::uint16_t* fraction = map2.ptr<std::uint16_t>(v);
    std::uint8_t* out = dst.ptr<std::uint8_t>(v);
    int u = 0;
#if defined(__x86_64__)
    if (avx2) u = RemapRowAvx2(pixels, step, size, xy, fraction, out, u, dst.cols);
#endif
    for (; u + 8 <= dst.cols; u += 8) {
      alignas(16) std::int32_t at[8];
      cv::v_store(at, cv::v_dotprod(cv::v_load(xy + 2 * u), to_offset));
      cv::v_store(at + 4, cv::v_dotprod(cv::v_load(xy + 2 * u + 8), to_offset));
      // Each pixel's two reads of a row as one 16-bit load, expanded to (left, right) pairs.
      cv::v_uint16x8 top_lo, top_hi, bottom_lo, bottom_hi;
      cv::v_expand(cv::v_reinterpret_as_u8(cv::v_uint16x8(
                       pair_at(at[0]), pair_at(at[1]), pair_at(at[2]), pair_at(at[3]),
                       pair_at(at[4]), pair_at(at[5]), pair_at(at[6]), pair_at(at[7]))),
                   top_lo, top_hi);
      cv::v_expand(cv::v_reinterpret_as_u8(cv::v_uint16x8(
                       pair_at(at[0] + step), pair_at(at[1] + step), pair_at(at[2] + step),
                       pair_at(at[3] + step), pair_at(at[4] + step), pair_at(at[5] + step),
                       pair_at(at[6] + step), pair_at(at[7] + step))),
                   bottom_lo, bottom_hi);
      const cv::v_uint16x8 f = cv::v_load(fraction + u);
      const cv::v_uint16x8 fx = f & low_bits, fy = f >> cv::INTER_BITS;
      const cv::v_uint16x8 gx = whole - fx, gy = whole - fy;
      cv::v_uint16x8 top_w_lo, top_w_hi, bottom_w_lo, bottom_w_hi;
      cv::v_zip(cv::v_mul_wrap(gx, gy), cv::v_mul_wrap(fx, gy), top_w_lo, top_w_hi);
      cv::v_zip(cv::v_mul_wrap(gx, fy), cv::v_mul_wrap(fx, fy), bottom_w_lo, bottom_w_hi);
      auto weighed = [&](const cv::v_uint16x8& top, const cv::v_uint16x8& top_w,
                         const cv::v_uint16x8& bottom, const cv::v_uint16x8& bottom_w) {
        using cv::v_reinterpret_as_s16;
        return cv::v_shr<2 * cv::INTER_BITS>(
            cv::v_dotprod(v_reinterpret_as_s16(top), v_reinterpret_as_s16(top_w)) +
            cv::v_dotprod(v_reinterpret_as_s16(bottom), v_reinterpret_as_s16(bottom_w)) + half);
      };
      cv::v_pack_store(out + u, cv::v_pack_u(weighed(top_lo, top_w_lo, bottom_lo, bottom_w_lo),
                                             weighed(top_hi, top_w_hi, bottom_hi, bottom_w_hi)));
    }
    for (; u < dst.cols; ++u) {
      const std::uint8_t* p = pixels + xy[2 * u + 1] * step + xy[2 * u];
      const int fx = fraction[u] & (cv::INTER_TAB_SIZE - 1), fy = fraction[u] >> cv::INTER_BITS;
      const int gx = cv::INTER_TAB_SIZE - fx, gy = cv::INTER_TAB_SIZE - fy;
      out[u] = static_cast<std::uint8_t>((p[0] * gx * gy + p[1] * fx * gy + p[step] * gx * fy +
                                          p[step + 1] * fx * fy + (1 << 9)) >>
                                         (2 * cv::INTER_BITS));
    }
  }
}

}  // namespace

bool SameCamera(const camera::CameraModel& a, const camera::CameraModel& b) {
  return a.width == b.width && a.height == b.height && a.fx == b.fx && a.fy == b.fy &&
         a.cx == b.cx && a.cy == b.cy && a.distortion == b.distortion;
}

std::vector<CameraWarp> MakeCameraWarps(const camera::CameraModel& camera,
                                        std::span<const int> supersamplings) {
  std::vector<CameraWarp> warps;
  for (const int ss : supersamplings) {
    assert(ss >= 1);
    CameraWarp& warp = warps.emplace_back();
    warp.camera = camera;
    warp.supersampling = ss;
    warp.pinhole = camera;
    warp.pinhole.distortion = {};
    warp.pinhole = warp.pinhole.ScaledTo(camera.width * ss, camera.height * ss);
  }
  if (!HasDistortion(camera)) return warps;

  // Undistorted rays of every output pixel, and their extent. A polynomial lens model can fold
  // over near the corners (the thesis's k3 = -1.03 does beyond a distorted radius of 0.68, the
  // last few pixels of the bottom-right corner): no ray lands there, and those pixels take the
  // ray of the nearest pixel inward that has one.
  cv::Mat rays(camera.height, camera.width, CV_32FC2);
  cv::Mat valid(camera.height, camera.width, CV_8U);
  std::vector<Eigen::Vector2d> pixels(camera.width), row_rays(camera.width);
  for (int v = 0; v < camera.height; ++v) {
    for (int u = 0; u < camera.width; ++u) pixels[u] = {u, v};
    camera.Undistort(pixels, row_rays);
    for (int u = 0; u < camera.width; ++u) {
      const Eigen::Vector2d& xy = row_rays[u];
      const bool ok =
          xy.allFinite() && (camera.Project({xy.x(), xy.y(), 1.0}) - Eigen::Vector2d(u, v)).norm() <
                                kMaxReprojectionPx;
      rays.at<cv::Vec2f>(v, u) = {static_cast<float>(xy.x()), static_cast<float>(xy.y())};
      valid.at<std::uint8_t>(v, u) = ok;
    }
  }
  double x_min = INFINITY, x_max = -INFINITY, y_min = INFINITY, y_max = -INFINITY;
  for (int v = 0; v < camera.height; ++v) {
    for (int u = 0; u < camera.width; ++u) {
      for (double t = 1.0; !valid.at<std::uint8_t>(v, u) && t > 0.0; t -= 0.002) {
        const int iu = static_cast<int>(std::lround(camera.cx + t * (u - camera.cx)));
        const int iv = static_cast<int>(std::lround(camera.cy + t * (v - camera.cy)));
        if (iu >= 0 && iv >= 0 && iu < camera.width && iv < camera.height &&
            valid.at<std::uint8_t>(iv, iu)) {
          rays.at<cv::Vec2f>(v, u) = rays.at<cv::Vec2f>(iv, iu);
          break;
        }
      }
      const cv::Vec2f xy = rays.at<cv::Vec2f>(v, u);
      x_min = std::min(x_min, static_cast<double>(xy[0]));
      x_max = std::max(x_max, static_cast<double>(xy[0]));
      y_min = std::min(y_min, static_cast<double>(xy[1]));
      y_max = std::max(y_max, static_cast<double>(xy[1]));
    }
  }
  // The pinhole keeps fx, fy (the same sampling density at the centre) and grows to hold every
  // ray plus a margin for the bilinear reads at the edge.
  constexpr double kMarginPx = 2.0;
  camera::CameraModel pinhole = camera;
  pinhole.distortion = {};
  pinhole.cx = std::ceil(-x_min * camera.fx + kMarginPx);
  pinhole.cy = std::ceil(-y_min * camera.fy + kMarginPx);
  pinhole.width = static_cast<int>(std::ceil(pinhole.cx + x_max * camera.fx + kMarginPx));
  pinhole.height = static_cast<int>(std::ceil(pinhole.cy + y_max * camera.fy + kMarginPx));

  for (CameraWarp& warp : warps) {
    const int ss = warp.supersampling;
    warp.pinhole = pinhole.ScaledTo(pinhole.width * ss, pinhole.height * ss);
    // The rays of the supersampled pixels, interpolated between the exact rays of the output's
    // pixels (the field is smooth; inverting the lens at every sub-pixel would cost ss^2 times
    // as much). cv::resize aligns pixel centres as CameraModel::ScaledTo does.
    cv::Mat fine_rays = rays;
    if (ss > 1) {
      cv::resize(rays, fine_rays, cv::Size(camera.width * ss, camera.height * ss), 0, 0,
                 cv::INTER_LINEAR);
    }
    FixedPointMaps(fine_rays, warp.pinhole, warp.map1, warp.map2);
    warp.reads_inside = ReadsInside(warp.map1, warp.pinhole.width, warp.pinhole.height);
    BlockBounds(warp.map1, warp.block_lo, warp.block_hi);
  }
  return warps;
}

CameraWarp MakeCameraWarp(const camera::CameraModel& camera, int supersampling) {
  return std::move(MakeCameraWarps(camera, std::span(&supersampling, 1)).front());
}

cv::Mat CameraWarp::Apply(const cv::Mat& pinhole_image, const cv::Scalar& border) const {
  if (map1.empty()) return pinhole_image.clone();
  cv::Mat out;
  if (FastPath(pinhole_image)) {
    RemapGreyInside(pinhole_image, map1, map2, out);
    return out;
  }
  cv::remap(pinhole_image, out, map1, map2, cv::INTER_LINEAR, cv::BORDER_CONSTANT, border);
  return out;
}

bool CameraWarp::FastPath(const cv::Mat& pinhole_image) const {
  return reads_inside && pinhole_image.type() == CV_8UC1 && pinhole_image.cols == pinhole.width &&
         pinhole_image.rows == pinhole.height && pinhole_image.step < (1 << 15);
}

cv::Rect CameraWarp::PinholeRectFor(const cv::Rect& output) const {
  if (map1.empty()) return output;  // the pinhole is the output
  if (output.empty()) return {};
  // map1 holds each output pixel's bilinear read's top-left pixel; it reads that and the next.
  // Along each row: map1's pairs up to the first whole block, the blocks' bounds, map1's pairs
  // after the last; four (x, y) pairs at a time, x in the even lanes and y in the odd ones.
  cv::v_int16x8 lo = cv::v_setall_s16(SHRT_MAX), hi = cv::v_setall_s16(SHRT_MIN);
  int x_lo = INT_MAX, x_hi = INT_MIN, y_lo = INT_MAX, y_hi = INT_MIN;
  auto scan = [&](const short* lows, const short* highs, int pairs) {
    int k = 0;
    for (; k + 4 <= pairs; k += 4) {
      lo = cv::v_min(lo, cv::v_load(lows + 2 * k));
      hi = cv::v_max(hi, cv::v_load(highs + 2 * k));
    }
    for (; k < pairs; ++k) {
      x_lo = std::min<int>(x_lo, lows[2 * k]);
      y_lo = std::min<int>(y_lo, lows[2 * k + 1]);
      x_hi = std::max<int>(x_hi, highs[2 * k]);
      y_hi = std::max<int>(y_hi, highs[2 * k + 1]);
    }
  };
  const int u0 = output.x, u1 = output.x + output.width;
  const int b0 = (u0 + kBoundsBlock - 1) / kBoundsBlock, b1 = u1 / kBoundsBlock;
  for (int v = output.y; v < output.y + output.height; ++v) {
    const short* row = map1.ptr<short>(v);
    if (b0 < b1) {
      scan(row + 2 * u0, row + 2 * u0, b0 * kBoundsBlock - u0);
      scan(block_lo.ptr<short>(v, b0), block_hi.ptr<short>(v, b0), b1 - b0);
      scan(row + 2 * b1 * kBoundsBlock, row + 2 * b1 * kBoundsBlock, u1 - b1 * kBoundsBlock);
    } else {
      scan(row + 2 * u0, row + 2 * u0, u1 - u0);
    }
  }
  alignas(16) short lows[8], highs[8];
  cv::v_store_aligned(lows, lo);
  cv::v_store_aligned(highs, hi);
  for (int k = 0; k < 8; k += 2) {
    x_lo = std::min<int>(x_lo, lows[k]);
    y_lo = std::min<int>(y_lo, lows[k + 1]);
    x_hi = std::max<int>(x_hi, highs[k]);
    y_hi = std::max<int>(y_hi, highs[k + 1]);
  }
  return cv::Rect(x_lo, y_lo, x_hi - x_lo + 2, y_hi - y_lo + 2) &
         cv::Rect(0, 0, pinhole.width, pinhole.height);
}

void CameraWarp::ApplyRegion(const cv::Mat& pinhole_image, const cv::Rect& output,
                             const cv::Scalar& border, cv::Mat& out) const {
  if (map1.empty()) {
    pinhole_image(output).copyTo(out);
    return;
  }
  // cv::remap reads each output pixel's maps alone: the rectangle's pixels come out as in the
  // whole image's.
  if (FastPath(pinhole_image)) {
    RemapGreyInside(pinhole_image, map1(output), map2(output), out);
    return;
  }
  cv::remap(pinhole_image, out, map1(output), map2(output), cv::INTER_LINEAR, cv::BORDER_CONSTANT,
            border);
}

}  // namespace otslam::sim
