#include "tests/support/detector_quality.h"

#include <algorithm>
#include <random>

#include "tests/support/detection_scoring.h"
#include "tests/support/marker_scene.h"

namespace otslam::test_support {
namespace {

constexpr double kMaxTilt = 60.0 * M_PI / 180.0;

std::shared_ptr<const MarkerArt> Art(int id) {
  static const std::array<std::shared_ptr<const MarkerArt>, 4> kArt = {
      std::make_shared<MarkerArt>(OrderTypeArt(1)), std::make_shared<MarkerArt>(OrderTypeArt(2)),
      std::make_shared<MarkerArt>(OrderTypeArt(3)), std::make_shared<MarkerArt>(OrderTypeArt(4))};
  return kArt[id - 1];
}

}  // namespace

double Percentile(std::vector<double> values, double fraction) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  const size_t i = static_cast<size_t>(fraction * (values.size() - 1) + 0.5);
  return values[std::min(i, values.size() - 1)];
}

double Median(std::vector<double> values) { return Percentile(std::move(values), 0.5); }

RateResult DetectionSweep(const camera::CameraModel& camera, int frames, double noise_sigma,
                          uint32_t seed, const SweepObserver& observer, double bad_point_px) {
  RateResult result;
  LayoutRange range;
  range.min_side_px = 40.0;
  range.max_side_px = 110.0;
  range.max_tilt_rad = kMaxTilt;
  for (int f = 0; f < frames; ++f) {
    std::mt19937 rng(seed * 7919 + f);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    const auto poses = RandomLayout(camera, 6, 0.1, range, rng);
    std::vector<PlacedMarker> placed;
    for (size_t k = 0; k < poses.size(); ++k) {
      const int id = 1 + static_cast<int>(4 * unit(rng));
      placed.push_back({id, Art(id), 0.1, poses[k]});
    }
    SceneOptions options;
    options.blur_sigma_px = 0.5 + 0.5 * unit(rng);
    options.noise_sigma = noise_sigma >= 0.0 ? noise_sigma : 2.0 + 3.0 * unit(rng);
    options.gain_min = 0.4 + 0.4 * unit(rng);
    options.seed = seed * 104729 + f;
    const Scene scene = RenderScene(camera, placed, options);
    const auto detections =
        markers::DetectMarkers(scene.image, camera, markers::DefaultDetectorOptions());
    const FrameScore score = ScoreDetections(camera, scene, detections);
    result.wrong_ids += score.wrong_ids;
    result.false_positives += score.false_positives;
    for (const ScoredMarker& m : score.markers) {
      // Foreshortening shrinks the mean side below the layout's; the bar is for >= 40 px.
      if (scene.markers[m.truth].side_px < 40.0) continue;
      ++result.markers;
      const bool detected = m.detection >= 0 && m.id_correct;
      const double worst = *std::max_element(m.point_error_px.begin(), m.point_error_px.end());
      if (observer && (!detected || worst > bad_point_px)) {
        observer({scene.image, scene.markers[m.truth], detected, m.point_error_px});
      }
      if (!detected) continue;
      ++result.detected;
      for (double e : m.point_error_px) result.point_errors_px.push_back(e);
    }
  }
  return result;
}

int ClutterFalsePositives(const camera::CameraModel& camera, int images, uint32_t seed) {
  int false_positives = 0;
  for (int i = 0; i < images; ++i) {
    SceneOptions options;
    options.clutter_shapes = 40;
    options.seed = seed * 31 + i;
    options.noise_sigma = 2.0 + (i % 4);
    false_positives +=
        static_cast<int>(markers::DetectMarkers(RenderClutter(camera, options), camera,
                                                markers::DefaultDetectorOptions())
                             .size());
  }
  return false_positives;
}

std::vector<double> PoseTranslationErrors(const camera::CameraModel& camera, double distance_m,
                                          int count, uint32_t seed) {
  std::vector<double> errors;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int i = 0; i < count; ++i) {
    // Anywhere the marker (and its quiet zone) fits in the picture at that distance.
    const double margin = 0.12 * camera.fx / distance_m + 4;
    // One named draw per statement: argument evaluation order is unspecified (arm64 and x86-64
    // differ), and the scenes must be the same on both.
    const double u = margin + (camera.width - 2 * margin) * unit(rng);
    const double v = margin + (camera.height - 2 * margin) * unit(rng);
    const double roll = 2 * M_PI * unit(rng);
    const double tilt = kMaxTilt * unit(rng);
    const double tilt_axis = 2 * M_PI * unit(rng);
    const int id = 1 + i % 4;
    const PlacedMarker placed{
        id, Art(id), 0.1,
        MarkerPoseOnRay(camera, Eigen::Vector2d(u, v), distance_m, roll, tilt, tilt_axis)};
    SceneOptions options;
    options.noise_sigma = 2.0;
    options.seed = seed * 131 + i;
    const Scene scene = RenderScene(camera, {placed}, options);
    const auto score = ScoreDetections(
        camera, scene,
        markers::DetectMarkers(scene.image, camera, markers::DefaultDetectorOptions()));
    // A miss counts as an unbounded error, so the median cannot hide it.
    const ScoredMarker& m = score.markers[0];
    errors.push_back(m.detection >= 0 && m.id_correct ? m.translation_error_m : 1e9);
  }
  return errors;
}

}  // namespace otslam::test_support
