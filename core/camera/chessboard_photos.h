// Test support, not part of otslam_core: photos of a printed chessboard as a real camera with
// lens distortion would take them, with known poses, so calibration can be checked against the
// camera that took them. Each pixel integrates the board over its area (exactly where it is
// uniform, by 8x8 samples where an edge crosses it) through the camera's distortion, then
// Gaussian sensor noise is added.
#pragma once

#include <Eigen/Core>
#include <opencv2/core/mat.hpp>
#include <random>
#include <vector>

#include "core/camera/calibration.h"
#include "core/camera/camera_model.h"

namespace otslam::camera {

struct BoardPose {
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();  // board frame to camera frame
  Eigen::Vector3d t = Eigen::Vector3d::Zero();      // metres; board origin: the first corner
};

struct BoardLook {
  double black = 30, white = 220, background = 110;  // grey levels
  double noise_sigma = 2.0;                          // grey levels
};

class ChessboardPhotographer {
 public:
  // Precomputes the camera's ray through every pixel corner.
  ChessboardPhotographer(const CameraModel& camera, const ChessboardSpec& board);

  // The board's frame: x along its rows, y down its columns, z into the board, origin at the
  // first inner corner (OpenCV's object points are (c, r, 0) * square). The printed board has
  // one square of white paper around its outer squares.
  cv::Mat Photograph(const BoardPose& pose, const BoardLook& look, std::mt19937* rng) const;

  // Poses 0.3 to 0.6 m away, tilted up to 35 degrees, that keep the board and its paper border
  // in the picture, reaching into its corners and edges. Deterministic for a seed.
  std::vector<BoardPose> VariedPoses(int count, uint32_t seed) const;

  // True when the whole paper (board and border) is in the picture.
  bool InView(const BoardPose& pose) const;

 private:
  CameraModel camera_;
  ChessboardSpec board_;
  Eigen::Vector2d max_ray_;          // largest |x|, |y| of a ray through the picture
  std::vector<double> corner_rays_;  // x, y of (width + 1) x (height + 1) corners, row by row
};

}  // namespace otslam::camera
