// A lens-distorted camera rendered as a pinhole view plus a resampling: OpenGL can only draw
// straight lines, so the scene is drawn through an undistorted pinhole (the same focal lengths,
// wide enough to hold every ray the real lens sees) and each output pixel then reads the pinhole
// image where its undistorted ray lands. Built once per camera model: the maps cost tens of
// milliseconds, the resampling well under one.
#pragma once

#include <opencv2/core.hpp>

#include "core/camera/camera_model.h"

namespace otslam::sim {

struct CameraWarp {
  camera::CameraModel camera;   // the distorted camera the output is for
  camera::CameraModel pinhole;  // no distortion, covering every output pixel's ray
  cv::Mat map1, map2;           // cv::remap maps (fixed point), empty when there is no distortion

  // The distorted image from the pinhole image (same type); `border` fills rays the pinhole
  // image misses (none, by construction, unless the lens folds over).
  cv::Mat Apply(const cv::Mat& pinhole_image, const cv::Scalar& border) const;
};

CameraWarp MakeCameraWarp(const camera::CameraModel& camera);

// Field by field, for caching warps per camera model.
bool SameCamera(const camera::CameraModel& a, const camera::CameraModel& b);

}  // namespace otslam::sim
