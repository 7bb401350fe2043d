#include "core/motion/overhead_rig.h"

#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <optional>
#include <string>

namespace otslam::motion {
namespace {

// The rotation nearest (Frobenius) to the sum of the given ones: their chordal mean.
Eigen::Matrix3d NearestRotation(const Eigen::Matrix3d& sum) {
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(sum, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d fix = Eigen::Matrix3d::Identity();
  fix(2, 2) = (svd.matrixU() * svd.matrixV().transpose()).determinant() < 0 ? -1.0 : 1.0;
  return svd.matrixU() * fix * svd.matrixV().transpose();
}

}  // namespace

hal::Result<std::optional<Eigen::Isometry3d>> PhotographMarker(
    const OverheadCamera& overhead, int id, const markers::DetectorOptions& detector) {
  hal::Result<hal::Photo> photo = overhead.camera->Capture();
  if (!photo.ok()) return photo.status();
  const auto detections = markers::DetectMarkers(photo->image, overhead.model, detector);
  const markers::MarkerDetection* best = nullptr;
  for (const auto& d : detections) {
    if (d.id == id && (!best || d.rms_px < best->rms_px)) best = &d;
  }
  if (!best) return std::optional<Eigen::Isometry3d>();
  return std::optional<Eigen::Isometry3d>(best->T_camera_marker);
}

bool FloorMarkerOptions::IsValid(std::string* error) const {
  auto fail = [error](const std::string& why) {
    if (error) *error = why;
    return false;
  };
  if (id < 1 || id > markers::kNumMarkerIds) {
    return fail("floor marker ID " + std::to_string(id) + ": the printable markers are 1 to " +
                std::to_string(markers::kNumMarkerIds) + " (thesis Table 2.1)");
  }
  if (!(side_m > 0.0) || !std::isfinite(side_m)) return fail("floor marker side must be positive");
  if (photos < 1) return fail("the floor needs at least one photo");
  return true;
}

hal::Result<FloorReference> MeasureFloor(const OverheadCamera& overhead,
                                         const FloorMarkerOptions& floor,
                                         const markers::DetectorOptions& detector) {
  markers::DetectorOptions options = detector;
  options.marker_side_m_by_id[floor.id] = floor.side_m;
  Eigen::Matrix3d rotation_sum = Eigen::Matrix3d::Zero();
  Eigen::Vector3d translation_sum = Eigen::Vector3d::Zero();
  FloorReference reference;
  for (int i = 0; i < floor.photos; ++i) {
    auto seen = PhotographMarker(overhead, floor.id, options);
    if (!seen.ok()) return seen.status();
    if (!seen->has_value()) continue;
    const Eigen::Isometry3d T_camera_floor = FlatMarkerFrame(**seen);
    rotation_sum += T_camera_floor.linear();
    translation_sum += T_camera_floor.translation();
    ++reference.photos_seen;
  }
  if (reference.photos_seen == 0) {
    return hal::Status(hal::StatusCode::kUnavailable,
                       "the overhead camera did not see floor marker " + std::to_string(floor.id) +
                           " in " + std::to_string(floor.photos) +
                           " photos: lay it flat on the floor in the camera's view, off the "
                           "robot's path, and check its size and the camera's calibration");
  }
  reference.T_camera_floor.linear() = NearestRotation(rotation_sum);
  reference.T_camera_floor.translation() = translation_sum / reference.photos_seen;
  const Eigen::Isometry3d T_floor_camera = reference.T_camera_floor.inverse();
  reference.camera_height_m = T_floor_camera.translation().z();
  // The optical axis (z_C) in the floor frame against straight down.
  reference.camera_tilt_rad = std::acos(std::clamp(-T_floor_camera.linear()(2, 2), -1.0, 1.0));
  return reference;
}

Eigen::Isometry3d FlatMarkerFrame(const Eigen::Isometry3d& T_camera_marker) {
  Eigen::Matrix3d R_marker_flat;
  R_marker_flat << 0, -1, 0,  //
      -1, 0, 0,               //
      0, 0, -1;
  Eigen::Isometry3d T = T_camera_marker;
  T.linear() = T_camera_marker.linear() * R_marker_flat;
  return T;
}

geometry::Pose2 FloorPoseOfFlatMarker(const Eigen::Isometry3d& T_camera_floor,
                                      const Eigen::Isometry3d& T_camera_marker) {
  const Eigen::Isometry3d T_floor_flat =
      T_camera_floor.inverse() * FlatMarkerFrame(T_camera_marker);
  const Eigen::Vector3d top = T_floor_flat.linear().col(0);
  return {T_floor_flat.translation().x(), T_floor_flat.translation().y(),
          std::atan2(top.y(), top.x())};
}

MotionMeasure MeasureFromDetections(MotionKind kind, const Eigen::Isometry3d& T_camera_floor,
                                    const Eigen::Isometry3d& T_camera_before,
                                    const Eigen::Isometry3d& T_camera_after) {
  return MeasureFromPoses(kind, FloorPoseOfFlatMarker(T_camera_floor, T_camera_before),
                          FloorPoseOfFlatMarker(T_camera_floor, T_camera_after),
                          Eigen::Vector2d::Zero());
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
        auto before = PhotographMarker(rig.overhead, options.marker_id, options.detector);
        if (!before.ok()) return before.status();
        if (!before->has_value()) {
          ++result.runs_without_marker;
          continue;
        }
        if (hal::Status s = rig.robot->drive().Run(PrimitiveOf(kind), hal::Seconds(t)); !s.ok()) {
          return s;
        }
        if (hal::Status s = rig.robot->clock().WaitFor(hal::Seconds(options.settle_s)); !s.ok()) {
          return s;
        }
        auto after = PhotographMarker(rig.overhead, options.marker_id, options.detector);
        if (!after.ok()) return after.status();
        if (!after->has_value()) {
          ++result.runs_without_marker;
          continue;
        }
        runs.push_back(MeasureFromDetections(kind, rig.T_camera_floor, **before, **after));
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

}  // namespace otslam::motion
