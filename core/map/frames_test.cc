#include "core/map/frames.h"

#include <gtest/gtest.h>

namespace otslam::map {
namespace {

TEST(Frames, OriginMarkerAgreesWithLocalisationsAnchor) {
  const CameraMount mount;
  // The robot 0.8 m into the room in front of the origin marker, facing it (yaw pi).
  const geometry::Pose2 robot{0.8 + mount.forward_m, 0.0, M_PI};
  const Eigen::Isometry3d T_map_origin = MapFromOriginMarker(mount.height_m);
  const Eigen::Isometry3d T_camera_marker =
      localise::CameraPose(robot, mount, 0.0).inverse() * T_map_origin;
  // Seen straight on: R = identity, t along the optical axis (docs/conventions.md).
  EXPECT_TRUE(T_camera_marker.linear().isApprox(Eigen::Matrix3d::Identity(), 1e-12));
  EXPECT_TRUE(T_camera_marker.translation().isApprox(Eigen::Vector3d(0, 0, 0.8), 1e-12));
  EXPECT_TRUE(localise::OriginAnchor(T_camera_marker, mount, 0.0).isApprox(T_map_origin, 1e-12));
}

TEST(Frames, RobotFromMarkerInvertsMapFromMarker) {
  CameraMount mount;
  mount.height_m = 0.11;
  mount.forward_m = 0.04;
  const geometry::Pose2 robot{0.3, -0.7, 2.1};
  const double pan = -0.6;
  Eigen::Isometry3d T_map_marker = MapFromOriginMarker(0.15);
  T_map_marker.translation() += Eigen::Vector3d(0.9, 0.4, 0.0);
  const Eigen::Isometry3d T_camera_marker =
      localise::CameraPose(robot, mount, pan).inverse() * T_map_marker;
  EXPECT_TRUE(MapFromMarker(robot, mount, pan, T_camera_marker).isApprox(T_map_marker, 1e-12));
  const geometry::Pose2 back = RobotFromMarker(T_map_marker, mount, pan, T_camera_marker);
  EXPECT_NEAR(back.x, robot.x, 1e-12);
  EXPECT_NEAR(back.y, robot.y, 1e-12);
  EXPECT_NEAR(back.yaw, robot.yaw, 1e-12);
}

TEST(Frames, ThesisPlaneAndFacingYaw) {
  EXPECT_NEAR(MarkerFacingYaw(MapFromOriginMarker(0.1)), 0.0, 1e-12);
  const Eigen::Vector2d xz = ToThesisXZ({0.5, 0.2, 0.1});
  EXPECT_DOUBLE_EQ(xz.x(), 0.2);   // along the origin's wall
  EXPECT_DOUBLE_EQ(xz.y(), -0.5);  // into the room is negative z
  EXPECT_NEAR(ToThesisAngle(0.3), -0.3, 1e-15);
}

}  // namespace
}  // namespace otslam::map
