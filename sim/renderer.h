// Photographs of a simulated world, as the robot's (or any calibrated) camera would take them:
// OSMesa renders the scene offscreen through a pinhole built exactly from the camera's K, the
// lens distortion is applied by resampling, then the sensor's effects (blur, vignetting, noise).
// The markers are drawn from core/markers' model points, so the detector reads what the marker
// model says. The same inputs and generator state give the same pixels (llvmpipe is deterministic).
//
// One OSMesa context per Renderer; use a Renderer from one thread only.
#pragma once

#include <Eigen/Geometry>
#include <memory>
#include <opencv2/core/mat.hpp>
#include <random>
#include <span>
#include <string>
#include <vector>

#include "core/camera/camera_model.h"
#include "sim/world.h"

namespace otslam::sim {

struct RendererOptions {
  // Anti-aliasing: supersampling draws the scene at this multiple of the image size along each
  // axis (1..4) and area-averages it, which filters the textures as well as the geometric edges
  // (walls, boxes, the markers' polygons); OpenGL multisampling (1 = off, 4 samples per pixel)
  // smooths the geometric edges only. At one sample without multisampling the pixels wholly on a
  // marker's paper and ink near its edges are set to their share of ink, computed through the
  // lens (GlScene::CoverMarkers): drawn and warped, a frontal marker off to one side read 2.5
  // degrees turned (RendererTest.DetectedFacingOfAFrontalMarkerOffCentreIsTrue).
  int supersampling = 2;
  // Supersampling only where markers are (sim/marker_regions.h: each marker facing the camera,
  // its quiet zone and a few pixels more; the whole photo when they cover most of it), the rest
  // of the photo at one sample per pixel. The markers' pixels are those of the whole photo
  // supersampled, but for the blur's reach at a region's edge (tested); the floor and walls are
  // mipmapped textures, which one sample filters well. CPU per photo (README): about the cost
  // at one sample plus the regions' share of the cost at 2x2.
  bool supersample_markers_only = true;
  int multisamples = 1;
  // Scene-to-sensor gain: a white surface under irradiance 1 (worlds/README.md) reads 255 at 1.
  double exposure = 1.0;
  double noise_sigma = 2.0;    // grey levels, Gaussian read noise added to every pixel
  double blur_sigma_px = 0.5;  // Gaussian optics blur, pixels; 0 for none
  double vignetting = 0.2;     // brightness lost at the image corners (0 none, 1 black corners)
  bool colour = false;  // BGR (CV_8UC3) instead of 8-bit grey (CV_8UC1, the detector's input)
  // Resolution of the textures baked for floor, walls and boxes (pattern and light), metres.
  double texel_m = 0.002;

  bool IsValid(std::string* error) const;
};

RendererOptions DefaultRendererOptions();

// Something that moves and is drawn as a box with markers on it: the robot seen by the
// overhead camera during characterisation carries marker 1 on its back.
struct RenderBody {
  // Extent along the body's x, y and z; the box spans [-x/2, x/2] x [-y/2, y/2] x [0, z] in the
  // body frame (its origin on the bottom face's centre, as the robot's base frame on the floor).
  Eigen::Vector3d size_m = Eigen::Vector3d(0.2, 0.15, 0.1);
  Eigen::Isometry3d T_world_body = Eigen::Isometry3d::Identity();
  // T_world_marker is relative to the body here: T_body_marker. A marker on the top face sits at
  // z = size_m.z() with its z axis pointing down (into the body).
  std::vector<PlacedMarker> markers;
  Eigen::Vector3d colour_rgb = Eigen::Vector3d(0.18, 0.18, 0.2);  // albedo of the box's faces
};

class Renderer {
 public:
  // Bakes the world's textures and lighting; throws std::runtime_error if OSMesa is unusable.
  // Precondition: options.IsValid().
  explicit Renderer(const World& world, const RendererOptions& options = DefaultRendererOptions());
  ~Renderer();
  Renderer(Renderer&&) noexcept;
  Renderer& operator=(Renderer&&) noexcept;

  // A photo from `T_world_camera` (OpenCV camera frame: x right, y down, z forward, in the
  // world frame) through `camera` (K and distortion at its image size), with `bodies` in view.
  // Noise draws from `rng`. The distortion maps are computed once per camera model and kept.
  // Precondition: camera.IsValid().
  cv::Mat RenderCamera(const Eigen::Isometry3d& T_world_camera, const camera::CameraModel& camera,
                       std::mt19937_64& rng, std::span<const RenderBody> bodies = {});

  // Ground truth seen from above (BGR): walls, boxes, markers with their labels and facing
  // arrows, a metric grid, the world axes and a scale bar. Image y points to world -y.
  cv::Mat RenderTopDown(double pixels_per_metre) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace otslam::sim
