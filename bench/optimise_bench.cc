// Times both map optimisations on synthetic scenes made with the real camera model: the thesis
// arena (12 markers, 44 photos) and a large loop (1000 markers, 5000 photos), beside the Ceres
// bundle-adjustment reference figures. Prints one table row per problem and method.
//   build/release/bench/optimise_bench [--repeat N] [--large-only|--thesis-only]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "core/map/synthetic_scene.h"
#include "core/optimise/optimise.h"

namespace {

using otslam::map::SceneOptions;

struct Errors {
  double rms = 0.0, max = 0.0;
};

Errors PositionErrors(const otslam::map::SyntheticScene& scene, const otslam::map::MarkerMap& map,
                      const otslam::optimise::OptimisedMap& result) {
  Errors e;
  int n = 0;
  for (const auto& m : result.markers) {
    const auto* node = map.FindNode(m.key);
    const double d =
        (m.T_map_marker.translation() -
         scene.markers[otslam::map::TrueMarkerOf(scene, *node)].T_map_marker.translation())
            .norm();
    e.rms += d * d;
    e.max = std::max(e.max, d);
    ++n;
  }
  e.rms = n ? std::sqrt(e.rms / n) : 0.0;
  return e;
}

void Run(const char* name, const SceneOptions& options, int repeat, const char* reference) {
  const auto scene = otslam::map::MakeScene(options);
  const auto map = otslam::map::BuildMap(scene);
  for (int method = 0; method < 3; ++method) {
    std::vector<double> seconds;
    otslam::optimise::OptimisedMap result;
    for (int i = 0; i < repeat; ++i) {
      otslam::optimise::JointOptions joint;
      joint.compute_uncertainty = method == 0;
      result = method == 2 ? otslam::optimise::OptimiseThesis(map, options.camera)
                           : otslam::optimise::OptimiseJoint(map, options.camera, joint);
      seconds.push_back(result.summary.seconds);
    }
    std::sort(seconds.begin(), seconds.end());
    const auto& s = result.summary;
    const Errors e = PositionErrors(scene, map, result);
    std::printf(
        "| %s | %s | %d | %d | %d | %.2f ms | %d | %.2f -> %.3f (map %.3f) | %.1f / %.1f cm | "
        "%s | %s |\n",
        name, method == 1 ? "joint, no covariance" : s.method.c_str(), s.markers, s.images,
        s.observations, seconds[seconds.size() / 2] * 1e3, s.iterations, s.rms_initial_px,
        s.rms_final_px, s.rms_final_map_px, e.rms * 100, e.max * 100, method < 2 ? reference : "-",
        s.termination.c_str());
  }
}

}  // namespace

int main(int argc, char** argv) {
  int repeat = 5;
  bool thesis = true, large = true;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--repeat") && i + 1 < argc)
      repeat = std::max(1, std::atoi(argv[++i]));
    if (!std::strcmp(argv[i], "--large-only")) thesis = false;
    if (!std::strcmp(argv[i], "--thesis-only")) large = false;
  }
  std::printf(
      "| problem | method | markers | photos | views | median time | iterations | RMS px | "
      "marker error rms / max | Ceres reference | termination "
      "|\n|---|---|---|---|---|---|---|---|---|---|---|\n");
  if (thesis) Run("thesis arena", SceneOptions{}, repeat, "2.6 ms, 6 it");
  if (large) {
    SceneOptions o;
    o.arena_m = {100.0, 50.0};
    o.wall_marker_spacing_m = 0.3;
    o.boxes = false;
    o.photos = 5000;
    o.path_offset_m = 0.7;
    // A random walk over 5000 photos would drift beyond any association gate; the large problem
    // starts instead from independent pose errors (1 cm, 0.6 degrees).
    o.drift_xy_m = 0.0;
    o.drift_yaw_rad = 0.0;
    o.pose_noise_xy_m = 0.01;
    o.pose_noise_yaw_rad = 0.01;
    Run("large loop", o, std::min(repeat, 2), "1.6 s, 19 it");
  }
  return 0;
}
