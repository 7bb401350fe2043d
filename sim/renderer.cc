#include "sim/renderer.h"

#include <cassert>
#include <cmath>
#include <mutex>
#include <opencv2/imgproc.hpp>
#include <optional>

#include "sim/camera_warp.h"
#include "sim/gl_scene.h"
#include "sim/marker_regions.h"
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
  return true;
}

RendererOptions DefaultRendererOptions() { return RendererOptions{}; }

namespace {

// The distortion maps of a camera model at one sample per pixel and at `supersampling`, made
// once per process: inverting the lens at every pixel takes 40 ms (over a second in a debug
// build), and every renderer wants the same maps.
std::pair<std::shared_ptr<const CameraWarp>, std::shared_ptr<const CameraWarp>> SharedCameraWarps(
    const camera::CameraModel& camera, int supersampling) {
  static std::mutex mutex;
  static std::vector<std::shared_ptr<const CameraWarp>> warps;
  const std::lock_guard<std::mutex> lock(mutex);
  auto find = [&](int ss) -> std::shared_ptr<const CameraWarp> {
    for (const auto& warp : warps) {
      if (SameCamera(warp->camera, camera) && warp->supersampling == ss) return warp;
    }
    return nullptr;
  };
  if (!find(supersampling) || !find(1)) {
    const int both[] = {1, supersampling};
    for (CameraWarp& warp : MakeCameraWarps(camera, both)) {
      warps.push_back(std::make_shared<const CameraWarp>(std::move(warp)));
    }
  }
  return {find(supersampling), find(1)};
}

// What a camera model needs, computed on its first photo.
struct CameraSetup {
  std::shared_ptr<const CameraWarp> warp;      // at the options' supersampling
  std::shared_ptr<const CameraWarp> one_warp;  // at one sample per pixel
  SensorEffects effects;
};

// A photo's markers in the world frame: the world's and those the bodies carry.
std::vector<PlacedMarker> MarkersInWorld(const World& world, std::span<const RenderBody> bodies) {
  std::vector<PlacedMarker> markers = world.markers;
  for (const RenderBody& body : bodies) {
    for (PlacedMarker marker : body.markers) {
      marker.T_world_marker = body.T_world_body * marker.T_world_marker;
      markers.push_back(marker);
    }
  }
  return markers;
}

// Regions covering more of the photo than this are drawn as one supersampled photo: drawing a
// pixel at one sample costs about a quarter of drawing it at 2x2, and the regions come on top.
constexpr double kMostOfThePhoto = 0.6;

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
    const auto [warp, one_warp] = SharedCameraWarps(camera, options.supersampling);
    setups.push_back({warp, one_warp, SensorEffects(options, camera.width, camera.height)});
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
  const int ss = impl_->options.supersampling;
  const cv::Scalar border = cv::Scalar::all(255.0 * impl_->world.lighting.background);
  std::optional<std::vector<cv::Rect>> regions;
  if (ss > 1 && impl_->options.supersample_markers_only) {
    regions = MarkerRegions(T_world_camera, camera, setup.one_warp->pinhole,
                            MarkersInWorld(impl_->world, bodies), kSupersampledRegionOptions);
    double area = 0.0;
    for (const cv::Rect& r : *regions) area += r.area();
    if (area > kMostOfThePhoto * camera.width * camera.height) regions.reset();
  }
  cv::Mat image;
  if (ss == 1 && impl_->options.multisamples == 1) {
    // The markers' pixels near their edges are set below from their outline, which the warp's
    // bilinear reads of this view would blur; the floor and walls read their textures as the
    // view of the 2x2 default's regions does, from the nearest mipmap level.
    image = setup.warp->Apply(impl_->scene.Render(T_world_camera, setup.warp->pinhole, bodies, {},
                                                  GlScene::Filtering::kNearestMipmap),
                              border);
    impl_->scene.CoverMarkers(T_world_camera, *setup.warp, bodies, image);
  } else if (!regions) {
    image =
        setup.warp->Apply(impl_->scene.Render(T_world_camera, setup.warp->pinhole, bodies), border);
    if (ss > 1) {
      cv::resize(image, image, cv::Size(camera.width, camera.height), 0, 0, cv::INTER_AREA);
    }
  } else {
    // Every marker facing the camera is drawn again below: this view shows floor, walls and boxes.
    image =
        setup.one_warp->Apply(impl_->scene.Render(T_world_camera, setup.one_warp->pinhole, bodies,
                                                  {}, GlScene::Filtering::kNearestMipmap),
                              border);
    std::vector<cv::Rect> fine_regions, pinhole_regions;
    for (const cv::Rect& r : *regions) {
      fine_regions.emplace_back(r.x * ss, r.y * ss, r.width * ss, r.height * ss);
      pinhole_regions.push_back(setup.warp->PinholeRectFor(fine_regions.back()));
    }
    // No marker in view, nothing to draw again (the scene reads no regions as the whole view).
    if (!regions->empty()) {
      const cv::Mat& fine =
          impl_->scene.Render(T_world_camera, setup.warp->pinhole, bodies, pinhole_regions);
      cv::Mat fine_region;
      for (size_t k = 0; k < regions->size(); ++k) {
        setup.warp->ApplyRegion(fine, fine_regions[k], border, fine_region);
        cv::Mat photo_region = image((*regions)[k]);
        cv::resize(fine_region, photo_region, photo_region.size(), 0, 0, cv::INTER_AREA);
      }
    }
  }
  setup.effects.Apply(image, rng);
  return image;
}

cv::Mat Renderer::RenderTopDown(double pixels_per_metre) const {
  return DrawTopDown(impl_->world, pixels_per_metre);
}

}  // namespace otslam::sim
