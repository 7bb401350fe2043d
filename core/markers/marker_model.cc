#include "core/markers/marker_model.h"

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
  // fillConvexPoly with 8 fractional bits and pixel centres at +0.5: a model coordinate m lies
  // at pixel coordinate quiet + m * square / 255 - 0.5 in OpenCV's centre convention.
  constexpr int kShift = 8;
  const double scale = static_cast<double>(square_px) / kModelSide;
  auto to_fixed = [&](const Eigen::Vector2d& m) {
    return cv::Point(cvRound((quiet_zone_px + m.x() * scale - 0.5) * (1 << kShift)),
                     cvRound((quiet_zone_px + m.y() * scale - 0.5) * (1 << kShift)));
  };
  const ModelPoints& model = MarkerModelPoints(id);
  const cv::Point triangle[3] = {to_fixed(model[2]), to_fixed(model[3]),
                                 to_fixed({kModelSide / 2, kModelSide / 2})};
  cv::fillConvexPoly(image, triangle, 3, cv::Scalar(255), cv::LINE_AA, kShift);
  return image;
}

}  // namespace otslam::markers
