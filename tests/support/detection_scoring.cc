#include "tests/support/detection_scoring.h"

#include "core/markers/marker_model.h"

namespace otslam::test_support {

FrameScore ScoreDetections(const camera::CameraModel& camera, const Scene& scene,
                           const std::vector<markers::MarkerDetection>& detections) {
  FrameScore score;
  score.markers.resize(scene.markers.size());
  for (size_t i = 0; i < scene.markers.size(); ++i) score.markers[i].truth = static_cast<int>(i);
  for (size_t k = 0; k < detections.size(); ++k) {
    const markers::MarkerDetection& d = detections[k];
    const Eigen::Vector2d centre = (d.points[0] + d.points[1] + d.points[4] + d.points[5]) / 4.0;
    const int i = NearestTruth(scene.markers, centre);
    if (i < 0) {
      ++score.false_positives;
      continue;
    }
    ScoredMarker& s = score.markers[i];
    const TruthMarker& truth = scene.markers[i];
    s.detection = static_cast<int>(k);
    s.id_correct = d.id == truth.placed.id;
    if (!s.id_correct) {
      ++score.wrong_ids;
      continue;
    }
    if (d.id == markers::kUnknownMarkerId) continue;  // no model points to compare with
    const auto model = markers::MarkerFramePoints(truth.placed.id, truth.placed.side_m);
    for (int l = 0; l < markers::kPointsPerMarker; ++l) {
      s.point_error_px[l] =
          (camera.Project(truth.placed.T_camera_marker * model[l]) - d.points[l]).norm();
    }
    s.translation_error_m =
        (d.T_camera_marker.translation() - truth.placed.T_camera_marker.translation()).norm();
  }
  return score;
}

}  // namespace otslam::test_support
