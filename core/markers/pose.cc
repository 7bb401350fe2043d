#include "core/markers/pose.h"

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <limits>

namespace otslam::markers {
namespace {

// The similarity taking points to mean 0 and standard deviation 1 in x and y.
std::optional<Eigen::Matrix3d> NormalisingTransform(const std::vector<Eigen::Vector2d>& points) {
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (const auto& p : points) mean += p;
  mean /= static_cast<double>(points.size());
  Eigen::Vector2d var = Eigen::Vector2d::Zero();
  for (const auto& p : points) var += (p - mean).cwiseAbs2();
  const Eigen::Vector2d sd = (var / static_cast<double>(points.size())).cwiseSqrt();
  if (!(sd.x() > 0.0) || !(sd.y() > 0.0)) return std::nullopt;
  Eigen::Matrix3d t = Eigen::Matrix3d::Identity();
  t(0, 0) = 1.0 / sd.x();
  t(1, 1) = 1.0 / sd.y();
  t(0, 2) = -mean.x() / sd.x();
  t(1, 2) = -mean.y() / sd.y();
  return t;
}

Eigen::Matrix3d NearestRotation(const Eigen::Matrix3d& m) {
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(m, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d d = Eigen::Matrix3d::Identity();
  d(2, 2) = (svd.matrixU() * svd.matrixV().transpose()).determinant() < 0.0 ? -1.0 : 1.0;
  return svd.matrixU() * d * svd.matrixV().transpose();
}

double RotationAngle(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  return Eigen::AngleAxisd(a.transpose() * b).angle();
}

}  // namespace

std::optional<Eigen::Matrix3d> EstimateHomography(const std::vector<Eigen::Vector2d>& plane,
                                                  const std::vector<Eigen::Vector2d>& image) {
  assert(plane.size() == image.size());
  if (plane.size() < 4) return std::nullopt;
  const auto tp = NormalisingTransform(plane);
  const auto ti = NormalisingTransform(image);
  if (!tp || !ti) return std::nullopt;
  // With both point sets normalised, their centroids correspond and h33 is far from 0, so h33 = 1
  // leaves an 8x8 linear least-squares problem: exact for four points, the algebraic fit for
  // more (the pose refines it by reprojection anyway). Cheaper than the 9x9 null space.
  Eigen::Matrix<double, 8, 8> ata = Eigen::Matrix<double, 8, 8>::Zero();
  Eigen::Matrix<double, 8, 1> atb = Eigen::Matrix<double, 8, 1>::Zero();
  for (size_t k = 0; k < plane.size(); ++k) {
    const Eigen::Vector3d x = *tp * plane[k].homogeneous();
    const Eigen::Vector3d u = *ti * image[k].homogeneous();
    Eigen::Matrix<double, 8, 1> row1, row2;
    row1 << x.x(), x.y(), 1.0, 0.0, 0.0, 0.0, -u.x() * x.x(), -u.x() * x.y();
    row2 << 0.0, 0.0, 0.0, x.x(), x.y(), 1.0, -u.y() * x.x(), -u.y() * x.y();
    ata.selfadjointView<Eigen::Lower>().rankUpdate(row1);
    ata.selfadjointView<Eigen::Lower>().rankUpdate(row2);
    atb += u.x() * row1 + u.y() * row2;
  }
  const Eigen::LDLT<Eigen::Matrix<double, 8, 8>, Eigen::Lower> ldlt(ata);
  // Degenerate (collinear points, fewer than four distinct): a pivot vanishes.
  const Eigen::Matrix<double, 8, 1> pivots = ldlt.vectorD().cwiseAbs();
  if (ldlt.info() != Eigen::Success || !(pivots.minCoeff() > 1e-10 * pivots.maxCoeff())) {
    return std::nullopt;
  }
  const Eigen::Matrix<double, 8, 1> h = ldlt.solve(atb);
  Eigen::Matrix3d hn;
  hn << h(0), h(1), h(2), h(3), h(4), h(5), h(6), h(7), 1.0;
  Eigen::Matrix3d out = ti->inverse() * hn * *tp;
  return out / out.norm();
}

Eigen::Isometry3d PoseFromHomography(const Eigen::Matrix3d& h) {
  double scale = 2.0 / (h.col(0).norm() + h.col(1).norm());
  if (h(2, 2) * scale < 0.0) scale = -scale;  // the marker centre lies in front (t_z > 0)
  const Eigen::Vector3d r1 = scale * h.col(0), r2 = scale * h.col(1);
  Eigen::Matrix3d r;
  r << r1, r2, r1.cross(r2);
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = NearestRotation(r);
  pose.translation() = scale * h.col(2);
  return pose;
}

Eigen::Isometry3d FlippedPose(const Eigen::Isometry3d& pose) {
  const Eigen::Vector3d v = pose.translation().normalized();
  const Eigen::Matrix3d mirror = Eigen::Matrix3d::Identity() - 2.0 * v * v.transpose();
  Eigen::Isometry3d flipped = pose;
  flipped.linear() = mirror * pose.linear() * Eigen::Vector3d(1.0, 1.0, -1.0).asDiagonal();
  return flipped;
}

bool PoseOptions::IsValid(std::string* error) const {
  auto fail = [&](const char* why) {
    if (error) *error = why;
    return false;
  };
  if (max_iterations < 1) return fail("max_iterations must be at least 1");
  if (!(keep_alternative_above > 0.0 && keep_alternative_above <= 1.0)) {
    return fail("keep_alternative_above must be in (0, 1]");
  }
  if (!(same_solution_angle > 0.0)) return fail("same_solution_angle must be positive");
  return true;
}

PoseOptions DefaultPoseOptions() { return PoseOptions{}; }

bool ReprojectionResiduals(const PlanarCorrespondences& points, const Eigen::Matrix3d& R,
                           const Eigen::Vector3d& t, const camera::CameraModel& camera,
                           Eigen::VectorXd* residuals,
                           Eigen::Matrix<double, Eigen::Dynamic, 6>* jacobian) {
  const int n = static_cast<int>(points.marker.size());
  residuals->resize(2 * n);
  if (jacobian) jacobian->resize(2 * n, 6);
  const std::array<double, 5>& d = camera.distortion;  // k1 k2 p1 p2 k3
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d q = R * points.marker[i];
    const Eigen::Vector3d p = q + t;
    if (!(p.z() > 1e-9)) return false;
    residuals->segment<2>(2 * i) = camera.Project(p) - points.pixels[i];
    if (!jacobian) continue;
    // Pixel <- distorted <- normalised <- camera point <- (w, dt).
    const double iz = 1.0 / p.z(), x = p.x() * iz, y = p.y() * iz;
    const double r2 = x * x + y * y;
    const double radial = 1.0 + d[0] * r2 + d[1] * r2 * r2 + d[4] * r2 * r2 * r2;
    const double radial_r2 = d[0] + 2.0 * d[1] * r2 + 3.0 * d[4] * r2 * r2;
    Eigen::Matrix2d distorted;  // d(xd, yd) / d(x, y)
    distorted(0, 0) = radial + 2.0 * x * x * radial_r2 + 2.0 * d[2] * y + 6.0 * d[3] * x;
    distorted(0, 1) = 2.0 * x * y * radial_r2 + 2.0 * d[2] * x + 2.0 * d[3] * y;
    distorted(1, 0) = 2.0 * x * y * radial_r2 + 2.0 * d[2] * x + 2.0 * d[3] * y;
    distorted(1, 1) = radial + 2.0 * y * y * radial_r2 + 6.0 * d[2] * y + 2.0 * d[3] * x;
    distorted.row(0) *= camera.fx;
    distorted.row(1) *= camera.fy;
    Eigen::Matrix<double, 2, 3> normalised;  // d(x, y) / d(camera point)
    normalised << iz, 0.0, -x * iz, 0.0, iz, -y * iz;
    const Eigen::Matrix<double, 2, 3> to_point = distorted * normalised;
    Eigen::Matrix3d turn;  // d(exp(w) q) / dw at w = 0: -[q]x
    turn << 0.0, q.z(), -q.y(), -q.z(), 0.0, q.x(), q.y(), -q.x(), 0.0;
    jacobian->block<2, 3>(2 * i, 0) = to_point * turn;
    jacobian->block<2, 3>(2 * i, 3) = to_point;
  }
  return true;
}

double ReprojectionRms(const PlanarCorrespondences& points,
                       const Eigen::Isometry3d& T_camera_marker,
                       const camera::CameraModel& camera) {
  Eigen::VectorXd r;
  if (!ReprojectionResiduals(points, T_camera_marker.linear(), T_camera_marker.translation(),
                             camera, &r)) {
    return std::numeric_limits<double>::infinity();
  }
  return std::sqrt(r.squaredNorm() / static_cast<double>(points.marker.size()));
}

Eigen::Isometry3d RefinePose(const PlanarCorrespondences& points, const Eigen::Isometry3d& initial,
                             const camera::CameraModel& camera, int max_iterations) {
  Eigen::Matrix3d r = initial.linear();
  Eigen::Vector3d t = initial.translation();
  Eigen::VectorXd residual, candidate;
  // Left perturbation: R <- exp(w) R, t <- t + dt, differentiated in closed form (forward
  // differences cost six more projections of every point per iteration).
  Eigen::Matrix<double, Eigen::Dynamic, 6> jacobian, candidate_jacobian;
  if (!ReprojectionResiduals(points, r, t, camera, &residual, &jacobian)) return initial;
  double cost = residual.squaredNorm();
  double lambda = 1e-3;
  for (int iteration = 0; iteration < max_iterations; ++iteration) {
    const Eigen::Matrix<double, 6, 6> jtj = jacobian.transpose().lazyProduct(jacobian);
    const Eigen::Matrix<double, 6, 1> jtr = jacobian.transpose().lazyProduct(residual);
    bool improved = false;
    while (lambda < 1e10) {
      Eigen::Matrix<double, 6, 6> damped = jtj;
      damped.diagonal() *= 1.0 + lambda;
      const Eigen::Matrix<double, 6, 1> delta = -damped.ldlt().solve(jtr);
      const Eigen::Vector3d w = delta.head<3>();
      const Eigen::Matrix3d r_new =
          (w.norm() > 0.0 ? Eigen::AngleAxisd(w.norm(), w.normalized()).toRotationMatrix()
                          : Eigen::Matrix3d::Identity()) *
          r;
      const Eigen::Vector3d t_new = t + delta.tail<3>();
      if (ReprojectionResiduals(points, r_new, t_new, camera, &candidate, &candidate_jacobian) &&
          candidate.squaredNorm() < cost) {
        const double gain = cost - candidate.squaredNorm();
        r = r_new;
        t = t_new;
        residual.swap(candidate);
        jacobian.swap(candidate_jacobian);
        cost = residual.squaredNorm();
        lambda = std::max(lambda * 0.1, 1e-9);
        // A step that gains less than 1e-8 of the cost moves the pose by far less than the
        // points' noise can tell: converged.
        improved = gain > 1e-8 * std::max(cost, 1e-12);
        break;
      }
      lambda *= 10.0;
    }
    if (!improved) break;
  }
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  out.linear() = NearestRotation(r);
  out.translation() = t;
  return out;
}

std::optional<MarkerPose> EstimateMarkerPose(const PlanarCorrespondences& points,
                                             const camera::CameraModel& camera,
                                             const PoseOptions& options) {
  assert(points.marker.size() == points.pixels.size());
  std::vector<Eigen::Vector2d> plane, rays;
  for (size_t i = 0; i < points.marker.size(); ++i) {
    plane.push_back(points.marker[i].head<2>());
    rays.push_back(camera.Undistort(points.pixels[i]));
  }
  const std::optional<Eigen::Matrix3d> h = EstimateHomography(plane, rays);
  if (!h) return std::nullopt;
  const Eigen::Isometry3d direct = PoseFromHomography(*h);
  Eigen::Isometry3d a = RefinePose(points, direct, camera, options.max_iterations);
  Eigen::Isometry3d b = RefinePose(points, FlippedPose(direct), camera, options.max_iterations);
  double rms_a = ReprojectionRms(points, a, camera);
  double rms_b = ReprojectionRms(points, b, camera);
  if (rms_b < rms_a) {
    std::swap(a, b);
    std::swap(rms_a, rms_b);
  }
  MarkerPose out;
  out.T_camera_marker = a;
  out.rms_px = rms_a;
  const bool one_minimum = RotationAngle(a.linear(), b.linear()) < options.same_solution_angle;
  const double second_rms = one_minimum ? ReprojectionRms(points, FlippedPose(a), camera) : rms_b;
  // A floor far below any real pixel noise keeps the ratio defined for exact synthetic points.
  constexpr double kFloorPx = 1e-9;
  out.ambiguity = std::min(1.0, std::max(rms_a, kFloorPx) / std::max(second_rms, kFloorPx));
  out.alternative_rms_px = second_rms;
  if (!one_minimum && out.ambiguity >= options.keep_alternative_above) out.alternative = b;
  return out;
}

}  // namespace otslam::markers
