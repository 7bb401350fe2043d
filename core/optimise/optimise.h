// Both map optimisations, with Ceres (thesis §2.5, §3.9, §4.3).
//
// OptimiseThesis is the thesis's method: each observation's relative pose M_i^w, started from
// what the map predicts (C_i^-1 MG_w), is refined alone by the reprojection error of its six
// points (eq. 3.17, with lens distortion); the global poses are recomposed, MG = C M (eq. 3.16),
// and averaged per node. Markers are related only through the (fixed) robot poses, so it
// polishes each view but cannot correct the robot poses: the thesis's own limit.
//
// OptimiseJoint goes beyond it: one bundle adjustment over every photo's planar robot pose
// (x, y, yaw, with the camera mount known), every photo's pan error (the servo does not reach
// exactly the commanded angle) and every marker's 6-DoF pose,
// using all observations, so markers seen together constrain each other and re-seeing the
// origin closes the loop. The origin marker's floor position and rotation are held (the gauge;
// its height above the floor is estimated). Sparse Schur, robust loss, one thread.
//
// Both take the map's confirmed nodes and their observations; candidates are never used.
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <string>
#include <vector>

#include "core/camera/camera_model.h"
#include "core/geometry/pose2.h"
#include "core/map/map.h"
#include "core/map/map_picture.h"

namespace otslam::optimise {

struct OptimisedMarker {
  int key = 0;  // map::MarkerNode::key
  int id = 0;
  Eigen::Isometry3d T_map_marker = Eigen::Isometry3d::Identity();
  // One standard deviation of the floor position along x_M and y_M, metres (the thesis's
  // "uncertainty"). Thesis method: the spread of the node's recomposed sightings. Joint: from
  // the covariance at the solution, scaled by the residuals' variance. 0 for the origin.
  Eigen::Vector2d sigma_xy_m = Eigen::Vector2d::Zero();
};

// Table 4.1's row for one method.
struct OptimisationSummary {
  std::string method;         // "thesis" or "joint"
  int markers = 0;            // nodes placed (the origin included)
  int images = 0;             // photos whose observations were used
  int observations = 0;       // marker views used
  int dropped_ambiguous = 0;  // views left out for ambiguity (joint only)
  int dropped_outliers = 0;   // views the first solution could not explain (joint only)
  int merged_nodes = 0;       // nodes found to be a marker mapped twice (joint only)
  int iterations = 0;         // Levenberg-Marquardt iterations (thesis: summed over the views)
  // Reprojection RMS over every point of the views used, pixels. Initial: the map as built
  // (each node's global pose seen through each photo's estimated camera). Final: thesis, its
  // refined relative poses (what the thesis reports); joint, the jointly optimised model.
  double rms_initial_px = 0.0;
  double rms_final_px = 0.0;
  // The final map seen through the final robot poses: for the thesis method this is the
  // recomposed, averaged map through the unchanged robot poses (its honest figure).
  double rms_final_map_px = 0.0;
  // The largest sigma in the thesis's x (along the origin's wall, = y_M) and z (= -x_M).
  double max_sigma_thesis_x_m = 0.0;
  double max_sigma_thesis_z_m = 0.0;
  double seconds = 0.0;     // wall time (std::chrono::steady_clock)
  bool converged = false;   // Ceres reported convergence (every view, for the thesis method)
  std::string termination;  // Ceres's message, or why nothing was done
};

struct OptimisedMap {
  std::vector<OptimisedMarker> markers;  // placed nodes, in map order (the origin first)
  // Nodes that could not be placed: no chain of shared photos links them to the origin, or all
  // their views were dropped. They keep their map pose and are not in `markers`.
  std::vector<int> unplaced_keys;
  // Joint only: {kept, merged} node keys of each marker found mapped twice (merge_within_sides).
  // The merged node's views place the kept one; it is in neither `markers` nor `unplaced_keys`.
  std::vector<std::array<int, 2>> merged_keys;
  // One pose per map photo (map.Photos() order): optimised where the photo took part,
  // otherwise the map's estimate.
  std::vector<geometry::Pose2> robot;
  OptimisationSummary summary;

  const OptimisedMarker* Find(int key) const;
  // The placed markers for map pictures (map::WriteComparisonPicture, WriteFinalMapPicture).
  std::vector<map::MapMarker> AsMapMarkers() const;
};

struct ThesisOptions {
  int max_iterations_per_view = 200;
  double function_tolerance = 1e-10;
  bool IsValid(std::string* error) const;
};

struct JointOptions {
  enum class Loss { kNone, kHuber, kCauchy };
  Loss loss = Loss::kHuber;
  double loss_scale_px = 1.0;  // residuals beyond this many pixels count linearly (Huber)
  // Views whose two pose solutions explain the image nearly equally (ambiguity near 1) are
  // left out: their pixels are fine, but the map's starting pose for a marker seen only so may
  // sit in the wrong minimum. 1.0 keeps every view.
  double max_ambiguity = 0.95;
  // The pan servo's error, one standard deviation: each photo's pan is estimated about the
  // commanded angle with this prior (it weighs as much as one pixel of reprojection). An SG90
  // hobby servo, as on the K0073, misses by about a degree. 0 holds the pan as commanded.
  double pan_sd_rad = 1.0 * M_PI / 180.0;
  // The robot's estimated motion between consecutive stops of the problem (the map's poses),
  // one standard deviation per stop: a prior on each pair of stops, beyond one deviation counted
  // linearly (Huber). It only couples stops the views already put in the problem; it places no
  // marker. The views are solved alone first; only when they leave some marker's floor position
  // more uncertain than `odometry_above_sigma_m` (one sigma, from the covariance) is the prior
  // added and the problem solved again: in a loop whose only views linking two parts of the map
  // are far ones, the map's turn about the origin is barely in the pixels (L-room, seed 9: the
  // views alone turned it 7 degrees, 16 cm RMS against 2.4 cm as built). The prior then counts
  // against the pixels as its deviations against theirs, the views' residual RMS (at least
  // `min_pixel_sd_px`) taken as the pixels' deviation. The defaults: the 68th percentile of the
  // map's stop-to-stop motion error on the L-room runs (1.3 cm, 0.65 degrees, seeds 1-10).
  // 0 (either) leaves the prior out.
  double odometry_sd_m = 0.01;
  double odometry_sd_rad = 0.5 * M_PI / 180.0;
  double odometry_above_sigma_m = 0.10;
  double min_pixel_sd_px = 0.05;
  // After a solution, views whose reprojection RMS exceeds `outlier_px` are left out and the
  // rest solved again, at most `outlier_rounds` times. Good views end within a pixel.
  double outlier_px = 3.0;
  int outlier_rounds = 2;
  // While some view over `outlier_px` is more ambiguous than this (MarkerDetection::ambiguity),
  // only such views are left out, and the clear ones are judged on the solution without them
  // (at most `outlier_rounds` rounds of each). 1.0: every view over `outlier_px` at once.
  double outlier_ambiguous_above = 0.3;
  // Two nodes of one ID that a solution places within `merge_within_sides` marker sides
  // (MapOptions::marker_side_m) of each other on the floor, facing within `merge_facing_rad`,
  // are one marker mapped twice: re-seen when the map's estimate had drifted beyond its
  // association gate, it became a second node, and the views that see both have placed them
  // together. The later node's views are given the earlier's pose and the problem solved again.
  // Two printed markers facing the same way cannot be that close: their squares would overlap
  // (with quiet zones their centres lie 1.5 sides apart at least); two on the faces of a box's
  // corner face 90 degrees apart. 0 merges nothing.
  double merge_within_sides = 0.75;
  double merge_facing_rad = 45.0 * M_PI / 180.0;
  int max_iterations = 100;
  double function_tolerance = 1e-8;
  bool compute_uncertainty = true;  // covariance of the marker positions (costs a few ms)
  bool IsValid(std::string* error) const;
};

// Precondition: options.IsValid(), camera.IsValid(). A map without an origin or without
// observations gives an empty result whose summary says so.
OptimisedMap OptimiseThesis(const map::MarkerMap& map, const camera::CameraModel& camera,
                            const ThesisOptions& options = {});
OptimisedMap OptimiseJoint(const map::MarkerMap& map, const camera::CameraModel& camera,
                           const JointOptions& options = {});

}  // namespace otslam::optimise
