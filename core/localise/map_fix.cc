#include "core/localise/map_fix.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cassert>
#include <cmath>

namespace otslam::localise {
namespace {

// The heading of a marker's face (its -z axis, out of its surface) in the floor plane of the
// frame its pose is in.
double FacingYaw(const Eigen::Isometry3d& T_frame_marker) {
  const Eigen::Vector3d n = T_frame_marker.linear() * Eigen::Vector3d(0.0, 0.0, -1.0);
  return std::atan2(n.y(), n.x());
}

struct Pairing {
  size_t detection = 0;
  int key = 0;
  Eigen::Vector2d in_base = Eigen::Vector2d::Zero();  // the sighting in the robot's frame
  double facing_base = 0.0;
  Eigen::Vector2d in_map = Eigen::Vector2d::Zero();  // the known marker
  double facing_map = 0.0;
  double position_sd = 0.0;
  double facing_sd = 0.0;
};

struct Fit {
  Eigen::Vector3d x;  // x, y, yaw
  Eigen::Matrix3d covariance;
  std::vector<double> sigmas;  // per pairing: its residual's size in sigmas
};

Eigen::Vector2d Rotate(double yaw, const Eigen::Vector2d& p) { return Eigen::Rotation2Dd(yaw) * p; }

// Gauss-Newton on the planar pose: the prior and every pairing's position and facing.
Fit Solve(const PoseBelief& prior, const std::vector<Pairing>& pairs) {
  const Eigen::Vector3d x0(prior.pose.x, prior.pose.y, prior.pose.yaw);
  Eigen::Vector3d x = x0;
  Eigen::Matrix3d H;
  for (int iteration = 0; iteration < 10; ++iteration) {
    H.setZero();
    Eigen::Vector3d g = Eigen::Vector3d::Zero();
    const auto add = [&](const Eigen::RowVector3d& J, double r) {
      H += J.transpose() * J;
      g += J.transpose() * r;
    };
    add(Eigen::RowVector3d(1, 0, 0) / prior.position_sd_m, (x.x() - x0.x()) / prior.position_sd_m);
    add(Eigen::RowVector3d(0, 1, 0) / prior.position_sd_m, (x.y() - x0.y()) / prior.position_sd_m);
    add(Eigen::RowVector3d(0, 0, 1) / prior.yaw_sd_rad,
        geometry::WrapAngle(x.z() - x0.z()) / prior.yaw_sd_rad);
    for (const Pairing& p : pairs) {
      const Eigen::Vector2d r = (Rotate(x.z(), p.in_base) + x.head<2>() - p.in_map) / p.position_sd;
      const Eigen::Vector2d d_yaw = Rotate(x.z() + M_PI / 2.0, p.in_base) / p.position_sd;
      add(Eigen::RowVector3d(1.0 / p.position_sd, 0, d_yaw.x()), r.x());
      add(Eigen::RowVector3d(0, 1.0 / p.position_sd, d_yaw.y()), r.y());
      add(Eigen::RowVector3d(0, 0, 1.0 / p.facing_sd),
          geometry::WrapAngle(x.z() + p.facing_base - p.facing_map) / p.facing_sd);
    }
    const Eigen::Vector3d step = -H.ldlt().solve(g);
    x += step;
    if (step.head<2>().norm() < 1e-6 && std::abs(step.z()) < 1e-7) break;
  }
  Fit fit;
  fit.x = x;
  fit.covariance = H.inverse();
  for (const Pairing& p : pairs) {
    const Eigen::Vector2d r = (Rotate(x.z(), p.in_base) + x.head<2>() - p.in_map) / p.position_sd;
    const double f = geometry::WrapAngle(x.z() + p.facing_base - p.facing_map) / p.facing_sd;
    fit.sigmas.push_back(std::sqrt(r.squaredNorm() + f * f));
  }
  return fit;
}

}  // namespace

bool MapFixOptions::IsValid(std::string* error) const {
  const auto fail = [&](const char* why) {
    if (error) *error = why;
    return false;
  };
  if (!(position_sd_m > 0.0) || !(position_sd_per_m2 >= 0.0)) {
    return fail("position_sd_m must be positive, position_sd_per_m2 not negative");
  }
  if (!(facing_sd_rad > 0.0) || !(facing_sd_per_m_rad >= 0.0)) {
    return fail("facing_sd_rad must be positive, facing_sd_per_m_rad not negative");
  }
  if (!(gate_sigmas > 0.0) || !(min_gate_m > 0.0) || !(max_gate_m >= min_gate_m)) {
    return fail("the gate must be positive, max_gate_m at least min_gate_m");
  }
  if (!(ambiguous_above > 0.0) || !(ambiguous_facing_sd_rad > 0.0)) {
    return fail("ambiguous_above and ambiguous_facing_sd_rad must be positive");
  }
  if (!(facing_gate_rad > 0.0) || !(max_residual_sigmas > 0.0)) {
    return fail("facing_gate_rad and max_residual_sigmas must be positive");
  }
  return true;
}

std::optional<MapFix> FixAgainstMap(const PoseBelief& prior,
                                    const std::vector<markers::MarkerDetection>& detections,
                                    const CameraMount& mount, double pan_rad,
                                    const std::vector<KnownMarker>& known,
                                    const MapFixOptions& options) {
  assert(options.IsValid(nullptr));
  assert(prior.position_sd_m > 0.0 && prior.yaw_sd_rad > 0.0);
  const Eigen::Isometry3d T_base_camera = BaseFromCamera(mount, pan_rad);
  std::vector<Pairing> pairs;
  for (size_t i = 0; i < detections.size(); ++i) {
    const markers::MarkerDetection& d = detections[i];
    const Eigen::Isometry3d T_base_marker = T_base_camera * d.T_camera_marker;
    Pairing p;
    p.detection = i;
    p.in_base = T_base_marker.translation().head<2>();
    p.facing_base = FacingYaw(T_base_marker);
    const double range = d.T_camera_marker.translation().norm();
    p.position_sd = options.position_sd_m + options.position_sd_per_m2 * range * range;
    p.facing_sd = options.facing_sd_rad + options.facing_sd_per_m_rad * range;
    if (d.ambiguity > options.ambiguous_above) {
      p.facing_sd = std::max(p.facing_sd, options.ambiguous_facing_sd_rad);
    }
    // The robot pose this sighting alone implies with each known marker of its ID, against the
    // prior's. Gating on the robot's position, not the marker's, keeps a far marker in play
    // after a turn that went wrong (evasions err by up to 20 degrees: 1 m at 3 m range) when
    // its facing is read well; an ambiguous one leans on the prior's heading instead.
    const double w_facing = 1.0 / (p.facing_sd * p.facing_sd);
    const double w_prior = 1.0 / (prior.yaw_sd_rad * prior.yaw_sd_rad);
    const double yaw_sd = 1.0 / std::sqrt(w_facing + w_prior);
    const double gate = std::clamp(options.gate_sigmas * (prior.position_sd_m + range * yaw_sd),
                                   options.min_gate_m, options.max_gate_m);
    double best = gate;
    for (const KnownMarker& k : known) {
      if (k.id != d.id) continue;
      const Eigen::Vector2d m = k.T_map_marker.translation().head<2>();
      const double facing = FacingYaw(k.T_map_marker);
      const double facing_says = geometry::WrapAngle(facing - p.facing_base - prior.pose.yaw);
      if (std::abs(facing_says) > options.facing_gate_rad) continue;
      const double yaw = prior.pose.yaw + facing_says * w_facing / (w_facing + w_prior);
      const double distance =
          (m - Rotate(yaw, p.in_base) - Eigen::Vector2d(prior.pose.x, prior.pose.y)).norm();
      if (distance >= best) continue;
      best = distance;
      p.key = k.key;
      p.in_map = m;
      p.facing_map = facing;
    }
    if (best >= gate) continue;
    // One detection per known marker: the nearer sighting keeps it.
    const auto same =
        std::find_if(pairs.begin(), pairs.end(), [&](const Pairing& q) { return q.key == p.key; });
    if (same == pairs.end()) {
      pairs.push_back(p);
    } else if (p.in_base.norm() < same->in_base.norm()) {
      *same = p;
    }
  }
  while (!pairs.empty()) {
    const Fit fit = Solve(prior, pairs);
    const auto worst = std::max_element(fit.sigmas.begin(), fit.sigmas.end());
    if (*worst > options.max_residual_sigmas) {
      pairs.erase(pairs.begin() + (worst - fit.sigmas.begin()));
      continue;
    }
    MapFix result;
    result.belief.pose = {fit.x.x(), fit.x.y(), geometry::WrapAngle(fit.x.z())};
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> position(
        fit.covariance.topLeftCorner<2, 2>());
    result.belief.position_sd_m = std::sqrt(std::max(0.0, position.eigenvalues().maxCoeff()));
    result.belief.yaw_sd_rad = std::sqrt(std::max(0.0, fit.covariance(2, 2)));
    for (const Pairing& p : pairs) result.matches.push_back({p.detection, p.key});
    return result;
  }
  return std::nullopt;
}

}  // namespace otslam::localise
