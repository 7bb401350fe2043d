// What a photo shows of the faults the world file does not describe (faults.h): a lamp's glare
// or a shadow over part of a named marker, and posters that look like markers. The renderer
// draws the world; these are painted over its photo, on the planes they lie on, through the
// camera's lens model: each pixel's ray meets the plane of the marker or the poster, and the
// point it meets says what the pixel shows there. What stands in front of the plane (a box,
// the robot) is not taken into account: the faults are placed where the robot's camera sees
// them unhidden. Also the motion blur of a whole photo.
#pragma once

#include <Eigen/Geometry>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "core/camera/camera_model.h"
#include "sim/faults.h"
#include "sim/world.h"

namespace otslam::sim {

// Empty when every marker the options name (glare, shadow, a poster's `beside`) is one of the
// world's; else what is wrong, naming the marker and the world file.
std::string CheckFaultsAgainstWorld(const FaultOptions& options, const World& world);

// A poster's printed albedo (ink 0.05, paper 0.88, as the markers' prints), CV_32F, square of
// `square_px` with a white margin of a quarter of the square each side; model coordinates
// (0..255 across the black square) as the markers' (marker_model.h).
cv::Mat PosterAlbedo(Poster::Shape shape, int square_px);

class PhotoFaults {
 public:
  // Precondition: CheckFaultsAgainstWorld(options, world) is empty.
  PhotoFaults(const FaultOptions& options, const World& world);

  bool empty() const { return patches_.empty(); }
  // Paints the glare, the shadows and the posters the camera at `T_world_camera` sees onto
  // `image` (8-bit grey or BGR, of `camera`'s size).
  void Apply(cv::Mat& image, const camera::CameraModel& camera,
             const Eigen::Isometry3d& T_world_camera) const;

 private:
  enum class Kind { kGlare, kShadow, kPoster };
  struct Patch {
    Kind kind;
    Eigen::Isometry3d T_world_patch;  // a marker's frame: x right, y down, z into the surface
    double side_m;                    // the black square's side; the patch covers it and more
    cv::Mat albedo;                   // posters only
    double surface_albedo;            // posters: the mean albedo of the surface they hang on
  };
  std::vector<Patch> patches_;
};

// Smears `image` in place along a line of `length_px` pixels at `direction_rad` from the image
// x axis (a motion blur).
void BlurPhoto(cv::Mat& image, double length_px, double direction_rad);

}  // namespace otslam::sim
