// Synthetic scenes: markers and robot poses placed in a map frame, the relative poses a perfect
// detector would report computed from them, and the localisation algebra asked to undo that.
#include "core/localise/localise.h"

#include <gtest/gtest.h>

#include "core/localise/wall_marker_for_tests.h"

namespace otslam::localise {
namespace {

constexpr double kDeg = M_PI / 180.0;

Eigen::Isometry3d Seen(const Eigen::Isometry3d& T_map_camera, const Eigen::Isometry3d& marker) {
  return T_map_camera.inverse() * marker;
}

void ExpectNear(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b, double tol = 1e-9) {
  EXPECT_LT((a.matrix() - b.matrix()).cwiseAbs().maxCoeff(), tol) << a.matrix() << "\n\n"
                                                                  << b.matrix();
}

void ExpectNear(const geometry::Pose2& a, const geometry::Pose2& b, double tol = 1e-9) {
  EXPECT_NEAR(a.x, b.x, tol);
  EXPECT_NEAR(a.y, b.y, tol);
  EXPECT_NEAR(geometry::WrapAngle(a.yaw - b.yaw), 0.0, tol);
}

CameraMount TestMount() {
  CameraMount mount;
  mount.forward_m = 0.09;
  mount.left_m = 0.01;
  mount.height_m = 0.13;
  mount.pan_axis_forward_m = 0.07;
  mount.tilt_rad = 3.0 * kDeg;
  return mount;
}

TEST(Localise, CameraLooksAlongThePannedForwardAxis) {
  CameraMount mount = TestMount();
  mount.tilt_rad = 0.0;
  const Eigen::Isometry3d ahead = BaseFromCamera(mount, 0.0);
  EXPECT_TRUE(ahead.linear().col(2).isApprox(Eigen::Vector3d::UnitX()));
  EXPECT_TRUE(ahead.linear().col(1).isApprox(-Eigen::Vector3d::UnitZ()));
  EXPECT_TRUE(ahead.translation().isApprox(Eigen::Vector3d(0.09, 0.01, 0.13)));
  const Eigen::Isometry3d left = BaseFromCamera(mount, M_PI / 2.0);
  EXPECT_TRUE(left.linear().col(2).isApprox(Eigen::Vector3d::UnitY()));
  EXPECT_TRUE(left.translation().isApprox(Eigen::Vector3d(0.07, 0.03, 0.13)));
  mount.tilt_rad = 10.0 * kDeg;
  EXPECT_GT(BaseFromCamera(mount, 0.0).linear().col(2).z(), 0.1);  // looks up
}

TEST(Localise, OriginAnchorFollowsTheConventions) {
  const CameraMount mount = TestMount();
  const Eigen::Isometry3d origin = WallMarker(0.0, 0.0, 0.16, 0.0);
  // The conventions' map frame: x_M = -z_K, y_M = x_K, z_M = -y_K.
  EXPECT_TRUE(origin.linear().col(2).isApprox(-Eigen::Vector3d::UnitX()));
  EXPECT_TRUE(origin.linear().col(0).isApprox(Eigen::Vector3d::UnitY()));
  const geometry::Pose2 robot{0.55, -0.08, M_PI - 12.0 * kDeg};
  const double pan = 10.0 * kDeg;
  const Eigen::Isometry3d camera = CameraPose(robot, mount, pan);
  const Eigen::Isometry3d seen = Seen(camera, origin);
  EXPECT_GT(seen.translation().z(), 0.0);

  const Eigen::Isometry3d anchor = OriginAnchor(seen, mount, pan);
  ExpectNear(anchor, origin);
  ExpectNear(CameraFromOrigin(anchor, seen), camera);
  ExpectNear(BasePose(CameraFromOrigin(anchor, seen), mount, pan), robot);
}

TEST(Localise, ChainingCarriesThePoseThroughASharedMarker) {
  const CameraMount mount = TestMount();
  const Eigen::Isometry3d marker = WallMarker(0.4, 1.2, 0.14, -M_PI / 2.0);
  const geometry::Pose2 before{0.3, 0.5, 80.0 * kDeg};
  const geometry::Pose2 after{0.42, 0.71, 95.0 * kDeg};
  const Eigen::Isometry3d camera_before = CameraPose(before, mount, 0.0);
  const Eigen::Isometry3d camera_after = CameraPose(after, mount, -20.0 * kDeg);
  const Eigen::Isometry3d chained =
      ChainThroughMarker(camera_before, Seen(camera_before, marker), Seen(camera_after, marker));
  ExpectNear(chained, camera_after);
  ExpectNear(BasePose(chained, mount, -20.0 * kDeg), after);
}

TEST(Localise, ThesisGIsTheThesisMatrixInOurFrame) {
  // The thesis's G (camera looking down -z, centimetres) with its rounded 0.99 taken as 1.
  Eigen::Matrix4d thesis;
  thesis << 0, 0, -1, -7.071,  //
      0, 1, 0, 0,              //
      1, 0, 0, 17.071,         //
      0, 0, 0, 1;
  // Its camera frame to ours flips y and z; centimetres to metres.
  Eigen::Matrix4d flip = Eigen::Matrix4d::Identity();
  flip(1, 1) = flip(2, 2) = -1;
  Eigen::Matrix4d ours = flip * thesis * flip;
  ours.block<3, 1>(0, 3) /= 100.0;
  EXPECT_LT((ThesisEvasionG().matrix() - ours).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(Localise, EvasionPredictionTurnsLeftAndMovesForwardAndLeft) {
  CameraMount mount = TestMount();
  mount.tilt_rad = 0.0;
  const geometry::Pose2 robot{1.0, 0.3, 30.0 * kDeg};
  const Eigen::Isometry3d camera = CameraPose(robot, mount, 0.0);
  const Eigen::Isometry3d predicted = PredictAfterEvasion(camera, ThesisEvasionG());
  // In the camera's floor frame before the turn: 7.071 cm forward, 17.071 cm left, +90 degrees.
  const geometry::Pose2 camera_floor =
      geometry::Pose2::FromIsometry3(camera * BaseFromCamera(mount, 0.0).inverse() *
                                     Eigen::Translation3d(mount.forward_m, mount.left_m, 0.0));
  const geometry::Pose2 moved =
      camera_floor.Inverse() *
      geometry::Pose2::FromIsometry3(predicted * BaseFromCamera(mount, 0.0).inverse() *
                                     Eigen::Translation3d(mount.forward_m, mount.left_m, 0.0));
  EXPECT_NEAR(moved.x, 0.07071, 1e-9);
  EXPECT_NEAR(moved.y, 0.17071, 1e-9);
  EXPECT_NEAR(moved.yaw, M_PI / 2.0, 1e-9);
  EXPECT_NEAR(predicted.translation().z(), camera.translation().z(), 1e-12);
}

TEST(Localise, FacingErrorSaysWhichWayToTurn) {
  CameraMount mount = TestMount();
  mount.tilt_rad = 0.0;
  const Eigen::Isometry3d marker = WallMarker(2.0, 0.6, 0.14, M_PI);  // on the far wall
  const auto error_at = [&](double yaw) {
    return FacingError(Seen(CameraPose({1.4, 0.6, yaw}, mount, 0.0), marker));
  };
  EXPECT_NEAR(error_at(0.0), 0.0, 1e-12);
  // Turned left (counter-clockwise) of square: the robot must turn right, a positive error.
  EXPECT_NEAR(error_at(9.0 * kDeg), 9.0 * kDeg, 1e-9);
  EXPECT_NEAR(error_at(-4.0 * kDeg), -4.0 * kDeg, 1e-9);
  EXPECT_NEAR(FloorDistance(Seen(CameraPose({1.4, 0.6, 0.0}, mount, 0.0), marker)),
              std::hypot(0.51, 0.01), 1e-9);
}

markers::MarkerDetection Detection(int id, double facing_rad, double distance) {
  markers::MarkerDetection d;
  d.id = id;
  d.T_camera_marker.linear() =
      Eigen::AngleAxisd(facing_rad, Eigen::Vector3d::UnitY()).toRotationMatrix();
  d.T_camera_marker.translation() = Eigen::Vector3d(0.05, 0.02, distance);
  return d;
}

TEST(Localise, ReferenceIsTheSquarestWallMarkerThenTheNearest) {
  ReferenceOptions options;
  EXPECT_FALSE(SelectReference({}, options).has_value());
  EXPECT_FALSE(SelectReference({Detection(2, 0.0, 0.5)}, options).has_value());
  // An obstacle marker facing squarely does not count; the squarest wall marker wins.
  EXPECT_EQ(SelectReference({Detection(2, 0.0, 0.5), Detection(1, 20 * kDeg, 0.5),
                             Detection(1, -7 * kDeg, 0.9)},
                            options),
            2u);
  // Within the tie tolerance the nearer one wins.
  EXPECT_EQ(SelectReference({Detection(1, 5 * kDeg, 0.9), Detection(1, -6 * kDeg, 0.6)}, options),
            1u);
}

}  // namespace
}  // namespace otslam::localise
