// Photos with ground truth for the detector's tests and benchmark: printed markers (ours or any
// other bitmap) placed at known poses in front of a camera, rendered through its lens
// distortion at 4x resolution and area-averaged down, on textured, cluttered backgrounds, then
// lit unevenly, blurred and given sensor noise. Only the bitmaps differ between marker systems,
// so every detector sees the same poses.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <memory>
#include <opencv2/core.hpp>
#include <random>
#include <vector>

#include "core/camera/camera_model.h"

namespace otslam::test_support {

// A printable marker: its bitmap (8-bit grey) and where its black square lies in it, in bitmap
// pixel edges (the square spans x in [square.x, square.x + square.width)). The square maps to
// the marker frame's [-side/2, side/2]^2 (docs/conventions.md).
struct MarkerArt {
  cv::Mat bitmap;
  cv::Rect2d square;
};

// Ours: RenderMarkerBitmap with a quiet zone of a quarter side (the thesis's 2.5 cm at 10 cm).
MarkerArt OrderTypeArt(int id, int square_px = 400);

struct PlacedMarker {
  int id = 1;                            // what the detector should report
  std::shared_ptr<const MarkerArt> art;  // what is printed
  double side_m = 0.10;                  // the black square
  Eigen::Isometry3d T_camera_marker = Eigen::Isometry3d::Identity();
};

// Ground truth of one marker in the rendered image.
struct TruthMarker {
  PlacedMarker placed;
  std::array<Eigen::Vector2d, 4>
      square_corners;  // distorted pixels: model (0,0) (255,0) (255,255) (0,255)
  Eigen::Vector2d centre_px = Eigen::Vector2d::Zero();  // the marker frame's origin, projected
  double side_px = 0.0;                                 // mean side of the projected square
  double tilt_rad = 0.0;  // between the marker normal and the line of sight
};

struct SceneOptions {
  int supersample = 4;         // render at this factor, then area-average down
  double blur_sigma_px = 0.7;  // optics, at the output resolution
  double noise_sigma = 2.0;    // grey levels, Gaussian
  double gain_min = 0.55;      // illumination: a smooth gain field between gain_min and 1
  int ink_grey = 12;        // what the bitmap's black (0) reflects under full light; paper is 255
  int clutter_shapes = 25;  // random shapes on the background (some dark squares with holes)
  uint32_t seed = 1;
};

struct Scene {
  cv::Mat image;  // CV_8UC1, camera.width x camera.height
  std::vector<TruthMarker> markers;
};

Scene RenderScene(const camera::CameraModel& camera, const std::vector<PlacedMarker>& markers,
                  const SceneOptions& options);
// Marker-free: background, clutter, light, blur and noise only.
cv::Mat RenderClutter(const camera::CameraModel& camera, const SceneOptions& options);

// The truth marker whose projected centre is nearest `centre_px` and within a quarter of its
// side; -1 if none.
int NearestTruth(const std::vector<TruthMarker>& truth, const Eigen::Vector2d& centre_px);

// Where RandomLayout may put markers.
struct LayoutRange {
  double min_side_px = 33.0, max_side_px = 103.0;  // projected square side
  double max_tilt_rad = 55.0 * M_PI / 180.0;
  double quiet_zone_fraction = 0.25;  // of the side, kept inside the image and clear of others
};

// Up to `count` poses for markers of side `side_m` whose projected quiet zones lie inside the
// image and do not overlap: random roll, tilt up to the limit, size in the range.
std::vector<Eigen::Isometry3d> RandomLayout(const camera::CameraModel& camera, int count,
                                            double side_m, const LayoutRange& range,
                                            std::mt19937& rng);

// The pose of a marker centred on the viewing ray through pixel (u, v) at distance `distance`,
// rolled by `roll` about its normal and tilted by `tilt` about an in-plane axis at angle
// `tilt_axis` (0: rotation about the marker's x).
Eigen::Isometry3d MarkerPoseOnRay(const camera::CameraModel& camera, const Eigen::Vector2d& pixel,
                                  double distance, double roll, double tilt, double tilt_axis);

}  // namespace otslam::test_support
