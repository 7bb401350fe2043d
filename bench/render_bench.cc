// Milliseconds per rendered photo: the robot camera's 640x480 view of the thesis arena with the
// thesis lens's distortion, supersampling, blur, vignetting and noise (the defaults), from
// poses all around the arena. Prints the median and 90th percentile per configuration and the
// one-off set-up (texture baking, distortion maps). Not a test: run it by hand, on one core:
//     LP_NUM_THREADS=0 taskset -c 0 build/release/bench/render_bench [photos]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numbers>
#include <vector>

#include "sim/camera_mount.h"
#include "sim/renderer.h"
#include "sim/world_loader.h"

namespace {

using Clock = std::chrono::steady_clock;

double Ms(Clock::duration d) { return std::chrono::duration<double, std::milli>(d).count(); }

void Run(const char* label, const otslam::sim::World& world,
         const otslam::sim::RendererOptions& options, int photos) {
  const auto start = Clock::now();
  otslam::sim::Renderer renderer(world, options);
  const auto baked = Clock::now();
  const otslam::camera::CameraModel camera = otslam::camera::ThesisCamera();
  otslam::sim::CameraMountModel mount;
  mount.height_m = 0.13;
  mount.forward_m = 0.06;
  std::mt19937_64 rng(1);
  std::vector<double> ms;
  double first_ms = 0.0;
  for (int i = 0; i <= photos; ++i) {
    // Around an ellipse inside the walls, looking ahead and a little outward.
    const double a = 2.0 * std::numbers::pi * i / photos;
    const otslam::geometry::Pose2 pose{1.0 + 0.7 * std::cos(a), 0.6 + 0.35 * std::sin(a),
                                       a + std::numbers::pi / 2 - 0.3};
    const auto t0 = Clock::now();
    const cv::Mat photo =
        renderer.RenderCamera(otslam::sim::CameraPoseInWorld(pose, 0.0, mount), camera, rng);
    const double t = Ms(Clock::now() - t0);
    if (i == 0) {
      first_ms = t;  // includes the distortion maps for this camera
    } else {
      ms.push_back(t);
    }
    if (photo.empty()) std::abort();
  }
  std::sort(ms.begin(), ms.end());
  std::printf("%-34s median %6.2f ms   p90 %6.2f ms   set-up %6.0f ms + first photo %5.0f ms\n",
              label, ms[ms.size() / 2], ms[ms.size() * 9 / 10], Ms(baked - start), first_ms);
}

}  // namespace

int main(int argc, char** argv) {
  const int photos = argc > 1 ? std::max(10, std::atoi(argv[1])) : 200;
  const otslam::sim::World world =
      otslam::sim::LoadWorld(std::filesystem::path(OTSLAM_SOURCE_DIR) / "worlds/thesis-arena.yaml");
  std::printf("%d photos 640x480 of %s, thesis camera (K and d)\n", photos, world.name.c_str());
  otslam::sim::RendererOptions options = otslam::sim::DefaultRendererOptions();
  Run("default (grey, 2x2 samples, effects)", world, options, photos);
  options.supersampling = 1;
  Run("1 sample per pixel", world, options, photos);
  options = otslam::sim::DefaultRendererOptions();
  options.colour = true;
  Run("colour (BGR), 2x2 samples", world, options, photos);
  return 0;
}
