// Sub-pixel straight edges for the detector. A side of the square or of the triangle is straight
// on the paper, so it is straight in undistorted image coordinates, not in pixels: edge points
// are found in the photo (the gradient peak of a grey-level profile across the edge), mapped to
// undistorted coordinates, and a line is fitted there through their principal component. The
// vertices are intersections of these lines, so every edge pixel along a side contributes.
#pragma once

#include <Eigen/Core>
#include <opencv2/core/mat.hpp>
#include <optional>
#include <vector>

#include "core/camera/camera_model.h"

namespace otslam::markers {

// Distorted pixel -> undistorted normalised coordinates, tabulated every `step_px` pixels and
// interpolated bilinearly (error far below 0.01 px for ordinary lenses). Building it costs a few
// thousand exact inversions; Lookup costs one interpolation.
class UndistortionGrid {
 public:
  UndistortionGrid(const camera::CameraModel& camera, int step_px);
  Eigen::Vector2d Lookup(const Eigen::Vector2d& pixel) const;
  const camera::CameraModel& camera() const { return camera_; }

 private:
  camera::CameraModel camera_;
  int step_px_;
  int cols_, rows_;
  std::vector<Eigen::Vector2d> table_;
};

// The grid for `camera` at step 8, built on first use and kept (one per thread) while the same
// camera keeps coming.
const UndistortionGrid& CachedUndistortionGrid(const camera::CameraModel& camera);

// A line n . x = d in undistorted normalised coordinates (|n| = 1).
struct EdgeLine {
  Eigen::Vector2d normal = Eigen::Vector2d::UnitX();
  double offset = 0.0;
};

struct EdgeFitOptions {
  double search_px = 2.5;  // half-length of the first profiles across the coarse edge
  // Pixels between the first profiles: they only place the second ones, for which the line they
  // give need not be better than a few tenths of a pixel.
  double coarse_spacing_px = 2.0;
  double refine_search_px = 1.5;  // half-length of the second profiles across the fitted line
  double min_gradient = 8;  // grey levels per pixel at the steepest rise for a profile to count
  double max_rms_px = 0.5;  // RMS of the edge points about the line above which it is not straight
  // Half-width of the window over which the second profiles locate the edge by area (0: by the
  // mid-grey crossing alone). It must hold the blurred step and nothing else.
  double area_half_px = 1.5;
  // The second pass by sums of pixel rows (or columns) across the edge instead of area profiles
  // of interpolated samples: exact for box-filtered pixels at any phase, so a short side does not
  // lean (docs/detector.md, "Edges by pixel sums"). Off: the simulator's 2x2 photos are not box
  // filtered, and on them it reads near-frontal distant markers' facing worse than the area
  // profiles do.
  bool pixel_sums = false;
  // Half-width (pixels, plus half the edge's slant across a pixel) of those sums, and the cells
  // between the window and the two whose grey levels are the step's dark and light. The window
  // need not hold the whole blurred step: centred on the edge, a blur symmetric about it leaves
  // as much outside on either side, and the sum still reads the edge. Narrow, it sums less
  // noise; the levels, 3-3.5 px from the edge, lie on the step's plateaus (a window of +-2 px
  // with levels at its ends read the facing of near-frontal markers at 2 m with a third more
  // noise than the area profiles: docs/detector.md).
  double strip_half_px = 1.0;
  int strip_level_gap = 2;
};

// Fits the edge that runs near the segment from `a` to `b` (full-resolution pixels), with the
// darker side on the left of a -> b as the image is drawn (x right, y down) when
// `dark_on_left`, else on the right. Profiles start `margin_a_px` after a and stop
// `margin_b_px` before b, to keep clear of the neighbouring edges at the vertices. Nullopt when
// fewer than three profiles find the edge.
std::optional<EdgeLine> FitEdgeLine(const cv::Mat& grey, const UndistortionGrid& grid,
                                    const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                                    bool dark_on_left, double margin_a_px, double margin_b_px,
                                    const EdgeFitOptions& options);

// Where two lines cross (undistorted normalised coordinates); nullopt if nearly parallel.
std::optional<Eigen::Vector2d> Intersect(const EdgeLine& a, const EdgeLine& b);

}  // namespace otslam::markers
