// CPU time per rendered photo: the robot camera's 640x480 view of the thesis arena with the
// thesis lens's distortion, blur, vignetting and noise (the defaults), from poses all around the
// arena, per renderer configuration; the post-processing stages alone; and the one-off set-up
// (OSMesa context, marker textures, the first photo's texture baking, shader compilation and
// distortion maps). Process CPU time, so llvmpipe's threads would be counted if it had any (the
// renderer runs it in the calling thread unless LP_NUM_THREADS says otherwise); on one core:
//     taskset -c 0 build/release/bench/render_bench
#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>

#include "sim/camera_mount.h"
#include "sim/camera_warp.h"
#include "sim/renderer.h"
#include "sim/sensor_effects.h"
#include "sim/world_loader.h"

namespace otslam::sim {
namespace {

const World& Arena() {
  static const World world =
      LoadWorld(std::filesystem::path(OTSLAM_SOURCE_DIR) / "worlds/thesis-arena.yaml");
  return world;
}

// The k-th of `n` robot camera poses around an ellipse inside the walls, looking ahead and a
// little outward.
Eigen::Isometry3d Pose(int k, int n) {
  CameraMountModel mount;
  mount.height_m = 0.13;
  mount.forward_m = 0.06;
  const double a = 2.0 * std::numbers::pi * (k % n) / n;
  const geometry::Pose2 base{1.0 + 0.7 * std::cos(a), 0.6 + 0.35 * std::sin(a),
                             a + std::numbers::pi / 2 - 0.3};
  return CameraPoseInWorld(base, 0.0, mount);
}

enum Config { kDefault, kOneSample, kOneSampleMultisample4, kColour, kWholePhotoSupersampled };

RendererOptions Options(int config) {
  RendererOptions options = DefaultRendererOptions();
  if (config == kOneSample || config == kOneSampleMultisample4) options.supersampling = 1;
  if (config == kOneSampleMultisample4) options.multisamples = 4;
  if (config == kColour) options.colour = true;
  if (config == kWholePhotoSupersampled) options.supersample_markers_only = false;
  return options;
}

void BM_Photo(benchmark::State& state) {
  Renderer renderer(Arena(), Options(static_cast<int>(state.range(0))));
  const camera::CameraModel camera = camera::ThesisCamera();
  std::mt19937_64 rng(1);
  constexpr int kPoses = 60;
  // Once around first: every surface baked, every shader compiled, the maps made.
  for (int k = 0; k < kPoses; ++k) renderer.RenderCamera(Pose(k, kPoses), camera, rng);
  int k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(renderer.RenderCamera(Pose(k++, kPoses), camera, rng).data);
  }
}
BENCHMARK(BM_Photo)
    // 0 default (grey, 2x2 supersampling around the markers), 1 one sample per pixel, 2 one
    // sample and MSAA 4, 3 colour (2x2 around the markers), 4 2x2 over the whole photo
    ->ArgName("config")
    ->DenseRange(kDefault, kWholePhotoSupersampled)
    ->MeasureProcessCPUTime()
    ->Unit(benchmark::kMillisecond);

void BM_DistortionRemap(benchmark::State& state) {
  const CameraWarp warp = MakeCameraWarp(camera::ThesisCamera());
  const cv::Mat pinhole(warp.pinhole.height, warp.pinhole.width, CV_8UC1, cv::Scalar(128));
  for (auto _ : state) benchmark::DoNotOptimize(warp.Apply(pinhole, cv::Scalar(90)).data);
}
BENCHMARK(BM_DistortionRemap)->Unit(benchmark::kMillisecond);

void BM_SensorEffects(benchmark::State& state) {
  const SensorEffects effects(DefaultRendererOptions(), 640, 480);
  const cv::Mat photo(480, 640, CV_8UC1, cv::Scalar(128));
  std::mt19937_64 rng(1);
  cv::Mat image;
  for (auto _ : state) {
    photo.copyTo(image);
    effects.Apply(image, rng);
    benchmark::DoNotOptimize(image.data);
  }
}
BENCHMARK(BM_SensorEffects)->Unit(benchmark::kMillisecond);

// A fresh renderer and its first photo; the first iteration also pays for what the process
// keeps (the marker bitmaps, llvmpipe's start).
void BM_SetUpAndFirstPhoto(benchmark::State& state) {
  const camera::CameraModel camera = camera::ThesisCamera();
  for (auto _ : state) {
    Renderer renderer(Arena(), DefaultRendererOptions());
    std::mt19937_64 rng(1);
    benchmark::DoNotOptimize(renderer.RenderCamera(Pose(0, 1), camera, rng).data);
  }
}
BENCHMARK(BM_SetUpAndFirstPhoto)
    ->Iterations(5)
    ->MeasureProcessCPUTime()
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace otslam::sim

BENCHMARK_MAIN();
