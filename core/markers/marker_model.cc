#include "core/markers/marker_model.h"

#include <algorithm>
#include <cassert>
#include <opencv2/imgproc.hpp>

namespace otslam::markers {

const ModelPoints& MarkerModelPoints(int id) {
  static const std::array<ModelPoints, kNumMarkerIds> kTable = {{
      {{{0, 0}, {255, 0}, {145, 18}, {92, 54}, {255, 255}, {0, 255}}},
      {{{255, 255}, {0, 255}, {90, 199}, {165, 199}, {0, 0}, {255, 0}}},
      {{{255, 255}, {0, 255}, {80, 221}, {81, 127}, {0, 0}, {255, 0}}},
      {{{0, 255}, {0, 0}, {44, 86}, {127, 25}, {255, 0}, {255, 255}}},
  }};
  assert(id >= 1 && id <= kNumMarkerIds);
  return kTable[id - 1];
}

MarkerGeometry DefaultMarkerGeometry() { return MarkerGeometry{}; }

Eigen::Vector3d ModelToMarkerFrame(const Eigen::Vector2d& model, double side_m) {
  const double scale = side_m / kModelSide;
  return {(model.x() - kModelSide / 2) * scale, (model.y() - kModelSide / 2) * scale, 0.0};
}

std::array<Eigen::Vector3d, kPointsPerMarker> MarkerFramePoints(int id, double side_m) {
  std::array<Eigen::Vector3d, kPointsPerMarker> out;
  const ModelPoints& model = MarkerModelPoints(id);
  for (int i = 0; i < kPointsPerMarker; ++i) out[i] = ModelToMarkerFrame(model[i], side_m);
  return out;
}

cv::Mat RenderMarkerBitmap(int id, int square_px, int quiet_zone_px) {
  assert(square_px > 0 && quiet_zone_px >= 0);
  const int size = square_px + 2 * quiet_zone_px;
  cv::Mat image(size, size, CV_8UC1, cv::Scalar(255));
  cv::rectangle(image, cv::Rect(quiet_zone_px, quiet_zone_px, square_px, square_px), cv::Scalar(0),
                cv::FILLED);
  // OpenCV's anti-aliased fill grows a polygon by about a pixel, which moved the triangle's
  // vertices by a pixel in the bitmap. Instead the triangle's bounding box is filled without
  // anti-aliasing at kSuper times the resolution and area-averaged down: each pixel's grey is
  // its covered fraction to within 1/kSuper. At the fine scale, model coordinate m lies at
  // (quiet + m * square / 255) * kSuper - 0.5 in OpenCV's pixel-centre convention.
  constexpr int kSuper = 16;
  constexpr int kShift = 8;
  const double scale = static_cast<double>(square_px) / kModelSide;
  const ModelPoints& model = MarkerModelPoints(id);
  const Eigen::Vector2d vertices[3] = {model[2], model[3], {kModelSide / 2, kModelSide / 2}};
  double x0 = size, y0 = size, x1 = 0, y1 = 0;
  for (const auto& v : vertices) {
    x0 = std::min(x0, quiet_zone_px + v.x() * scale);
    y0 = std::min(y0, quiet_zone_px + v.y() * scale);
    x1 = std::max(x1, quiet_zone_px + v.x() * scale);
    y1 = std::max(y1, quiet_zone_px + v.y() * scale);
  }
  const cv::Rect box = cv::Rect(cv::Point(static_cast<int>(x0), static_cast<int>(y0)),
                                cv::Point(static_cast<int>(x1) + 2, static_cast<int>(y1) + 2)) &
                       cv::Rect(0, 0, size, size);
  cv::Mat fine(box.height * kSuper, box.width * kSuper, CV_8UC1);
  cv::resize(image(box), fine, fine.size(), 0, 0, cv::INTER_NEAREST);
  cv::Point triangle[3];
  for (int k = 0; k < 3; ++k) {
    const double fx = (quiet_zone_px + vertices[k].x() * scale - box.x) * kSuper - 0.5;
    const double fy = (quiet_zone_px + vertices[k].y() * scale - box.y) * kSuper - 0.5;
    triangle[k] = cv::Point(cvRound(fx * (1 << kShift)), cvRound(fy * (1 << kShift)));
  }
  cv::fillConvexPoly(fine, triangle, 3, cv::Scalar(255), cv::LINE_8, kShift);
  cv::resize(fine, image(box), box.size(), 0, 0, cv::INTER_AREA);
  return image;
}

}  // namespace otslam::markers
