// A lens-distorted camera rendered as a pinhole view plus a resampling: OpenGL can only draw
// straight lines, so the scene is drawn through an undistorted pinhole (the same focal lengths,
// wide enough to hold every ray the real lens sees) and each output pixel then reads the pinhole
// image where its undistorted ray lands. Built once per camera model: the maps cost tens of
// milliseconds, the resampling well under one.
//
// With supersampling, the resampling happens at the supersampled size and the caller averages
// the result down: resampling the averaged image instead (bilinear reads of edges a pixel wide)
// moved each edge toward the nearest pixel centre by up to a tenth of a pixel, enough to make a
// 10 cm marker seen frontally from 1 m look 2 degrees turned.
#pragma once

#include <opencv2/core.hpp>
#include <span>
#include <vector>

#include "core/camera/camera_model.h"

namespace otslam::sim {

struct CameraWarp {
  camera::CameraModel camera;  // the distorted camera the output is for
  int supersampling = 1;       // the output is `camera` at this multiple of its size
  // No distortion, covering every output pixel's ray, at `supersampling` times the density.
  camera::CameraModel pinhole;
  cv::Mat map1, map2;  // cv::remap maps (fixed point), empty when there is no distortion
  // Whether every pixel's bilinear read (map1's pixel, the next one right and down) lies inside
  // the pinhole image: grey images are then resampled by our own loop instead of cv::remap.
  bool reads_inside = false;
  // map1 in blocks of kBoundsBlock pixels along each row: the least (block_lo) and the largest
  // (block_hi) x and y of each block's reads, for PinholeRectFor (a photo asks for every marker
  // region's rectangle; reading all of map1's pairs there was 1 % of a simulated run).
  static constexpr int kBoundsBlock = 16;
  cv::Mat block_lo, block_hi;  // CV_16SC2, map1's rows by its columns / kBoundsBlock

  // The distorted image at `supersampling` times the camera's size from the pinhole image (same
  // type); `border` fills rays the pinhole image misses (none, by construction, unless the lens
  // folds over). The pixels cv::remap gives (bilinear, its fixed point).
  cv::Mat Apply(const cv::Mat& pinhole_image, const cv::Scalar& border) const;

  // The pixels of the pinhole image that `Apply` reads for the output pixels in `output` (a
  // rectangle of the output, at `supersampling` times the camera's size).
  cv::Rect PinholeRectFor(const cv::Rect& output) const;
  // Apply for the output pixels in `output` only, into `out` (that rectangle's size, same type):
  // the pixels Apply gives there, reading only PinholeRectFor(output) of `pinhole_image`.
  void ApplyRegion(const cv::Mat& pinhole_image, const cv::Rect& output, const cv::Scalar& border,
                   cv::Mat& out) const;
  // Whether Apply resamples `pinhole_image` by its own loop (grey, the pinhole's size, every
  // read inside) rather than by cv::remap: the same pixels.
  bool FastPath(const cv::Mat& pinhole_image) const;
};

// Precondition: supersampling >= 1.
CameraWarp MakeCameraWarp(const camera::CameraModel& camera, int supersampling = 1);
// The warps at several supersamplings, inverting the lens once for all of them.
std::vector<CameraWarp> MakeCameraWarps(const camera::CameraModel& camera,
                                        std::span<const int> supersamplings);

// Field by field, for caching warps per camera model.
bool SameCamera(const camera::CameraModel& a, const camera::CameraModel& b);

}  // namespace otslam::sim
