// The white triangle inside a found black square, looked for where it is easiest to see: on the
// square's interior resampled in model coordinates (0..255 across the square), where
// perspective is undone and a small or steeply tilted marker's triangle keeps its shape. At 40 px
// a triangle side is 8 to 20 pixels and its sharp tips are blurred away, too little for lines
// fitted to its own sides; in the resampled patch a mid-grey threshold between the square's ink
// and the quiet zone's paper outlines it well enough to read the order type, and the points the
// detector reports for a known marker then come from the square (detector.cc).
#pragma once

#include <Eigen/Core>
#include <array>
#include <opencv2/core/mat.hpp>
#include <optional>

#include "core/camera/camera_model.h"

namespace otslam::markers {

struct SquareInteriorOptions {
  // Samples across the resampled square: finer than the pixels up to 64 px, so that a 40 px
  // marker's triangle outline has enough points to fit its sides to (at 48 a few tilted 40 px
  // markers were missed); coarser above, where the triangle is big and the label points come
  // from the square's sides anyway.
  int samples = 64;
  // The patch's outer band left out of the search, fraction of the side: the quiet zone's light
  // bleeds this far in through blur at 40 px. No triangle vertex of Table 2.1 is this close to
  // an edge (the nearest, marker 1's (145, 18), is at 7 %).
  double edge_band = 0.04;
};

struct InteriorTriangle {
  // Model units, the centre vertex (nearest the square's centre) first, then the farthest from
  // it, then the farthest from the line through those two.
  std::array<Eigen::Vector2d, 3> vertices;
  double area = 0.0;          // of the triangle through `vertices`, model units squared
  double outline_area = 0.0;  // of the light region's outline, model units squared
  // The farthest the outline strays from the triangle's sides, model units: about the blur for
  // a triangle, more for any other shape.
  double outline_deviation = 0.0;
};

// `model_to_xy` maps model coordinates (x, y in 0..255, homogeneous) to undistorted normalised
// image coordinates of `camera`. Nullopt when the square's interior holds no light region or
// the quiet zone is not lighter than the ink.
std::optional<InteriorTriangle> FindInteriorTriangle(const cv::Mat& grey,
                                                     const camera::CameraModel& camera,
                                                     const Eigen::Matrix3d& model_to_xy,
                                                     const SquareInteriorOptions& options);

}  // namespace otslam::markers
