#include "sim/camera_characterization.h"

#include <cmath>
#include <numbers>
#include <optional>
#include <string>

namespace otslam::sim {
namespace {

// The back marker's pose in one overhead photo, or nothing when it is not seen.
hal::Result<std::optional<Eigen::Isometry3d>> PhotographMarker(
    const CharacterizationRig& rig, const CharacterizationOptions& options) {
  hal::Result<hal::Photo> photo = rig.overhead->Capture();
  if (!photo.ok()) return photo.status();
  const auto detections =
      markers::DetectMarkers(photo->image, rig.overhead_model, options.detector);
  const markers::MarkerDetection* best = nullptr;
  for (const auto& d : detections) {
    if (d.id == options.marker_id && (!best || d.rms_px < best->rms_px)) best = &d;
  }
  if (!best) return std::optional<Eigen::Isometry3d>();
  return std::optional<Eigen::Isometry3d>(best->T_camera_marker);
}

}  // namespace

MotionMeasure MeasureFromDetections(MotionKind kind, const Eigen::Isometry3d& T_camera_before,
                                    const Eigen::Isometry3d& T_camera_after) {
  const Eigen::Matrix3d R_rel = T_camera_before.linear().transpose() * T_camera_after.linear();
  MotionMeasure m;
  // A left turn seen from above is a negative rotation about the marker's downward z.
  m.deg = TurnDegrees(kind, -std::atan2(R_rel(1, 0), R_rel(0, 0)));
  const Eigen::Vector3d moved = T_camera_after.translation() - T_camera_before.translation();
  const Eigen::Vector3d forward = -T_camera_before.linear().col(1);
  const Eigen::Vector3d normal = T_camera_before.linear().col(2);
  if (kind == MotionKind::kStraight) {
    m.cm = 100.0 * (moved - moved.dot(normal) * normal).norm();
  } else {
    m.cm = 100.0 * moved.dot(forward);
  }
  return m;
}

hal::Result<CharacterizationResult> RunCameraCharacterization(
    const CharacterizationRig& rig, const CharacterizationOptions& options,
    const std::function<void(MotionKind, const MotionRow&)>& progress) {
  CharacterizationResult result;
  for (MotionKind kind : kMotionKinds) {
    for (double t : options.durations_s) {
      std::vector<MotionMeasure> runs;
      for (int i = 0; i < options.runs; ++i) {
        if (hal::Status s = rig.reposition(kind); !s.ok()) return s;
        auto before = PhotographMarker(rig, options);
        if (!before.ok()) return before.status();
        if (hal::Status s = rig.robot->drive().Run(PrimitiveOf(kind), hal::Seconds(t)); !s.ok()) {
          return s;
        }
        if (hal::Status s = rig.robot->clock().WaitFor(hal::Seconds(options.settle_s)); !s.ok()) {
          return s;
        }
        auto after = PhotographMarker(rig, options);
        if (!after.ok()) return after.status();
        if (!before->has_value() || !after->has_value()) {
          ++result.runs_without_marker;
          continue;
        }
        runs.push_back(MeasureFromDetections(kind, **before, **after));
      }
      if (runs.empty()) {
        return hal::Status(hal::StatusCode::kDeviceError,
                           std::string("characterize: the back marker was not seen in any ") +
                               MotionKindName(kind) + " run of " + std::to_string(t) + " s");
      }
      MotionRow row = Summarize(t, runs);
      result.tables[static_cast<int>(kind)].push_back(row);
      if (progress) progress(kind, row);
    }
  }
  return result;
}

}  // namespace otslam::sim
