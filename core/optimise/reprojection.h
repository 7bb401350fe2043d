// The residual both optimisations minimise (eq. 3.17): a marker-frame point carried into the
// camera and projected with the camera model's pinhole and OpenCV 5-parameter distortion,
// written once as a template so Ceres can differentiate it. Internal to core/optimise.
#pragma once

#include <ceres/rotation.h>

#include <Eigen/Core>
#include <array>
#include <cmath>

#include "core/camera/camera_model.h"
#include "core/map/frames.h"
#include "core/markers/marker_model.h"

namespace otslam::optimise {

using MarkerPoints = std::array<Eigen::Vector3d, markers::kPointsPerMarker>;
using MarkerPixels = std::array<Eigen::Vector2d, markers::kPointsPerMarker>;

// Same arithmetic as camera::CameraModel::Project, for Ceres's Jet types. False when the point
// is not in front of the camera.
template <typename T>
bool ProjectToPixel(const camera::CameraModel& k, const T p[3], T pixel[2]) {
  if (!(p[2] > T(1e-6))) return false;
  const T x = p[0] / p[2], y = p[1] / p[2];
  const T r2 = x * x + y * y;
  const auto& d = k.distortion;
  const T radial = T(1.0) + d[0] * r2 + d[1] * r2 * r2 + d[4] * r2 * r2 * r2;
  const T xd = x * radial + 2.0 * d[2] * x * y + d[3] * (r2 + 2.0 * x * x);
  const T yd = y * radial + d[2] * (r2 + 2.0 * y * y) + 2.0 * d[3] * x * y;
  pixel[0] = k.fx * xd + k.cx;
  pixel[1] = k.fy * yd + k.cy;
  return true;
}

// Six points of a marker posed by `pose` = [angle-axis (3), translation (3)] in some frame,
// written into that frame.
template <typename T>
void PosePoints(const T pose[6], const MarkerPoints& points, T out[][3]) {
  for (int j = 0; j < markers::kPointsPerMarker; ++j) {
    const T p[3] = {T(points[j].x()), T(points[j].y()), T(points[j].z())};
    ceres::AngleAxisRotatePoint(pose, p, out[j]);
    for (int i = 0; i < 3; ++i) out[j][i] += pose[3 + i];
  }
}

template <typename T>
bool Residuals(const camera::CameraModel& camera, const T camera_points[][3],
               const MarkerPixels& pixels, T* residuals) {
  for (int j = 0; j < markers::kPointsPerMarker; ++j) {
    T uv[2];
    if (!ProjectToPixel(camera, camera_points[j], uv)) return false;
    residuals[2 * j] = uv[0] - pixels[j].x();
    residuals[2 * j + 1] = uv[1] - pixels[j].y();
  }
  return true;
}

// The thesis's cost: one view's relative pose M (camera <- marker) alone.
struct RelativeReprojection {
  const camera::CameraModel& camera;
  MarkerPoints points;
  MarkerPixels pixels;

  template <typename T>
  bool operator()(const T* camera_from_marker, T* residuals) const {
    T p[markers::kPointsPerMarker][3];
    PosePoints(camera_from_marker, points, p);
    return Residuals(camera, p, pixels, residuals);
  }
};

// The joint cost: a planar robot pose [x, y, yaw] in M, the photo's pan error [radians] and a
// marker pose in M. The camera <- base transform is that of the commanded pan
// (localise::BaseFromCamera); the pan error turns the camera further about the pan axis, which
// stands at `pan_axis` in the base frame, pointing up.
struct JointReprojection {
  const camera::CameraModel& camera;
  Eigen::Matrix3d R_camera_base;
  Eigen::Vector3d t_camera_base;
  Eigen::Vector3d pan_axis;
  MarkerPoints points;
  MarkerPixels pixels;

  template <typename T>
  bool operator()(const T* robot, const T* pan_error, const T* map_from_marker,
                  T* residuals) const {
    T p[markers::kPointsPerMarker][3];
    PosePoints(map_from_marker, points, p);
    using std::cos, std::sin;
    const T c = cos(robot[2]), s = sin(robot[2]);
    const T cp = cos(pan_error[0]), sp = sin(pan_error[0]);
    for (auto& q : p) {
      // Map -> base (the inverse of the planar pose), back through the pan error about the pan
      // axis, then base -> camera at the commanded pan.
      const T dx = q[0] - robot[0], dy = q[1] - robot[1];
      const T ax = c * dx + s * dy - pan_axis.x(), ay = -s * dx + c * dy - pan_axis.y();
      const T b[3] = {cp * ax + sp * ay + pan_axis.x(), -sp * ax + cp * ay + pan_axis.y(), q[2]};
      for (int i = 0; i < 3; ++i) {
        q[i] = R_camera_base(i, 0) * b[0] + R_camera_base(i, 1) * b[1] +
               R_camera_base(i, 2) * b[2] + t_camera_base(i);
      }
    }
    return Residuals(camera, p, pixels, residuals);
  }
};

// The prior on a photo's pan error: zero mean, `sd_rad` counting as one pixel of reprojection.
struct PanErrorPrior {
  double sd_rad;
  template <typename T>
  bool operator()(const T* pan_error, T* residual) const {
    residual[0] = pan_error[0] / sd_rad;
    return true;
  }
};

// The robot's own estimate of its motion from one stop to the next (the map's poses of both,
// which dead reckoning carried from stop to stop): the pose of `to` in the frame of `from`,
// against the measured [dx, dy, dyaw], in standard deviations. The views alone leave the map's
// turn about a marker free when the only views linking two parts of it are far (a far marker's
// facing is barely in its pixels); this holds it where the robot knew how far it turned.
struct OdometryPrior {
  Eigen::Vector3d measured;  // metres, metres, radians, in the `from` stop's base frame
  double sd_m;
  double sd_rad;
  template <typename T>
  bool operator()(const T* from, const T* to, T* residual) const {
    using std::cos, std::sin;
    const T c = cos(from[2]), s = sin(from[2]);
    const T dx = to[0] - from[0], dy = to[1] - from[1];
    residual[0] = (c * dx + s * dy - measured.x()) / sd_m;
    residual[1] = (-s * dx + c * dy - measured.y()) / sd_m;
    // The turn's difference, wrapped into (-pi, pi] (atan2 keeps it smooth for Ceres's Jets).
    const T turn = to[2] - from[2] - measured.z();
    residual[2] = atan2(sin(turn), cos(turn)) / sd_rad;
    return true;
  }
};

// Angle-axis and translation of an isometry, and back.
std::array<double, 6> ToPoseBlock(const Eigen::Isometry3d& pose);
Eigen::Isometry3d FromPoseBlock(const double block[6]);

}  // namespace otslam::optimise
