#include "sim/renderer.h"

#include <cassert>
#include <cmath>
#include <mutex>
#include <opencv2/imgproc.hpp>

#include "sim/camera_warp.h"
#include "sim/gl_scene.h"
#include "sim/sensor_effects.h"
#include "sim/top_down.h"

namespace otslam::sim {

bool RendererOptions::IsValid(std::string* error) const {
  auto fail = [&](const std::string& why) {
    if (error) *error = why;
    return false;
  };
  if (supersampling < 1 || supersampling > 4) return fail("supersampling must be 1 to 4");
  // llvmpipe offers 4 samples only.
  if (multisamples != 1 && multisamples != 4) return fail("multisamples must be 1 or 4");
  for (double v : {exposure, noise_sigma, blur_sigma_px, vignetting, texel_m}) {
    if (!std::isfinite(v)) return fail("options must be finite numbers");
  }
  if (exposure <= 0.0) return fail("exposure must be positive");
  if (noise_sigma < 0.0) return fail("noise_sigma must be >= 0");
  if (blur_sigma_px < 0.0) return fail("blur_sigma_px must be >= 0");
  if (vignetting < 0.0 || vignetting > 1.0) return fail("vignetting must be from 0 to 1");
  if (texel_m < 0.0005 || texel_m > 0.05) return fail("texel_m must be from 0.0005 to 0.05");
  if (marker_texels < 16 || marker_texels > 2048) return fail("marker_texels must be 16 to 2048");
  if (marker_anisotropy < 1 || marker_anisotropy > 16) {
    return fail("marker_anisotropy must be 1 to 16");
  }
  return true;
}

RendererOptions DefaultRendererOptions() { return RendererOptions{}; }

namespace {

// The distortion maps of a camera model, made once per process: inverting the lens at every
// pixel takes 40 ms (over a second in a debug build), and every renderer wants the same maps.
std::shared_ptr<const CameraWarp> SharedCameraWarp(const camera::CameraModel& camera,
                                                   int supersampling) {
  static std::mutex mutex;
  static std::vector<std::shared_ptr<const CameraWarp>> warps;
  const std::lock_guard<std::mutex> lock(mutex);
  for (const auto& warp : warps) {
    if (SameCamera(warp->camera, camera) && warp->supersampling == supersampling) return warp;
  }
  warps.push_back(std::make_shared<const CameraWarp>(MakeCameraWarp(camera, supersampling)));
  return warps.back();
}

// What a camera model needs, computed on its first photo.
struct CameraSetup {
  std::shared_ptr<const CameraWarp> warp;
  SensorEffects effects;
};

}  // namespace

struct Renderer::Impl {
  Impl(const World& w, const RendererOptions& o) : world(w), options(o), scene(w, o) {}
  World world;
  RendererOptions options;
  GlScene scene;
  std::vector<CameraSetup> setups;

  const CameraSetup& SetupFor(const camera::CameraModel& camera) {
    for (const auto& setup : setups) {
      if (SameCamera(setup.warp->camera, camera)) return setup;
    }
    setups.push_back({SharedCameraWarp(camera, options.supersampling),
                      SensorEffects(options, camera.width, camera.height)});
    return setups.back();
  }
};

Renderer::Renderer(const World& world, const RendererOptions& options) {
  assert(options.IsValid(nullptr));
  impl_ = std::make_unique<Impl>(world, options);
}

Renderer::~Renderer() = default;
Renderer::Renderer(Renderer&&) noexcept = default;
Renderer& Renderer::operator=(Renderer&&) noexcept = default;

cv::Mat Renderer::RenderCamera(const Eigen::Isometry3d& T_world_camera,
                               const camera::CameraModel& camera, std::mt19937_64& rng,
                               std::span<const RenderBody> bodies) {
  assert(camera.IsValid(nullptr));
  const CameraSetup& setup = impl_->SetupFor(camera);
  const cv::Mat rgba = impl_->scene.Render(T_world_camera, setup.warp->pinhole, bodies);
  cv::Mat image;
  if (impl_->options.colour) {
    cv::cvtColor(rgba, image, cv::COLOR_RGBA2BGR);
  } else {
    cv::extractChannel(rgba, image, 0);  // grey scenes have R = G = B
  }
  const double background = 255.0 * impl_->world.lighting.background;
  image = setup.warp->Apply(image, cv::Scalar::all(background));
  if (impl_->options.supersampling > 1) {
    cv::resize(image, image, cv::Size(camera.width, camera.height), 0, 0, cv::INTER_AREA);
  }
  setup.effects.Apply(image, rng);
  return image;
}

cv::Mat Renderer::RenderTopDown(double pixels_per_metre) const {
  return DrawTopDown(impl_->world, pixels_per_metre);
}

}  // namespace otslam::sim
