// A marker's pose from its six labelled image points. The thesis's way comes first: a
// homography from the normalised model points (mean 0, standard deviation 1 in x and y) to the
// undistorted image rays, decomposed into R, t. A plane seen from afar or head-on has a second
// pose that explains the image almost as well (the "flip" users of ArUco and AprilTag complain
// about), so both local minima are refined on the distorted pixels by Levenberg-Marquardt and
// compared: the better one is the answer, and the ratio of their errors says how much the
// orientation can be trusted.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <vector>

#include "core/camera/camera_model.h"
#include "core/markers/marker_model.h"

namespace otslam::markers {

// Point correspondences: marker-frame points (metres, on the plane z = 0) and their distorted
// pixels. The six labelled points of a known marker, or the square's four corners.
struct PlanarCorrespondences {
  std::vector<Eigen::Vector3d> marker;
  std::vector<Eigen::Vector2d> pixels;
};

// Homography H with image ~ H * plane (homogeneous), by the direct linear transform on points
// normalised to mean 0 and standard deviation 1 in x and y on both sides. Nullopt if there are
// fewer than four points or they are degenerate.
std::optional<Eigen::Matrix3d> EstimateHomography(const std::vector<Eigen::Vector2d>& plane,
                                                  const std::vector<Eigen::Vector2d>& image);

// Decomposes H (marker plane in metres -> undistorted normalised image coordinates) into the
// pose with the plane in front of the camera: H ~ [r1 r2 t].
Eigen::Isometry3d PoseFromHomography(const Eigen::Matrix3d& h);

// The other planar solution to start from: the pose's plane mirrored about the plane through the
// marker centre perpendicular to the line of sight, which leaves the image unchanged under weak
// perspective.
Eigen::Isometry3d FlippedPose(const Eigen::Isometry3d& pose);

struct PoseOptions {
  int max_iterations = 20;  // Levenberg-Marquardt iterations per solution
  // Keep the second solution in MarkerPose::alternative when ambiguity is at least this.
  double keep_alternative_above = 0.3;
  // Two refined solutions closer than this (radians) are the same local minimum.
  double same_solution_angle = 0.5 * M_PI / 180.0;

  bool IsValid(std::string* error) const;
};
PoseOptions DefaultPoseOptions();

struct MarkerPose {
  Eigen::Isometry3d T_camera_marker = Eigen::Isometry3d::Identity();
  double rms_px = 0.0;  // reprojection RMS of the six points (distorted pixels)
  // rms_px / the second solution's RMS, in (0, 1]. When both starting points reach the same
  // minimum there is no second one, and the flipped start's own RMS stands in for it.
  double ambiguity = 0.0;
  std::optional<Eigen::Isometry3d> alternative;  // the second minimum, kept when ambiguous
  double alternative_rms_px = 0.0;               // the RMS the ambiguity divides by
};

// Reprojection RMS (pixels) under a pose; infinity if a point falls behind the camera.
double ReprojectionRms(const PlanarCorrespondences& points,
                       const Eigen::Isometry3d& T_camera_marker, const camera::CameraModel& camera);

// Pixel residuals (projected minus measured; u, v per point) of `points` under the pose (R, t),
// and into `jacobian`, when given, their derivatives by the left perturbation R <- exp(w) R,
// t <- t + dt (columns w, dt), in closed form through the lens distortion. False if a point is
// not in front of the camera.
bool ReprojectionResiduals(const PlanarCorrespondences& points, const Eigen::Matrix3d& R,
                           const Eigen::Vector3d& t, const camera::CameraModel& camera,
                           Eigen::VectorXd* residuals,
                           Eigen::Matrix<double, Eigen::Dynamic, 6>* jacobian = nullptr);

// Refines a pose by Levenberg-Marquardt on the distorted reprojection error.
Eigen::Isometry3d RefinePose(const PlanarCorrespondences& points, const Eigen::Isometry3d& initial,
                             const camera::CameraModel& camera, int max_iterations);

// The full estimate: homography, decomposition, both planar solutions refined. Nullopt if the
// points admit no homography.
std::optional<MarkerPose> EstimateMarkerPose(const PlanarCorrespondences& points,
                                             const camera::CameraModel& camera,
                                             const PoseOptions& options);

}  // namespace otslam::markers
