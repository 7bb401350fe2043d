#include "core/markers/edge_sharpness.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

namespace otslam::markers {
namespace {

// Profiles across each edge, spread along its middle (clear of the corners, where the
// neighbouring edge's step would enter them).
constexpr std::array<double, 8> kAlongEdge = {0.15, 0.25, 0.35, 0.45, 0.55, 0.65, 0.75, 0.85};
constexpr double kStepPx = 0.5;      // between samples along a profile
constexpr double kMaxReachPx = 6.0;  // each side of the edge, at most
// Into the square, at most this fraction of its side (the white triangle comes nearer to the
// edges than that only at its vertices); out of it, less than the quiet zone's quarter side.
constexpr double kInsideFraction = 0.3;
constexpr double kOutsideFraction = 0.2;
constexpr double kMinRise =
    30.0;  // grey levels from black to the quiet zone for a profile to count

// Bilinear grey value, the point clamped into the photo.
double Sample(const cv::Mat& grey, double x, double y) {
  x = std::clamp(x, 0.0, grey.cols - 1.001);
  y = std::clamp(y, 0.0, grey.rows - 1.001);
  const int x0 = static_cast<int>(x), y0 = static_cast<int>(y);
  const double fx = x - x0, fy = y - y0;
  const uint8_t* r0 = grey.ptr<uint8_t>(y0) + x0;
  const uint8_t* r1 = grey.ptr<uint8_t>(y0 + 1) + x0;
  return (1.0 - fy) * ((1.0 - fx) * r0[0] + fx * r0[1]) + fy * ((1.0 - fx) * r1[0] + fx * r1[1]);
}

bool Inside(const cv::Mat& grey, const Eigen::Vector2d& p) {
  return p.x() >= 0.0 && p.y() >= 0.0 && p.x() <= grey.cols - 1.0 && p.y() <= grey.rows - 1.0;
}

// The step's width along the profile from `from` (inside the square) to `to` (in the quiet
// zone): its rise over its steepest gradient. Nullopt when it leaves the photo or rises too
// little.
std::optional<double> StepWidth(const cv::Mat& grey, const Eigen::Vector2d& from,
                                const Eigen::Vector2d& to) {
  if (!Inside(grey, from) || !Inside(grey, to)) return std::nullopt;
  const double length = (to - from).norm();
  const int n = static_cast<int>(length / kStepPx) + 1;
  if (n < 5) return std::nullopt;
  std::vector<double> profile(n);
  for (int k = 0; k < n; ++k) {
    const Eigen::Vector2d p = from + (to - from) * (k / (n - 1.0));
    profile[k] = Sample(grey, p.x(), p.y());
  }
  const double spacing = length / (n - 1.0);
  const auto [dark, light] = std::minmax_element(profile.begin(), profile.end());
  const double rise = *light - *dark;
  double steepest = 0.0;
  for (int k = 1; k + 1 < n; ++k) {
    steepest = std::max(steepest, (profile[k + 1] - profile[k - 1]) / (2.0 * spacing));
  }
  if (rise < kMinRise || steepest <= 0.0) return std::nullopt;
  return rise / steepest;
}

}  // namespace

std::optional<double> WidestSquareEdgePx(const cv::Mat& grey, const MarkerDetection& detection) {
  if (detection.id < 1 || detection.id > kNumMarkerIds) return std::nullopt;
  // The square's corners in the photo, in order round it: model (0,0), (255,0), (255,255),
  // (0,255).
  const ModelPoints& model = MarkerModelPoints(detection.id);
  const std::array<Eigen::Vector2d, 4> square = {
      Eigen::Vector2d(0, 0), Eigen::Vector2d(kModelSide, 0),
      Eigen::Vector2d(kModelSide, kModelSide), Eigen::Vector2d(0, kModelSide)};
  std::array<Eigen::Vector2d, 4> corner;
  for (int c = 0; c < 4; ++c) {
    for (int i = 0; i < kPointsPerMarker; ++i) {
      if (model[i] == square[c]) corner[c] = detection.points[i];
    }
  }
  const Eigen::Vector2d centre = 0.25 * (corner[0] + corner[1] + corner[2] + corner[3]);
  std::optional<double> widest;
  for (int e = 0; e < 4; ++e) {
    const Eigen::Vector2d a = corner[e], b = corner[(e + 1) % 4];
    const double side = (b - a).norm();
    if (side < 1.0) continue;
    Eigen::Vector2d out(-(b - a).y() / side, (b - a).x() / side);
    if (out.dot(0.5 * (a + b) - centre) < 0.0) out = -out;
    const double inside = std::min(kMaxReachPx, kInsideFraction * side);
    const double outside = std::min(kMaxReachPx, kOutsideFraction * side);
    std::vector<double> widths;
    for (double t : kAlongEdge) {
      const Eigen::Vector2d on = a + t * (b - a);
      if (auto w = StepWidth(grey, on - inside * out, on + outside * out)) widths.push_back(*w);
    }
    if (widths.size() < kAlongEdge.size() / 2) continue;
    std::nth_element(widths.begin(), widths.begin() + widths.size() / 2, widths.end());
    const double median = widths[widths.size() / 2];
    widest = std::max(widest.value_or(0.0), median);
  }
  return widest;
}

}  // namespace otslam::markers
