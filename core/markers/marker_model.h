// The four order-type markers of the thesis (Table 2.1): a black square with a white triangle
// inside. Six points label a marker: the square's four corners and two triangle vertices (the
// triangle's third vertex is the square's centre and carries no label). Model coordinates run
// 0..255 across the square, x to the right and y downwards as printed, which is also how the
// bitmap below is laid out, so an upright photo of a print preserves the points' orientation.
//
// Marker frame (metres): origin at the square's centre, x along model +x, y along model +y,
// z = x cross y, pointing into the surface the marker is stuck on. A camera looking straight at
// an upright marker sees it with R = identity (OpenCV camera frame). See docs/conventions.md.
#pragma once

#include <Eigen/Core>
#include <array>
#include <opencv2/core/mat.hpp>

namespace otslam::markers {

constexpr int kNumMarkerIds = 4;  // IDs 1..4; 5 means "well-formed but none of these"
constexpr int kUnknownMarkerId = 5;
constexpr int kPointsPerMarker = 6;
constexpr double kModelSide = 255.0;  // model units across the black square

using ModelPoints = std::array<Eigen::Vector2d, kPointsPerMarker>;

// Table 2.1, in label order. Precondition: 1 <= id <= 4.
const ModelPoints& MarkerModelPoints(int id);

struct MarkerGeometry {
  double side_m = 0.10;         // black square's side (the thesis printed 10 cm)
  double quiet_zone_m = 0.025;  // white border around the square, each side
};
MarkerGeometry DefaultMarkerGeometry();

// Model point (0..255) to the marker frame (metres, z = 0).
Eigen::Vector3d ModelToMarkerFrame(const Eigen::Vector2d& model, double side_m);
std::array<Eigen::Vector3d, kPointsPerMarker> MarkerFramePoints(int id, double side_m);

// The printed marker as an 8-bit grey image: white quiet zone, black square of
// `square_px` x `square_px`, white triangle. Pixel (c, r) covers model x in
// [c, c+1) * 255 / square_px (plus the quiet zone offset), so model (0,0) is the outer corner of
// the first black pixel. Edges are anti-aliased.
cv::Mat RenderMarkerBitmap(int id, int square_px, int quiet_zone_px);

}  // namespace otslam::markers
