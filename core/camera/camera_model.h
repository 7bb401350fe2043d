// The pinhole camera with OpenCV's 5-parameter lens distortion, shared by the detector, the
// pose solver and the simulator's renderer so that all three agree on what a pixel means.
// Files are OpenCV FileStorage YAML with the keys camera_matrix, distortion_coefficients,
// image_width and image_height (what OpenCV's own calibration samples write), read with
// yaml-cpp and written with OpenCV.
#pragma once

#include <Eigen/Core>
#include <array>
#include <filesystem>
#include <opencv2/core.hpp>
#include <span>
#include <string>

namespace otslam::camera {

struct CameraModel {
  int width = 640;
  int height = 480;
  double fx = 0.0, fy = 0.0, cx = 0.0, cy = 0.0;  // pixels; pixel centres at integers
  std::array<double, 5> distortion{};             // k1 k2 p1 p2 k3

  cv::Matx33d K() const { return {fx, 0.0, cx, 0.0, fy, cy, 0.0, 0.0, 1.0}; }
  cv::Mat DistortionCoefficients() const;  // 1x5 CV_64F

  // Camera-frame point (OpenCV: x right, y down, z forward; metres) to distorted pixel.
  // Precondition: p.z() > 0.
  Eigen::Vector2d Project(const Eigen::Vector3d& p) const;
  // Distorted pixel to the normalised ray (x/z, y/z) by iterative inversion.
  Eigen::Vector2d Undistort(const Eigen::Vector2d& pixel) const;
  // Undistort of each of `pixels` into `rays` (the same size), the same values, about twice as
  // fast: two pixels' iterations at a time (a lens map inverts every pixel of an image).
  void Undistort(std::span<const Eigen::Vector2d> pixels, std::span<Eigen::Vector2d> rays) const;

  // The same lens at another resolution (K scales with the image; distortion is unchanged).
  CameraModel ScaledTo(int new_width, int new_height) const;

  // False with a reason for non-positive sizes or focal lengths, non-finite values, or a
  // principal point outside the image.
  bool IsValid(std::string* error) const;
};

// The thesis's calibration (section 3.2): 37 chessboard images, 640x480.
CameraModel ThesisCamera();

// Throws io::InputError naming the file and the key on a missing or malformed file.
CameraModel LoadCameraModel(const std::filesystem::path& file);
// Written atomically (write, then rename).
void SaveCameraModel(const std::filesystem::path& file, const CameraModel& model);

}  // namespace otslam::camera
