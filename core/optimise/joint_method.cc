// The joint bundle adjustment: robot planar poses and marker poses together, origin fixed.
#include <ceres/ceres.h>

#include <algorithm>
#include <cassert>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>

#include "core/optimise/optimise.h"
#include "core/optimise/views.h"

namespace otslam::optimise {

bool JointOptions::IsValid(std::string* error) const {
  auto fail = [&](const char* why) {
    if (error) *error = why;
    return false;
  };
  if (!(loss_scale_px > 0.0)) return fail("joint optimisation: loss_scale_px must be positive");
  if (!(max_ambiguity > 0.0 && max_ambiguity <= 1.0)) {
    return fail("joint optimisation: max_ambiguity must be in (0, 1]");
  }
  if (!(pan_sd_rad >= 0.0)) return fail("joint optimisation: pan_sd_rad must not be negative");
  if (!(odometry_sd_m >= 0.0) || !(odometry_sd_rad >= 0.0) || !(odometry_above_sigma_m >= 0.0) ||
      !(min_pixel_sd_px > 0.0)) {
    return fail(
        "joint optimisation: odometry_sd_m, odometry_sd_rad and odometry_above_sigma_m must not "
        "be negative, min_pixel_sd_px must be positive");
  }
  if (!(outlier_px > 0.0) || outlier_rounds < 0) {
    return fail("joint optimisation: outlier_px must be positive and outlier_rounds not negative");
  }
  if (!(outlier_ambiguous_above >= 0.0 && outlier_ambiguous_above <= 1.0)) {
    return fail("joint optimisation: outlier_ambiguous_above must be in [0, 1]");
  }
  if (!(merge_within_sides >= 0.0 && merge_within_sides < 1.0) || !(merge_facing_rad >= 0.0)) {
    return fail(
        "joint optimisation: merge_within_sides must be in [0, 1) (two markers are a side apart "
        "at least) and merge_facing_rad not negative");
  }
  if (max_iterations < 1 || !(function_tolerance > 0.0)) {
    return fail("joint optimisation: iterations and tolerance must be positive");
  }
  return true;
}

namespace {

ceres::LossFunction* MakeLoss(const JointOptions& o) {
  switch (o.loss) {
    case JointOptions::Loss::kNone:
      return nullptr;
    case JointOptions::Loss::kHuber:
      return new ceres::HuberLoss(o.loss_scale_px);
    case JointOptions::Loss::kCauchy:
      return new ceres::CauchyLoss(o.loss_scale_px);
  }
  return nullptr;
}

// Every parameter block of the problem in one buffer, in a fixed order: the stops' planar poses
// (x, y, yaw), the photos' pan errors, the nodes' marker poses (ToPoseBlock). Ceres's covariance
// orders the blocks by their addresses; in three vectors of their own that order followed the
// heap's layout, which moves from run to run, and so did the covariance's last bits (which decide
// whether the odometry prior is used).
class ParameterBlocks {
 public:
  ParameterBlocks(int n_stops, int n_photos, int n_nodes)
      : n_stops_(n_stops), n_photos_(n_photos), values_(3 * n_stops + n_photos + 6 * n_nodes) {}
  int stops() const { return n_stops_; }
  double* robot(int stop) { return &values_[RobotAt(stop)]; }
  const double* robot(int stop) const { return &values_[RobotAt(stop)]; }
  double* pan_error(int photo) { return &values_[PanErrorAt(photo)]; }
  double pan_error_rad(int photo) const { return values_[PanErrorAt(photo)]; }
  double* marker(int node) { return &values_[MarkerAt(node)]; }
  const double* marker(int node) const { return &values_[MarkerAt(node)]; }

 private:
  size_t RobotAt(int stop) const { return 3 * static_cast<size_t>(stop); }
  size_t PanErrorAt(int photo) const { return 3 * static_cast<size_t>(n_stops_) + photo; }
  size_t MarkerAt(int node) const {
    return 3 * static_cast<size_t>(n_stops_) + n_photos_ + 6 * static_cast<size_t>(node);
  }
  int n_stops_, n_photos_;
  std::vector<double> values_;
};

// One sigma of each placed marker's floor position (by index into `placed`, the origin first and
// zero) from the covariance at the solution, scaled by the residuals' variance (Ceres assumes
// unit-variance residuals). NaN when the covariance cannot be computed (a marker the data leaves
// free in some direction).
std::vector<Eigen::Vector2d> FloorSigmas(ceres::Problem& problem,
                                         const ceres::Solver::Summary& solved,
                                         ParameterBlocks& blocks, const std::vector<int>& placed) {
  ceres::Covariance::Options options;
  options.num_threads = 1;
  ceres::Covariance covariance(options);
  std::vector<std::pair<const double*, const double*>> pairs;
  for (size_t i = 1; i < placed.size(); ++i) {
    pairs.emplace_back(blocks.marker(placed[i]), blocks.marker(placed[i]));
  }
  const int dof = solved.num_residuals_reduced - solved.num_effective_parameters_reduced;
  const double variance = dof > 0 ? 2.0 * solved.final_cost / dof : 1.0;
  const bool ok = covariance.Compute(pairs, &problem);
  std::vector<Eigen::Vector2d> sigmas(placed.size(), Eigen::Vector2d::Zero());
  for (size_t i = 1; i < placed.size(); ++i) {
    double c[36];
    if (!ok ||
        !covariance.GetCovarianceBlock(blocks.marker(placed[i]), blocks.marker(placed[i]), c)) {
      sigmas[i].setConstant(std::nan(""));
      continue;
    }
    // Row-major 6 x 6: the translation's x and y are parameters 3 and 4.
    sigmas[i] =
        Eigen::Vector2d(std::sqrt(c[3 * 6 + 3] * variance), std::sqrt(c[4 * 6 + 4] * variance));
  }
  return sigmas;
}

// The largest of the sigmas; infinite when one could not be computed.
double LargestSigma(const std::vector<Eigen::Vector2d>& sigmas) {
  double largest = 0.0;
  for (const Eigen::Vector2d& s : sigmas) {
    if (!s.allFinite()) return std::numeric_limits<double>::infinity();
    largest = std::max(largest, s.maxCoeff());
  }
  return largest;
}

std::vector<int> PlacedNodes(const std::vector<bool>& linked) {
  std::vector<int> placed;
  for (int n = 0; n < static_cast<int>(linked.size()); ++n) {
    if (linked[n]) placed.push_back(n);
  }
  return placed;
}

// The views whose nodes a chain of shared stops links to the origin, and those nodes.
std::vector<View> LinkedViews(const std::vector<View>& views, int n_nodes,
                              const std::vector<int>& stop_of_photo, int n_stops,
                              std::vector<bool>* linked) {
  *linked = LinkedToOrigin(views, n_nodes, stop_of_photo, n_stops);
  std::vector<View> out;
  for (const View& v : views) {
    if ((*linked)[v.node]) out.push_back(v);
  }
  return out;
}

// Where a marker starts: the map's floor position (the mean of its sightings) with the height
// and rotation of its least ambiguous sighting. The map keeps the latest sighting's rotation,
// which may be a far view face on whose planar pose took the wrong one of its two solutions
// (off by tens of degrees), and the solver started from it may settle in the wrong minimum.
Eigen::Isometry3d StartingPose(const map::MarkerNode& node) {
  if (node.key == 0 || node.observations.empty()) return node.T_map_marker;
  const map::Observation* best = &node.observations.front();
  for (const map::Observation& o : node.observations) {
    if (o.ambiguity < best->ambiguity) best = &o;
  }
  Eigen::Isometry3d pose = best->T_map_marker;
  pose.translation().head<2>() = node.xy();
  return pose;
}

// One OdometryPrior between each pair of consecutive stops in the problem. Stops without views
// between them widen the deviation as a random walk would (by the root of the steps).
void AddOdometryPriors(ceres::Problem& problem, ParameterBlocks& blocks,
                       const std::vector<std::array<double, 3>>& initial_robot,
                       const JointOptions& options, double pixel_sd_px, ceres::LossFunction* loss) {
  int previous = -1;
  for (int s = 0; s < blocks.stops(); ++s) {
    if (!problem.HasParameterBlock(blocks.robot(s))) continue;
    if (previous >= 0) {
      const std::array<double, 3>& a = initial_robot[previous];
      const std::array<double, 3>& b = initial_robot[s];
      const double c = std::cos(a[2]), sn = std::sin(a[2]);
      const double dx = b[0] - a[0], dy = b[1] - a[1];
      const Eigen::Vector3d measured(c * dx + sn * dy, -sn * dx + c * dy,
                                     geometry::WrapAngle(b[2] - a[2]));
      const double steps = std::sqrt(static_cast<double>(s - previous));
      problem.AddResidualBlock(
          new ceres::AutoDiffCostFunction<OdometryPrior, 3, 3, 3>(
              new OdometryPrior{measured, options.odometry_sd_m * steps / pixel_sd_px,
                                options.odometry_sd_rad * steps / pixel_sd_px}),
          loss, blocks.robot(previous), blocks.robot(s));
    }
    previous = s;
  }
}

// Finds the nodes the solution shows to be one marker mapped twice (merge_within_sides)
// and moves each later node's views onto the earlier one. Returns the {kept, merged} node
// indices; the merged nodes are no longer linked.
std::vector<std::array<int, 2>> MergeCoincidentNodes(const map::MarkerMap& map,
                                                     const ParameterBlocks& blocks,
                                                     const JointOptions& options,
                                                     std::vector<bool>& linked,
                                                     std::vector<View>& views) {
  std::vector<std::array<int, 2>> merged;
  const double within_m = options.merge_within_sides * map.options().marker_side_m;
  if (within_m <= 0.0) return merged;
  const int n_nodes = static_cast<int>(linked.size());
  std::vector<int> into(n_nodes, -1);
  for (int b = 1; b < n_nodes; ++b) {
    if (!linked[b]) continue;
    const Eigen::Isometry3d pose_b = FromPoseBlock(blocks.marker(b));
    for (int a = 0; a < b; ++a) {
      if (!linked[a] || map.Nodes()[a].id != map.Nodes()[b].id) continue;
      const Eigen::Isometry3d pose_a = FromPoseBlock(blocks.marker(a));
      const double apart = (pose_a.translation() - pose_b.translation()).head<2>().norm();
      const double turned = std::abs(
          geometry::WrapAngle(map::MarkerFacingYaw(pose_a) - map::MarkerFacingYaw(pose_b)));
      if (apart < within_m && turned < options.merge_facing_rad) {
        into[b] = a;
        merged.push_back({a, b});
        linked[b] = false;
        break;
      }
    }
  }
  for (View& v : views) {
    if (into[v.node] >= 0) v.node = into[v.node];
  }
  return merged;
}

// No view left that places anything relative to the origin (every view of the origin ambiguous,
// or left out as unexplained): nothing can be placed, and the solver has no gauge to hold.
OptimisedMap Unanchored(const map::MarkerMap& map, int dropped_ambiguous, int dropped_outliers) {
  OptimisedMap empty = StartResult(map, "joint", {});
  empty.summary.dropped_ambiguous = dropped_ambiguous;
  empty.summary.dropped_outliers = dropped_outliers;
  for (const map::MarkerNode& node : map.Nodes()) empty.unplaced_keys.push_back(node.key);
  if (dropped_outliers > 0) {
    empty.summary.termination =
        "nothing placed: the origin's views were left out, the solution could not explain them";
  }
  return empty;
}

}  // namespace

OptimisedMap OptimiseJoint(const map::MarkerMap& map, const camera::CameraModel& camera,
                           const JointOptions& options) {
  assert(options.IsValid(nullptr));
  const auto start = std::chrono::steady_clock::now();
  int dropped = 0;
  const std::vector<View> all_views = CollectViews(map, options.max_ambiguity, &dropped);
  const int n_nodes = static_cast<int>(map.Nodes().size());
  const int n_photos = static_cast<int>(map.Photos().size());
  int n_stops = 0;
  const std::vector<int> stop_of_photo = StopOfPhoto(map, &n_stops);
  std::vector<bool> linked;
  std::vector<View> views = LinkedViews(all_views, n_nodes, stop_of_photo, n_stops, &linked);
  if (views.empty()) return Unanchored(map, dropped, 0);

  const map::MapOptions& mo = map.options();
  const std::vector<MarkerPoints> points = NodePoints(map);
  // One planar pose per stop, started from the stop's photo with the most views (a photo
  // without any is only dead reckoning).
  std::vector<int> views_of_photo(n_photos, 0);
  for (const View& v : views) ++views_of_photo[v.photo];
  std::vector<int> start_photo(n_stops, -1);
  for (int p = 0; p < n_photos; ++p) {
    int& best = start_photo[stop_of_photo[p]];
    if (best < 0 || views_of_photo[p] > views_of_photo[best]) best = p;
  }
  ParameterBlocks blocks(n_stops, n_photos, n_nodes);
  std::vector<std::array<double, 3>> initial_robot(n_stops);
  for (int s = 0; s < n_stops; ++s) {
    const geometry::Pose2& r = map.Photos()[start_photo[s]].robot;
    initial_robot[s] = {r.x, r.y, r.yaw};
    std::copy(initial_robot[s].begin(), initial_robot[s].end(), blocks.robot(s));
  }
  for (int n = 0; n < n_nodes; ++n) {
    const std::array<double, 6> pose = ToPoseBlock(StartingPose(map.Nodes()[n]));
    std::copy(pose.begin(), pose.end(), blocks.marker(n));
  }

  auto camera_from_marker = [&](const View& v) {
    const double* r = blocks.robot(stop_of_photo[v.photo]);
    const Eigen::Isometry3d T_map_camera =
        localise::CameraPose({r[0], r[1], r[2]}, mo.mount,
                             map.Photos()[v.photo].pan_rad + blocks.pan_error_rad(v.photo));
    return T_map_camera.inverse() * FromPoseBlock(blocks.marker(v.node));
  };
  const double rms_initial_px = ReprojectionRms(views, camera, points, camera_from_marker);

  std::unique_ptr<ceres::LossFunction> loss(MakeLoss(options));
  const Eigen::Vector3d pan_axis(mo.mount.pan_axis_forward_m, mo.mount.left_m, mo.mount.height_m);
  ceres::Solver::Options solver;
  solver.linear_solver_type = ceres::SPARSE_SCHUR;
  // Eigen's sparse Cholesky: one thread whatever OpenMP says (Debian's CHOLMOD starts its own).
  solver.sparse_linear_algebra_library_type = ceres::EIGEN_SPARSE;
  solver.num_threads = 1;
  solver.max_num_iterations = options.max_iterations;
  solver.function_tolerance = options.function_tolerance;
  solver.logging_type = ceres::SILENT;
  ceres::Problem::Options problem_options;
  problem_options.loss_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  std::unique_ptr<ceres::Problem> problem;
  ceres::Solver::Summary solved;
  int iterations = 0, outliers = 0, removals = 0, ambiguous_removals = 0;
  // The pixels' noise, one standard deviation, as the last solution's residuals show it: the
  // odometry prior counts in the pixels' units, so its weight against them is that of its
  // deviations against the pixels' (a detector good to a tenth of a pixel outweighs it tenfold).
  // Unknown until the views alone have been solved once.
  double pixel_sd_px = 0.0;
  const bool use_odometry = options.odometry_sd_m > 0.0 && options.odometry_sd_rad > 0.0;
  std::unique_ptr<ceres::LossFunction> odometry_loss;
  std::vector<Eigen::Vector2d> sigmas;     // of the placed markers at the last solution, if known
  std::vector<std::array<int, 2>> merged;  // node indices {kept, merged}
  // A solution the loop would accept: does it show a marker mapped twice? Then again, merged.
  auto merges_more = [&] {
    const std::vector<std::array<int, 2>> more =
        MergeCoincidentNodes(map, blocks, options, linked, views);
    merged.insert(merged.end(), more.begin(), more.end());
    return !more.empty();
  };
  for (;;) {
    sigmas.clear();
    problem = std::make_unique<ceres::Problem>(problem_options);
    for (const View& v : views) {
      const Eigen::Isometry3d T_camera_base =
          localise::BaseFromCamera(mo.mount, map.Photos()[v.photo].pan_rad).inverse();
      problem->AddResidualBlock(
          new ceres::AutoDiffCostFunction<JointReprojection, 2 * markers::kPointsPerMarker, 3, 1,
                                          6>(
              new JointReprojection{camera, T_camera_base.linear(), T_camera_base.translation(),
                                    pan_axis, points[v.node], v.observation->points}),
          loss.get(), blocks.robot(stop_of_photo[v.photo]), blocks.pan_error(v.photo),
          blocks.marker(v.node));
    }
    for (int p = 0; p < n_photos; ++p) {
      if (!problem->HasParameterBlock(blocks.pan_error(p))) continue;
      if (options.pan_sd_rad > 0.0) {
        problem->AddResidualBlock(new ceres::AutoDiffCostFunction<PanErrorPrior, 1, 1>(
                                      new PanErrorPrior{options.pan_sd_rad}),
                                  nullptr, blocks.pan_error(p));
      } else {
        problem->SetParameterBlockConstant(blocks.pan_error(p));
      }
    }
    const bool with_odometry = use_odometry && pixel_sd_px > 0.0;
    if (with_odometry) {
      // Beyond one deviation linear: a stop the robot relocalised at (its estimate jumped) pulls
      // no harder than one a deviation off.
      odometry_loss = std::make_unique<ceres::HuberLoss>(pixel_sd_px);
      AddOdometryPriors(*problem, blocks, initial_robot, options, pixel_sd_px, odometry_loss.get());
    }
    // The gauge: planar robot poses leave M free to slide and turn on the floor, so the origin
    // marker's floor position and rotation are held (they define M). Its height is not a gauge
    // freedom: the robots stand on the floor, and the first sighting's height (from one noisy
    // pose) would otherwise bend every later view of the origin.
    problem->SetManifold(blocks.marker(0), new ceres::SubsetManifold(6, {0, 1, 2, 3, 4}));
    ceres::Solve(solver, problem.get(), &solved);
    iterations += solved.num_successful_steps + solved.num_unsuccessful_steps;
    // A view the solution explains this badly is a wrong association (a marker taken for
    // another of its ID) or a bad detection: the robust loss only tempers its pull on the map.
    // The ambiguous ones are left out first, and the clear ones judged again without them: a
    // far marker seen face on lands farthest off, so it is the likeliest to have been taken for
    // a neighbour of its ID, and while such views pull the solution, the clear views they
    // contradict are the ones it explains badly (L-room, seed 10: the origin re-seen from 3.6 m
    // taken for the wall marker 42 cm from it held the loop open, and leaving out every view
    // over 3 px at once dropped the near, clear views that close it).
    auto ambiguous = [&](const View& v) {
      return v.observation->ambiguity > options.outlier_ambiguous_above;
    };
    std::vector<bool> unexplained(views.size());
    bool ambiguous_unexplained = false;
    for (size_t i = 0; i < views.size(); ++i) {
      unexplained[i] =
          ReprojectionRms({views[i]}, camera, points, camera_from_marker) > options.outlier_px;
      ambiguous_unexplained = ambiguous_unexplained || (unexplained[i] && ambiguous(views[i]));
    }
    int& rounds = ambiguous_unexplained ? ambiguous_removals : removals;
    std::vector<View> kept;
    for (size_t i = 0; i < views.size(); ++i) {
      const bool leave_out = rounds < options.outlier_rounds && unexplained[i] &&
                             (ambiguous(views[i]) || !ambiguous_unexplained);
      if (!leave_out) kept.push_back(views[i]);
    }
    if (kept.size() == views.size()) {
      if (with_odometry || !use_odometry) {
        if (merges_more()) continue;
        break;
      }
      // Do the views alone pin every marker down? Where they do, the robot's estimate of its
      // motion (a few centimetres off per stop) would only blur them.
      sigmas = FloorSigmas(*problem, solved, blocks, PlacedNodes(linked));
      if (LargestSigma(sigmas) <= options.odometry_above_sigma_m) {
        if (merges_more()) continue;
        break;
      }
      pixel_sd_px = std::max(ReprojectionRms(views, camera, points, camera_from_marker),
                             options.min_pixel_sd_px);
      continue;  // again, with the odometry
    }
    ++rounds;
    outliers += static_cast<int>(views.size() - kept.size());
    views = LinkedViews(kept, n_nodes, stop_of_photo, n_stops, &linked);
    if (views.empty()) return Unanchored(map, dropped, outliers);
  }

  OptimisedMap result = StartResult(map, "joint", views);
  OptimisationSummary& summary = result.summary;
  summary.dropped_ambiguous = dropped;
  summary.dropped_outliers = outliers;
  summary.merged_nodes = static_cast<int>(merged.size());
  summary.rms_initial_px = rms_initial_px;
  summary.iterations = iterations;
  summary.converged = solved.termination_type == ceres::CONVERGENCE;
  summary.termination = solved.message;
  summary.rms_final_px = ReprojectionRms(views, camera, points, camera_from_marker);
  summary.rms_final_map_px = summary.rms_final_px;

  std::vector<bool> merged_away(n_nodes, false);
  for (const auto& [kept, gone] : merged) {
    merged_away[gone] = true;
    result.merged_keys.push_back({map.Nodes()[kept].key, map.Nodes()[gone].key});
  }
  for (int n = 0; n < n_nodes; ++n) {
    if (linked[n]) {
      result.markers.push_back({map.Nodes()[n].key, map.Nodes()[n].id,
                                FromPoseBlock(blocks.marker(n)), Eigen::Vector2d::Zero()});
    } else if (!merged_away[n]) {
      result.unplaced_keys.push_back(map.Nodes()[n].key);
    }
  }
  std::vector<bool> stop_used(n_stops, false);
  for (const View& v : views) stop_used[stop_of_photo[v.photo]] = true;
  for (int p = 0; p < n_photos; ++p) {
    if (!stop_used[stop_of_photo[p]]) continue;
    const double* r = blocks.robot(stop_of_photo[p]);
    result.robot[p] = {r[0], r[1], geometry::WrapAngle(r[2])};
  }
  if (options.compute_uncertainty) {
    if (sigmas.empty()) sigmas = FloorSigmas(*problem, solved, blocks, PlacedNodes(linked));
    for (size_t i = 0; i < sigmas.size(); ++i) result.markers[i].sigma_xy_m = sigmas[i];
  }
  FinishSigmas(summary, result.markers);
  summary.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace otslam::optimise
