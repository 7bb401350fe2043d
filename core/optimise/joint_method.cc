// The joint bundle adjustment: robot planar poses and marker poses together, origin fixed.
#include <ceres/ceres.h>

#include <cassert>
#include <chrono>
#include <cmath>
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
  if (!(outlier_px > 0.0) || outlier_rounds < 0) {
    return fail("joint optimisation: outlier_px must be positive and outlier_rounds not negative");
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

// One sigma of each placed marker's floor position from the covariance at the solution, scaled
// by the residuals' variance (Ceres assumes unit-variance residuals). NaN when the covariance
// cannot be computed (a marker the data leaves free in some direction).
void MarkerSigmas(ceres::Problem& problem, const ceres::Solver::Summary& solved,
                  std::vector<std::array<double, 6>>& blocks, const std::vector<int>& placed,
                  std::vector<OptimisedMarker>& markers) {
  ceres::Covariance::Options options;
  options.num_threads = 1;
  ceres::Covariance covariance(options);
  std::vector<std::pair<const double*, const double*>> pairs;
  for (size_t i = 1; i < placed.size(); ++i) {
    pairs.emplace_back(blocks[placed[i]].data(), blocks[placed[i]].data());
  }
  const int dof = solved.num_residuals_reduced - solved.num_effective_parameters_reduced;
  const double variance = dof > 0 ? 2.0 * solved.final_cost / dof : 1.0;
  const bool ok = covariance.Compute(pairs, &problem);
  for (size_t i = 1; i < placed.size(); ++i) {
    double c[36];
    if (!ok ||
        !covariance.GetCovarianceBlock(blocks[placed[i]].data(), blocks[placed[i]].data(), c)) {
      markers[i].sigma_xy_m.setConstant(std::nan(""));
      continue;
    }
    // Row-major 6 x 6: the translation's x and y are parameters 3 and 4.
    markers[i].sigma_xy_m =
        Eigen::Vector2d(std::sqrt(c[3 * 6 + 3] * variance), std::sqrt(c[4 * 6 + 4] * variance));
  }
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
  std::vector<std::array<double, 3>> robot(n_stops);
  for (int s = 0; s < n_stops; ++s) {
    const geometry::Pose2& r = map.Photos()[start_photo[s]].robot;
    robot[s] = {r.x, r.y, r.yaw};
  }
  std::vector<std::array<double, 6>> marker(n_nodes);
  for (int n = 0; n < n_nodes; ++n) marker[n] = ToPoseBlock(map.Nodes()[n].T_map_marker);

  std::vector<double> pan_error(n_photos, 0.0);
  auto camera_from_marker = [&](const View& v) {
    const std::array<double, 3>& r = robot[stop_of_photo[v.photo]];
    const Eigen::Isometry3d T_map_camera = localise::CameraPose(
        {r[0], r[1], r[2]}, mo.mount, map.Photos()[v.photo].pan_rad + pan_error[v.photo]);
    return T_map_camera.inverse() * FromPoseBlock(marker[v.node].data());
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
  int iterations = 0, outliers = 0;
  for (int round = 0;; ++round) {
    problem = std::make_unique<ceres::Problem>(problem_options);
    for (const View& v : views) {
      const Eigen::Isometry3d T_camera_base =
          localise::BaseFromCamera(mo.mount, map.Photos()[v.photo].pan_rad).inverse();
      problem->AddResidualBlock(
          new ceres::AutoDiffCostFunction<JointReprojection, 2 * markers::kPointsPerMarker, 3, 1,
                                          6>(
              new JointReprojection{camera, T_camera_base.linear(), T_camera_base.translation(),
                                    pan_axis, points[v.node], v.observation->points}),
          loss.get(), robot[stop_of_photo[v.photo]].data(), &pan_error[v.photo],
          marker[v.node].data());
    }
    for (int p = 0; p < n_photos; ++p) {
      if (!problem->HasParameterBlock(&pan_error[p])) continue;
      if (options.pan_sd_rad > 0.0) {
        problem->AddResidualBlock(new ceres::AutoDiffCostFunction<PanErrorPrior, 1, 1>(
                                      new PanErrorPrior{options.pan_sd_rad}),
                                  nullptr, &pan_error[p]);
      } else {
        problem->SetParameterBlockConstant(&pan_error[p]);
      }
    }
    // The gauge: planar robot poses leave M free to slide and turn on the floor, so the origin
    // marker's floor position and rotation are held (they define M). Its height is not a gauge
    // freedom: the robots stand on the floor, and the first sighting's height (from one noisy
    // pose) would otherwise bend every later view of the origin.
    problem->SetManifold(marker[0].data(), new ceres::SubsetManifold(6, {0, 1, 2, 3, 4}));
    ceres::Solve(solver, problem.get(), &solved);
    iterations += solved.num_successful_steps + solved.num_unsuccessful_steps;
    if (round == options.outlier_rounds) break;
    // A view the solution explains this badly is a wrong association (a marker taken for
    // another of its ID) or a bad detection: the robust loss only tempers its pull on the map.
    std::vector<View> kept;
    for (const View& v : views) {
      if (ReprojectionRms({v}, camera, points, camera_from_marker) <= options.outlier_px) {
        kept.push_back(v);
      }
    }
    if (kept.size() == views.size()) break;
    outliers += static_cast<int>(views.size() - kept.size());
    views = LinkedViews(kept, n_nodes, stop_of_photo, n_stops, &linked);
    if (views.empty()) return Unanchored(map, dropped, outliers);
  }

  OptimisedMap result = StartResult(map, "joint", views);
  OptimisationSummary& summary = result.summary;
  summary.dropped_ambiguous = dropped;
  summary.dropped_outliers = outliers;
  summary.rms_initial_px = rms_initial_px;
  summary.iterations = iterations;
  summary.converged = solved.termination_type == ceres::CONVERGENCE;
  summary.termination = solved.message;
  summary.rms_final_px = ReprojectionRms(views, camera, points, camera_from_marker);
  summary.rms_final_map_px = summary.rms_final_px;

  std::vector<int> placed;
  for (int n = 0; n < n_nodes; ++n) {
    if (linked[n]) {
      placed.push_back(n);
      result.markers.push_back({map.Nodes()[n].key, map.Nodes()[n].id,
                                FromPoseBlock(marker[n].data()), Eigen::Vector2d::Zero()});
    } else {
      result.unplaced_keys.push_back(map.Nodes()[n].key);
    }
  }
  std::vector<bool> stop_used(n_stops, false);
  for (const View& v : views) stop_used[stop_of_photo[v.photo]] = true;
  for (int p = 0; p < n_photos; ++p) {
    if (!stop_used[stop_of_photo[p]]) continue;
    const std::array<double, 3>& r = robot[stop_of_photo[p]];
    result.robot[p] = {r[0], r[1], geometry::WrapAngle(r[2])};
  }
  if (options.compute_uncertainty) {
    MarkerSigmas(*problem, solved, marker, placed, result.markers);
  }
  FinishSigmas(summary, result.markers);
  summary.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace otslam::optimise
