// The thesis's optimisation (§3.9): every view refined on its own, then recomposed and averaged.
#include <ceres/ceres.h>

#include <cassert>
#include <chrono>

#include "core/optimise/optimise.h"
#include "core/optimise/views.h"

namespace otslam::optimise {

bool ThesisOptions::IsValid(std::string* error) const {
  if (max_iterations_per_view < 1 || !(function_tolerance > 0.0)) {
    if (error) *error = "thesis optimisation: iterations and tolerance must be positive";
    return false;
  }
  return true;
}

namespace {

// The mean of rotations close to each other: the normalised sum of sign-aligned quaternions.
Eigen::Matrix3d MeanRotation(const std::vector<Eigen::Isometry3d>& poses) {
  const Eigen::Quaterniond first(poses.front().linear());
  Eigen::Vector4d sum = Eigen::Vector4d::Zero();
  for (const Eigen::Isometry3d& p : poses) {
    Eigen::Quaterniond q(p.linear());
    if (q.coeffs().dot(first.coeffs()) < 0.0) q.coeffs() = -q.coeffs();
    sum += q.coeffs();
  }
  return Eigen::Quaterniond(sum.normalized()).toRotationMatrix();
}

}  // namespace

OptimisedMap OptimiseThesis(const map::MarkerMap& map, const camera::CameraModel& camera,
                            const ThesisOptions& options) {
  assert(options.IsValid(nullptr));
  const auto start = std::chrono::steady_clock::now();
  const std::vector<View> views = CollectViews(map, 1.0, nullptr);
  OptimisedMap result = StartResult(map, "thesis", views);
  if (views.empty()) return result;

  const map::MapOptions& mo = map.options();
  const std::vector<MarkerPoints> points = NodePoints(map);
  auto map_from_camera = [&](const View& v) {
    const map::PhotoRecord& p = map.Photos()[v.photo];
    return localise::CameraPose(p.robot, mo.mount, p.pan_rad);
  };
  OptimisationSummary& summary = result.summary;
  summary.rms_initial_px = ReprojectionRms(views, camera, points, [&](const View& v) {
    return map_from_camera(v).inverse() * map.Nodes()[v.node].T_map_marker;
  });

  ceres::Solver::Options solver;
  solver.linear_solver_type = ceres::DENSE_QR;
  solver.max_num_iterations = options.max_iterations_per_view;
  solver.function_tolerance = options.function_tolerance;
  solver.num_threads = 1;
  solver.logging_type = ceres::SILENT;

  std::vector<Eigen::Isometry3d> refined(views.size());
  std::vector<std::vector<Eigen::Isometry3d>> recomposed(map.Nodes().size());
  summary.converged = true;
  for (size_t i = 0; i < views.size(); ++i) {
    const View& v = views[i];
    // Start from what the map predicts for this view (the thesis's initial M_i^w).
    std::array<double, 6> block =
        ToPoseBlock(map_from_camera(v).inverse() * map.Nodes()[v.node].T_map_marker);
    ceres::Problem problem;
    problem.AddResidualBlock(
        new ceres::AutoDiffCostFunction<RelativeReprojection, 2 * markers::kPointsPerMarker, 6>(
            new RelativeReprojection{camera, points[v.node], v.observation->points}),
        nullptr, block.data());
    ceres::Solver::Summary s;
    ceres::Solve(solver, &problem, &s);
    summary.iterations += s.num_successful_steps + s.num_unsuccessful_steps;
    if (s.termination_type != ceres::CONVERGENCE) {
      summary.converged = false;
      summary.termination = "view of node " + std::to_string(map.Nodes()[v.node].key) +
                            " in photo " + std::to_string(v.observation->photo) + ": " + s.message;
    }
    refined[i] = FromPoseBlock(block.data());
    recomposed[v.node].push_back(map_from_camera(v) * refined[i]);  // eq. 3.16
  }
  if (summary.converged) summary.termination = "every view converged";
  summary.rms_final_px = ReprojectionRms(views, camera, points,
                                         [&](const View& v) { return refined[&v - views.data()]; });

  std::vector<Eigen::Isometry3d> node_pose(map.Nodes().size());
  for (size_t n = 0; n < map.Nodes().size(); ++n) {
    const map::MarkerNode& node = map.Nodes()[n];
    OptimisedMarker m{node.key, node.id, node.T_map_marker, Eigen::Vector2d::Zero()};
    const auto& poses = recomposed[n];
    if (n > 0 && !poses.empty()) {
      Eigen::Vector3d mean = Eigen::Vector3d::Zero();
      for (const auto& p : poses) mean += p.translation() / static_cast<double>(poses.size());
      m.T_map_marker.linear() = MeanRotation(poses);
      m.T_map_marker.translation() = mean;
      if (poses.size() > 1) {
        Eigen::Vector2d var = Eigen::Vector2d::Zero();
        for (const auto& p : poses) {
          var += (p.translation() - mean).head<2>().cwiseAbs2() / (poses.size() - 1.0);
        }
        m.sigma_xy_m = var.cwiseSqrt();
      }
    }
    node_pose[n] = m.T_map_marker;
    result.markers.push_back(m);
  }
  summary.rms_final_map_px = ReprojectionRms(views, camera, points, [&](const View& v) {
    return map_from_camera(v).inverse() * node_pose[v.node];
  });
  FinishSigmas(summary, result.markers);
  summary.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace otslam::optimise
