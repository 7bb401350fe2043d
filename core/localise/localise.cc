#include "core/localise/localise.h"

#include <cmath>
#include <limits>

namespace otslam::localise {
namespace {

// Camera axes (OpenCV) in the pan frame P: z_C = x_P, x_C = -y_P, y_C = -z_P.
Eigen::Matrix3d PanFromCameraAxes() {
  Eigen::Matrix3d r;
  r << 0, 0, 1,  //
      -1, 0, 0,  //
      0, -1, 0;
  return r;
}

// Origin marker axes in the map frame: x_K = y_M, y_K = -z_M, z_K = -x_M.
Eigen::Matrix3d MapFromMarkerAxes() {
  Eigen::Matrix3d r;
  r << 0, 0, -1,  //
      1, 0, 0,    //
      0, -1, 0;
  return r;
}

}  // namespace

Eigen::Isometry3d BaseFromCamera(const CameraMount& mount, double pan_rad) {
  Eigen::Isometry3d pan_axis = Eigen::Isometry3d::Identity();
  pan_axis.translation() = Eigen::Vector3d(mount.pan_axis_forward_m, mount.left_m, mount.height_m);
  pan_axis.linear() = Eigen::AngleAxisd(pan_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  Eigen::Isometry3d optics = Eigen::Isometry3d::Identity();
  optics.translation() = Eigen::Vector3d(mount.forward_m - mount.pan_axis_forward_m, 0.0, 0.0);
  // A positive tilt looks up: about the pan frame's y axis that is a negative angle.
  optics.linear() =
      Eigen::AngleAxisd(-mount.tilt_rad, Eigen::Vector3d::UnitY()).toRotationMatrix() *
      PanFromCameraAxes();
  return pan_axis * optics;
}

Eigen::Isometry3d OriginAnchor(const Eigen::Isometry3d& T_camera_origin, const CameraMount& mount,
                               double pan_rad) {
  const Eigen::Matrix3d axes = MapFromMarkerAxes();
  const Eigen::Isometry3d T_origin_base =
      T_camera_origin.inverse() * BaseFromCamera(mount, pan_rad).inverse();
  Eigen::Isometry3d anchor = Eigen::Isometry3d::Identity();
  anchor.linear() = axes;
  // The base stands on the floor (z_M = 0): that fixes the marker's height above it.
  anchor.translation() = Eigen::Vector3d(0.0, 0.0, -(axes * T_origin_base.translation()).z());
  return anchor;
}

Eigen::Isometry3d CameraFromOrigin(const Eigen::Isometry3d& T_map_origin,
                                   const Eigen::Isometry3d& T_camera_origin) {
  return T_map_origin * T_camera_origin.inverse();
}

Eigen::Isometry3d ChainThroughMarker(const Eigen::Isometry3d& T_map_camera_prev,
                                     const Eigen::Isometry3d& T_camera_marker_prev,
                                     const Eigen::Isometry3d& T_camera_marker_now) {
  return T_map_camera_prev * T_camera_marker_prev * T_camera_marker_now.inverse();
}

Eigen::Isometry3d EvasionG(double forward_m, double left_m, double turn_rad) {
  // The displacement in the camera frame before the turn: OpenCV x is right, z forward, and a
  // left turn rotates about the camera's -y axis (y points down).
  Eigen::Isometry3d displacement = Eigen::Isometry3d::Identity();
  displacement.translation() = Eigen::Vector3d(-left_m, 0.0, forward_m);
  displacement.linear() = Eigen::AngleAxisd(-turn_rad, Eigen::Vector3d::UnitY()).toRotationMatrix();
  return displacement.inverse();
}

Eigen::Isometry3d ThesisEvasionG() { return EvasionG(0.07071, 0.17071, M_PI / 2.0); }

Eigen::Isometry3d PredictAfterEvasion(const Eigen::Isometry3d& T_map_camera,
                                      const Eigen::Isometry3d& G) {
  const Eigen::Isometry3d E = G * T_map_camera.inverse();  // eq. 3.7
  return E.inverse();                                      // eq. 3.8
}

geometry::Pose2 BasePose(const Eigen::Isometry3d& T_map_camera, const CameraMount& mount,
                         double pan_rad) {
  return geometry::Pose2::FromIsometry3(T_map_camera * BaseFromCamera(mount, pan_rad).inverse());
}

Eigen::Isometry3d CameraPose(const geometry::Pose2& base, const CameraMount& mount,
                             double pan_rad) {
  return base.ToIsometry3() * BaseFromCamera(mount, pan_rad);
}

double FacingError(const Eigen::Isometry3d& T_camera_marker) {
  const Eigen::Matrix3d& r = T_camera_marker.linear();
  return std::atan2(r(0, 2), r(2, 2));
}

double FloorDistance(const Eigen::Isometry3d& T_camera_marker) {
  const Eigen::Vector3d& t = T_camera_marker.translation();
  return std::hypot(t.x(), t.z());
}

std::optional<size_t> SelectReference(const std::vector<markers::MarkerDetection>& detections,
                                      const ReferenceOptions& options) {
  std::optional<size_t> best;
  double best_error = std::numeric_limits<double>::infinity();
  double best_distance = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < detections.size(); ++i) {
    if (detections[i].id != options.wall_marker_id) continue;
    const double error = std::abs(FacingError(detections[i].T_camera_marker));
    const double distance = FloorDistance(detections[i].T_camera_marker);
    const bool tie = std::abs(error - best_error) <= options.tie_rad;
    if ((!tie && error < best_error) || (tie && distance < best_distance)) {
      best = i;
      best_error = error;
      best_distance = distance;
    }
  }
  return best;
}

}  // namespace otslam::localise
