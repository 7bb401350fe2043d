// The quality bars for the detector as measurements over rendered photos, shared by the
// ctest suite (few photos, quick) and the benchmark (the full counts). Each sweep is seeded.
#pragma once

#include <array>
#include <functional>
#include <vector>

#include "core/camera/camera_model.h"
#include "core/markers/detector.h"
#include "tests/support/marker_scene.h"

namespace otslam::test_support {

struct RateResult {
  int markers = 0;    // truth markers of at least the size asked for
  int detected = 0;   // of those, found with the right ID
  int wrong_ids = 0;  // detections with another ID (any size)
  int false_positives = 0;
  std::vector<double> point_errors_px;  // all six points of every correct detection
};

// A marker the sweep missed (or found with a point error above the bar), for looking at.
struct SweepCase {
  cv::Mat image;  // the whole photo
  TruthMarker truth;
  bool detected = false;
  std::array<double, 6> point_error_px{};  // per model label, pixels (when detected)
};

// Called for every missed marker of at least 40 px and every detection with a point error above
// `bad_point_px`.
using SweepObserver = std::function<void(const SweepCase&)>;

// Frames of six markers, sides 40-110 px, tilts up to 60 degrees, blur 0.5-1.0 px, noise
// `noise_sigma` (negative: 2-5 grey levels at random), uneven light and clutter.
RateResult DetectionSweep(const camera::CameraModel& camera, int frames, double noise_sigma,
                          uint32_t seed, const SweepObserver& observer = nullptr,
                          double bad_point_px = 0.3);

// Detections (all false) on marker-free clutter photos.
int ClutterFalsePositives(const camera::CameraModel& camera, int images, uint32_t seed);

// Translation errors (metres) of single markers at `distance_m`, tilts up to 60 degrees.
std::vector<double> PoseTranslationErrors(const camera::CameraModel& camera, double distance_m,
                                          int count, uint32_t seed);

double Median(std::vector<double> values);
double Percentile(std::vector<double> values, double fraction);

}  // namespace otslam::test_support
