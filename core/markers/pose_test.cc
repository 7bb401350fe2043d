#include "core/markers/pose.h"

#include <gtest/gtest.h>

#include <random>

namespace otslam::markers {
namespace {

Eigen::Isometry3d MakePose(const Eigen::Vector3d& rotation_vector, const Eigen::Vector3d& t) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  if (rotation_vector.norm() > 0.0) {
    pose.linear() =
        Eigen::AngleAxisd(rotation_vector.norm(), rotation_vector.normalized()).toRotationMatrix();
  }
  pose.translation() = t;
  return pose;
}

PlanarCorrespondences Project(int id, double side_m, const Eigen::Isometry3d& pose,
                              const camera::CameraModel& camera) {
  PlanarCorrespondences points;
  for (const auto& p : MarkerFramePoints(id, side_m)) {
    points.marker.push_back(p);
    points.pixels.push_back(camera.Project(pose * p));
  }
  return points;
}

TEST(Pose, HomographyMapsPlaneToImage) {
  const Eigen::Isometry3d pose = MakePose({0.3, -0.4, 0.2}, {0.05, -0.02, 0.6});
  std::vector<Eigen::Vector2d> plane, rays;
  for (const auto& p : MarkerFramePoints(2, 0.1)) {
    plane.push_back(p.head<2>());
    rays.push_back((pose * p).hnormalized());
  }
  const auto h = EstimateHomography(plane, rays);
  ASSERT_TRUE(h.has_value());
  for (size_t i = 0; i < plane.size(); ++i) {
    EXPECT_NEAR(((*h) * plane[i].homogeneous()).hnormalized().x(), rays[i].x(), 1e-12);
    EXPECT_NEAR(((*h) * plane[i].homogeneous()).hnormalized().y(), rays[i].y(), 1e-12);
  }
  const Eigen::Isometry3d decomposed = PoseFromHomography(*h);
  EXPECT_TRUE(decomposed.isApprox(pose, 1e-9));
}

TEST(Pose, DegeneratePointsHaveNoHomography) {
  const std::vector<Eigen::Vector2d> line = {{0, 0}, {1, 1}, {2, 2}, {3, 3}, {4, 4}, {5, 5}};
  EXPECT_FALSE(EstimateHomography(line, line).has_value());
  EXPECT_FALSE(EstimateHomography({{0, 0}, {1, 0}, {0, 1}}, {{0, 0}, {1, 0}, {0, 1}}));
}

TEST(Pose, FrontalUprightMarkerIsIdentity) {
  const camera::CameraModel camera = camera::ThesisCamera();
  const auto pose = EstimateMarkerPose(Project(1, 0.1, MakePose({0, 0, 0}, {0, 0, 0.5}), camera),
                                       camera, DefaultPoseOptions());
  ASSERT_TRUE(pose.has_value());
  EXPECT_TRUE(pose->T_camera_marker.linear().isApprox(Eigen::Matrix3d::Identity(), 1e-8));
  EXPECT_NEAR(pose->T_camera_marker.translation().z(), 0.5, 1e-9);
  EXPECT_LT(pose->rms_px, 1e-6);
}

TEST(Pose, ExactPointsThroughDistortionGiveTheTruePose) {
  const camera::CameraModel camera = camera::ThesisCamera();
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (int trial = 0; trial < 100; ++trial) {
    const double z = 0.3 + 1.5 * (unit(rng) + 1.0) / 2.0;
    const Eigen::Vector3d t{0.3 * z * unit(rng), 0.25 * z * unit(rng), z};  // drawn x, y
    const Eigen::Isometry3d truth =
        MakePose({0.9 * unit(rng), 0.9 * unit(rng), M_PI * unit(rng)}, t);
    if ((truth.linear() * Eigen::Vector3d::UnitZ()).dot(t.normalized()) < 0.3) continue;  // edge-on
    const int id = 1 + trial % kNumMarkerIds;
    const auto pose =
        EstimateMarkerPose(Project(id, 0.1, truth, camera), camera, DefaultPoseOptions());
    ASSERT_TRUE(pose.has_value());
    EXPECT_LT((pose->T_camera_marker.translation() - t).norm(), 1e-7) << "trial " << trial;
    EXPECT_LT(
        Eigen::AngleAxisd(pose->T_camera_marker.linear().transpose() * truth.linear()).angle(),
        1e-7)
        << "trial " << trial;
    EXPECT_GT(pose->ambiguity, 0.0);
    EXPECT_LE(pose->ambiguity, 1.0);
  }
}

// Far and nearly frontal, with pixel noise, both planar solutions explain the image; close and
// tilted, only one does. Over many noise draws, because for the far marker the two starts meet in
// one minimum in about one draw in five (then the flipped start's RMS stands in for the second).
TEST(Pose, AmbiguityIsHighForSmallFrontalMarkersAndLowForTiltedNearOnes) {
  const camera::CameraModel camera = camera::ThesisCamera();
  std::mt19937 rng(5);
  std::normal_distribution<double> noise(0.0, 0.3);
  auto noisy = [&](PlanarCorrespondences points) {
    // Braces: x is drawn before y on every compiler (a call's argument order is unspecified).
    for (auto& p : points.pixels) p += Eigen::Vector2d{noise(rng), noise(rng)};
    return points;
  };
  constexpr int kDraws = 40;
  int far_with_alternative = 0;
  for (int draw = 0; draw < kDraws; ++draw) {
    const auto far = EstimateMarkerPose(
        noisy(Project(3, 0.1, MakePose({0.08, 0.05, 0.3}, {0.1, 0.0, 2.5}), camera)), camera,
        DefaultPoseOptions());
    const auto near = EstimateMarkerPose(
        noisy(Project(3, 0.1, MakePose({0.7, 0.3, 0.3}, {0.0, 0.0, 0.4}), camera)), camera,
        DefaultPoseOptions());
    ASSERT_TRUE(far && near);
    EXPECT_GT(far->ambiguity, 0.5) << "draw " << draw;
    EXPECT_GE(far->alternative_rms_px, far->rms_px) << "draw " << draw;
    if (far->alternative) ++far_with_alternative;
    EXPECT_LT(near->ambiguity, 0.2) << "draw " << draw;
    EXPECT_FALSE(near->alternative.has_value()) << "draw " << draw;
  }
  EXPECT_GE(far_with_alternative, kDraws * 3 / 4);
}

TEST(Pose, FlippedPoseMirrorsTheNormalAboutTheLineOfSight) {
  const Eigen::Isometry3d pose = MakePose({0.4, 0.1, 0.0}, {0.2, 0.0, 1.0});
  const Eigen::Isometry3d flipped = FlippedPose(pose);
  const Eigen::Vector3d v = pose.translation().normalized();
  const Eigen::Vector3d n = pose.linear().col(2), n_flipped = flipped.linear().col(2);
  EXPECT_NEAR(n.dot(v), n_flipped.dot(v), 1e-12);
  EXPECT_NEAR(flipped.linear().determinant(), 1.0, 1e-12);
  EXPECT_TRUE(FlippedPose(flipped).isApprox(pose, 1e-12));
}

// The closed-form derivatives through the lens match central differences of the residuals, for
// the thesis lens and a strongly distorting one with tangential terms.
TEST(Pose, ReprojectionJacobianMatchesDifferences) {
  camera::CameraModel strong = camera::ThesisCamera();
  strong.distortion = {-0.3, 0.12, 0.004, -0.003, -0.02};
  for (const camera::CameraModel& camera : {camera::ThesisCamera(), strong}) {
    const Eigen::Isometry3d pose = MakePose({0.5, -0.4, 0.3}, {0.12, -0.08, 0.6});
    PlanarCorrespondences points = Project(2, 0.1, pose, camera);
    for (auto& p : points.pixels) p += Eigen::Vector2d(0.7, -0.4);  // nonzero residuals
    Eigen::VectorXd residuals, plus, minus;
    Eigen::Matrix<double, Eigen::Dynamic, 6> jacobian;
    ASSERT_TRUE(ReprojectionResiduals(points, pose.linear(), pose.translation(), camera, &residuals,
                                      &jacobian));
    constexpr double kStep = 1e-6;
    for (int k = 0; k < 6; ++k) {
      Eigen::Matrix3d r_plus = pose.linear(), r_minus = pose.linear();
      Eigen::Vector3d t_plus = pose.translation(), t_minus = pose.translation();
      if (k < 3) {
        r_plus = Eigen::AngleAxisd(kStep, Eigen::Vector3d::Unit(k)) * r_plus;
        r_minus = Eigen::AngleAxisd(-kStep, Eigen::Vector3d::Unit(k)) * r_minus;
      } else {
        t_plus[k - 3] += kStep;
        t_minus[k - 3] -= kStep;
      }
      ASSERT_TRUE(ReprojectionResiduals(points, r_plus, t_plus, camera, &plus));
      ASSERT_TRUE(ReprojectionResiduals(points, r_minus, t_minus, camera, &minus));
      const Eigen::VectorXd numeric = (plus - minus) / (2 * kStep);
      EXPECT_LT((jacobian.col(k) - numeric).cwiseAbs().maxCoeff(), 1e-4 * numeric.norm())
          << "column " << k;
    }
  }
}

TEST(Pose, OptionsAreChecked) {
  std::string why;
  EXPECT_TRUE(DefaultPoseOptions().IsValid(&why));
  PoseOptions bad;
  bad.keep_alternative_above = 0.0;
  EXPECT_FALSE(bad.IsValid(&why));
  EXPECT_NE(why.find("keep_alternative_above"), std::string::npos);
}

}  // namespace
}  // namespace otslam::markers
