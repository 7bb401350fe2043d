#include "sim/camera_warp.h"

#include <algorithm>
#include <cassert>
#include <climits>
#include <cmath>
#include <cstdint>
#include <opencv2/imgproc.hpp>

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
  for (int v = 0; v < camera.height; ++v) {
    for (int u = 0; u < camera.width; ++u) {
      const Eigen::Vector2d xy = camera.Undistort({u, v});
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
  }
  return warps;
}

CameraWarp MakeCameraWarp(const camera::CameraModel& camera, int supersampling) {
  return std::move(MakeCameraWarps(camera, std::span(&supersampling, 1)).front());
}

cv::Mat CameraWarp::Apply(const cv::Mat& pinhole_image, const cv::Scalar& border) const {
  if (map1.empty()) return pinhole_image.clone();
  cv::Mat out;
  cv::remap(pinhole_image, out, map1, map2, cv::INTER_LINEAR, cv::BORDER_CONSTANT, border);
  return out;
}

cv::Rect CameraWarp::PinholeRectFor(const cv::Rect& output) const {
  if (map1.empty()) return output;  // the pinhole is the output
  // map1 holds each output pixel's bilinear read's top-left pixel; it reads that and the next.
  int x_lo = INT_MAX, x_hi = INT_MIN, y_lo = INT_MAX, y_hi = INT_MIN;
  for (int v = output.y; v < output.y + output.height; ++v) {
    const cv::Vec2s* row = map1.ptr<cv::Vec2s>(v);
    for (int u = output.x; u < output.x + output.width; ++u) {
      x_lo = std::min<int>(x_lo, row[u][0]);
      x_hi = std::max<int>(x_hi, row[u][0]);
      y_lo = std::min<int>(y_lo, row[u][1]);
      y_hi = std::max<int>(y_hi, row[u][1]);
    }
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
  cv::remap(pinhole_image, out, map1(output), map2(output), cv::INTER_LINEAR, cv::BORDER_CONSTANT,
            border);
}

}  // namespace otslam::sim
