// The second pass's edge points on a short, nearly axis-aligned side whose pixels are the exact
// box filter of the ink, as a camera's are: the fitted line must not turn with the edge's phase
// against the pixel grid (with EdgeFitOptions::pixel_sums; the default still does).
#include "core/markers/edge_lines.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

namespace otslam::markers {
namespace {

constexpr double kDark = 40.0, kLight = 220.0;

camera::CameraModel Pinhole(int width, int height) {
  camera::CameraModel camera;
  camera.width = width;
  camera.height = height;
  camera.fx = camera.fy = 400.0;
  camera.cx = width / 2.0;
  camera.cy = height / 2.0;
  return camera;
}

// Ink below the line y = y0 + slope (x - x0) (pixel centres at integers, y down), each pixel the
// mean of the ink over its cell (the integral of the clamped height of ink in each column of
// the cell, by the midpoint rule at 1/256 pixel), rounded to grey levels.
cv::Mat BoxFilteredHalfPlane(int width, int height, double x0, double y0, double slope) {
  constexpr int kColumns = 256;
  cv::Mat grey(height, width, CV_8UC1);
  for (int j = 0; j < height; ++j) {
    for (int i = 0; i < width; ++i) {
      double ink = 0.0;
      for (int k = 0; k < kColumns; ++k) {
        const double x = i - 0.5 + (k + 0.5) / kColumns;
        ink += std::clamp(j + 0.5 - (y0 + slope * (x - x0)), 0.0, 1.0);
      }
      ink /= kColumns;
      grey.at<uint8_t>(j, i) = cv::saturate_cast<uint8_t>(kLight - ink * (kLight - kDark));
    }
  }
  return grey;
}

struct Lean {
  double worst_end_px = 0.0;  // largest distance of a true end from the fitted line
  int fitted = 0;
};

// A side of 24 px at `angle_deg` from the x axis (or, `transposed`, from the y axis), fitted
// from its true ends at eight phases an eighth of a pixel apart.
Lean FitShortSide(double angle_deg, bool transposed, const EdgeFitOptions& options) {
  constexpr int kWidth = 80, kHeight = 48;
  constexpr double kLengthPx = 24.0, kMarginPx = 2.0;
  const double slope = std::tan(angle_deg * M_PI / 180.0);
  Lean lean;
  for (int phase = 0; phase < 8; ++phase) {
    const double x0 = 28.3, y0 = 24.0 + phase / 8.0;
    cv::Mat grey = BoxFilteredHalfPlane(kWidth, kHeight, x0, y0, slope);
    Eigen::Vector2d a(x0, y0),
        b(x0 + kLengthPx / std::hypot(1.0, slope), y0 + slope * kLengthPx / std::hypot(1.0, slope));
    camera::CameraModel camera = Pinhole(kWidth, kHeight);
    bool dark_on_left = false;  // a -> b runs right: the ink below is on its right
    if (transposed) {
      cv::transpose(grey, grey);
      camera = Pinhole(kHeight, kWidth);
      a = a.reverse().eval();
      b = b.reverse().eval();
      dark_on_left = true;  // the mirror swaps the sides
    }
    const UndistortionGrid grid(camera, 8);
    const std::optional<EdgeLine> line =
        FitEdgeLine(grey, grid, a, b, dark_on_left, kMarginPx, kMarginPx, options);
    if (!line) continue;
    ++lean.fitted;
    for (const Eigen::Vector2d& end : {a, b}) {
      const Eigen::Vector2d xy((end.x() - camera.cx) / camera.fx,
                               (end.y() - camera.cy) / camera.fy);
      lean.worst_end_px =
          std::max(lean.worst_end_px, std::abs(line->normal.dot(xy) - line->offset) * camera.fx);
    }
  }
  return lean;
}

// Sums of pixel rows keep the ends of such a side within 0.01 px of the true line, the grey
// levels' rounding included (0.0015 px at the most).
TEST(EdgeLines, ShortBoxFilteredSideDoesNotLeanWithPhaseByPixelSums) {
  EdgeFitOptions options;
  options.pixel_sums = true;
  for (const bool transposed : {false, true}) {
    for (const double angle_deg : {-3.0, 1.0, 2.0, 8.0, 30.0}) {
      const Lean lean = FitShortSide(angle_deg, transposed, options);
      SCOPED_TRACE(testing::Message() << angle_deg << " degrees, transposed " << transposed);
      EXPECT_EQ(lean.fitted, 8);
      EXPECT_LT(lean.worst_end_px, 0.01);
    }
  }
}

// Documents the default fit's lean (session 14), which the pixel sums remove: its area
// profiles of interpolated samples put the ends of such sides up to 0.029 px off the true line
// (0.017-0.029 px at -3, 1, 2 and 30 degrees). When the default becomes the pixel sums, this
// test fails and goes.
TEST(EdgeLines, DefaultFitOfAShortBoxFilteredSideLeansWithPhase) {
  double worst = 0.0;
  for (const double angle_deg : {-3.0, 1.0, 2.0, 30.0}) {
    const Lean lean = FitShortSide(angle_deg, false, EdgeFitOptions{});
    EXPECT_EQ(lean.fitted, 8);
    worst = std::max(worst, lean.worst_end_px);
  }
  EXPECT_GT(worst, 0.015);
}

// A side of 31 px (22 between its margins), blurred as the simulator's optics blur it (0.5 px)
// and read through noise of sigma 2 grey levels in 200 draws: the RMS distance of its true ends
// from the fitted line. The facing of a near-frontal marker at 2 m moves by a degree for three
// hundredths of a pixel of side length, so this noise, on its nearly axis-aligned sides, is its
// facing's noise.
double NoisyEndRms(double angle_deg, const EdgeFitOptions& options) {
  constexpr int kWidth = 80, kHeight = 48;
  const double slope = std::tan(angle_deg * M_PI / 180.0);
  const double x0 = 28.3, y0 = 24.2, length = 31.0;
  cv::Mat blurred;
  BoxFilteredHalfPlane(kWidth, kHeight, x0, y0, slope).convertTo(blurred, CV_64F);
  cv::GaussianBlur(blurred, blurred, cv::Size(0, 0), 0.5);
  const Eigen::Vector2d a(x0, y0),
      b(x0 + length / std::hypot(1.0, slope), y0 + slope * length / std::hypot(1.0, slope));
  const camera::CameraModel camera = Pinhole(kWidth, kHeight);
  const UndistortionGrid grid(camera, 8);
  cv::RNG rng(7);
  double sum_sq = 0.0;
  int ends = 0;
  for (int draw = 0; draw < 200; ++draw) {
    cv::Mat noise(blurred.size(), CV_64F), grey;
    rng.fill(noise, cv::RNG::NORMAL, 0.0, 2.0);
    cv::Mat(blurred + noise).convertTo(grey, CV_8U);
    const std::optional<EdgeLine> line = FitEdgeLine(grey, grid, a, b, false, 4.5, 4.5, options);
    if (!line) continue;
    for (const Eigen::Vector2d& end : {a, b}) {
      const Eigen::Vector2d xy((end.x() - camera.cx) / camera.fx,
                               (end.y() - camera.cy) / camera.fy);
      const double e = (line->normal.dot(xy) - line->offset) * camera.fx;
      sum_sq += e * e;
      ++ends;
    }
  }
  EXPECT_EQ(ends, 400) << angle_deg << " degrees";
  return std::sqrt(sum_sq / std::max(ends, 1));
}

// Within a few degrees of the pixel grid (a frontal marker's sides) the pixel sums must read the
// side no noisier than the area profiles. Session 15: 0.014 / 0.013 px against 0.026 (its lean
// included) / 0.014 at 0.3 and 2 degrees; a window of +-2 px with the levels at its end cells, as
// session 14 had it, read 0.018 / 0.017, which made the facing of near-frontal markers at 2 m a
// third noisier than the area profiles' (docs/detector.md). Steeper the sums' window widens with
// the slant: at 10 and 30 degrees 0.013 / 0.016 px against 0.013 / 0.012.
TEST(EdgeLines, PixelSumsReadANoisySideNearTheGridNoNoisierThanTheAreaProfiles) {
  EdgeFitOptions sums;
  sums.pixel_sums = true;
  for (const double angle_deg : {0.3, 2.0}) {
    EXPECT_LE(NoisyEndRms(angle_deg, sums), NoisyEndRms(angle_deg, EdgeFitOptions{}))
        << angle_deg << " degrees";
  }
}

}  // namespace
}  // namespace otslam::markers
