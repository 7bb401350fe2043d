// Scoring a detector's output against a rendered scene's ground truth, shared by the detector's
// tests and the benchmark so that both count the same way.
#pragma once

#include <array>
#include <vector>

#include "core/camera/camera_model.h"
#include "core/markers/detection.h"
#include "tests/support/marker_scene.h"

namespace otslam::test_support {

struct ScoredMarker {
  int truth = -1;      // index into the scene's markers
  int detection = -1;  // index into the detections; -1 if missed
  bool id_correct = false;
  std::array<double, 6> point_error_px{};  // per model label, pixels
  double translation_error_m = 0.0;
};

struct FrameScore {
  std::vector<ScoredMarker> markers;  // one per truth marker
  int false_positives = 0;            // detections matching no truth marker
  int wrong_ids = 0;                  // matched detections with another ID
};

// Matches each detection to the truth marker whose centre is nearest the mean of its square
// corners (labels 0, 1, 4, 5 run round the square for every marker of Table 2.1).
FrameScore ScoreDetections(const camera::CameraModel& camera, const Scene& scene,
                           const std::vector<markers::MarkerDetection>& detections);

}  // namespace otslam::test_support
