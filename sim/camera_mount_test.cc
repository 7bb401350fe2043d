#include "sim/camera_mount.h"

#include <gtest/gtest.h>

#include <numbers>

namespace otslam::sim {
namespace {

TEST(CameraMount, LevelCameraLooksAlongTheHeading) {
  CameraMountModel mount;
  mount.height_m = 0.13;
  mount.forward_m = 0.06;
  const Eigen::Isometry3d T = CameraPoseInWorld({1.0, 0.5, std::numbers::pi / 2}, 0.0, mount);
  // Heading +y: the camera sits ahead of the base along +y and looks along +y, x_C to the east.
  EXPECT_TRUE(
      T.translation().isApprox(Eigen::Vector3d(1.0, 0.5 + mount.forward_m, mount.height_m)));
  EXPECT_TRUE(T.linear().col(2).isApprox(Eigen::Vector3d(0, 1, 0)));
  EXPECT_TRUE(T.linear().col(0).isApprox(Eigen::Vector3d(1, 0, 0)));
  EXPECT_TRUE(T.linear().col(1).isApprox(Eigen::Vector3d(0, 0, -1)));
}

TEST(CameraMount, PanTurnsLeftAndTiltLooksDown) {
  CameraMountModel mount;
  mount.forward_m = 0.0;
  const Eigen::Isometry3d T = CameraPoseInWorld({0, 0, 0}, std::numbers::pi / 2, mount, 0.2);
  const Eigen::Vector3d forward = T.linear().col(2);
  EXPECT_NEAR(forward.y(), std::cos(0.2), 1e-12);   // panned left from +x to +y
  EXPECT_NEAR(forward.z(), -std::sin(0.2), 1e-12);  // and down
}

}  // namespace
}  // namespace otslam::sim
