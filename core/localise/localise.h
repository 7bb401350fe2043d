// Where the robot is, from what its camera sees (thesis section 3.7, digest section 6). The
// thesis writes a camera pose C (camera frame to map frame, so that a marker's global pose is
// MG = C M, eq. 3.16) and a marker's relative pose M (marker frame to camera frame, our
// MarkerDetection::T_camera_marker). Everything here is that algebra on Eigen::Isometry3d, in
// our frames (docs/conventions.md: OpenCV camera, map frame M anchored on the origin marker with
// REP-103 axes on the floor), so the thesis's -z camera and its centimetres are converted here.
#pragma once

#include <Eigen/Geometry>
#include <optional>
#include <vector>

#include "core/geometry/pose2.h"
#include "core/markers/detection.h"

namespace otslam::localise {

// Where the camera sits on the robot (base frame B, docs/conventions.md). Metres, radians.
struct CameraMount {
  double forward_m = 0.08;  // optical centre ahead of the base origin, at zero pan
  double left_m = 0.0;
  double height_m = 0.12;            // above the floor
  double pan_axis_forward_m = 0.08;  // the pan axis, ahead of the base origin
  double tilt_rad = 0.0;             // positive looks up
};

// T_base_camera: camera frame (OpenCV) to base frame at pan angle `pan_rad` (positive left). The
// optical centre sits `forward_m - pan_axis_forward_m` ahead of the pan axis and swings with it.
Eigen::Isometry3d BaseFromCamera(const CameraMount& mount, double pan_rad);

// The map frame's anchor: T_map_marker of the origin marker. Axes follow docs/conventions.md
// (x_M = -z_K, y_M = x_K, z_M = -y_K) and the origin is on the floor below the marker's centre,
// whose height follows from the first sighting `T_camera_origin` taken by a level robot with
// the camera at `pan_rad`.
Eigen::Isometry3d OriginAnchor(const Eigen::Isometry3d& T_camera_origin, const CameraMount& mount,
                               double pan_rad);

// Eq. 3.4, C_i = (M_i^0)^-1, taken into the map frame by the origin's anchor: T_map_camera.
Eigen::Isometry3d CameraFromOrigin(const Eigen::Isometry3d& T_map_origin,
                                   const Eigen::Isometry3d& T_camera_origin);

// Eq. 3.5-3.6: a marker seen in the previous photo (M_ant) and in this one (M_act) carries the
// previous camera pose over: the marker's global pose C_ant M_ant is the same in both, so
// C_act = C_ant M_ant M_act^-1 (the thesis writes the displacement D = M_ant M_act^-1 on the
// other side because its C maps the other way round).
Eigen::Isometry3d ChainThroughMarker(const Eigen::Isometry3d& T_map_camera_prev,
                                     const Eigen::Isometry3d& T_camera_marker_prev,
                                     const Eigen::Isometry3d& T_camera_marker_now);

// The evasion's G matrix (eq. 3.7-3.8), in our camera frame and metres: E = G C^-1 and
// C_next = E^-1, so G^-1 is the camera's displacement over the evasion, expressed in the camera
// frame before it. `forward_m`, `left_m` and `turn_rad` describe that displacement.
Eigen::Isometry3d EvasionG(double forward_m, double left_m, double turn_rad);
// The thesis's G, built from Table 3.4's 0.5 s row (two arcs, 90 degrees): in its frame (camera
// down -z, centimetres) G = [0 0 -0.99 -7.071; 0 1 0 0; 0.99 0 0 17.071; 0 0 0 1], that is the
// camera moves 7.071 cm forward and 17.071 cm left while turning 90 degrees left. Its 0.99 are
// rounded unit entries; ours is an exact rotation.
Eigen::Isometry3d ThesisEvasionG();
// Eq. 3.7-3.8.
Eigen::Isometry3d PredictAfterEvasion(const Eigen::Isometry3d& T_map_camera,
                                      const Eigen::Isometry3d& G);

// The robot's planar pose in the map from the camera's pose and the pan angle.
geometry::Pose2 BasePose(const Eigen::Isometry3d& T_map_camera, const CameraMount& mount,
                         double pan_rad);
// The camera's pose for a robot standing at `base` (level, on the floor).
Eigen::Isometry3d CameraPose(const geometry::Pose2& base, const CameraMount& mount, double pan_rad);

// Signed angle (radians) by which the marker's face is turned about the camera's vertical axis:
// the thesis's theta = arccos(r33) (z-y-z Euler form, eq. 3.9-3.11) with the sign that says
// which way to turn. Positive: the robot should turn right (clockwise) to face it squarely.
double FacingError(const Eigen::Isometry3d& T_camera_marker);

// Distance in the camera's floor plane (x, z): the thesis's d = sqrt(t_x^2 + t_z^2).
double FloorDistance(const Eigen::Isometry3d& T_camera_marker);

struct ReferenceOptions {
  int wall_marker_id = 1;               // the set P of wall markers (thesis section 3.1)
  double tie_rad = 2.0 * M_PI / 180.0;  // facing errors closer than this count as a tie
};

// Reference marker (section 3.7.1): among the wall markers, the one whose orientation is most
// similar to the robot's (smallest |FacingError|); ties broken by the smallest distance. Returns
// the index into `detections`, or nothing when no wall marker is in view.
std::optional<size_t> SelectReference(const std::vector<markers::MarkerDetection>& detections,
                                      const ReferenceOptions& options);

}  // namespace otslam::localise
