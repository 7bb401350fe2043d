#include "core/geometry/pose2.h"

#include <gtest/gtest.h>

namespace otslam::geometry {
namespace {

TEST(Pose2, ComposeAndInverse) {
  const Pose2 a{1.0, 2.0, M_PI / 2};
  const Pose2 b{0.5, 0.0, 0.1};
  const Pose2 ab = a * b;  // half a metre forward of a, which faces +y
  EXPECT_NEAR(ab.x, 1.0, 1e-12);
  EXPECT_NEAR(ab.y, 2.5, 1e-12);
  EXPECT_NEAR(ab.yaw, M_PI / 2 + 0.1, 1e-12);
  const Pose2 identity = a * a.Inverse();
  EXPECT_NEAR(identity.x, 0.0, 1e-12);
  EXPECT_NEAR(identity.y, 0.0, 1e-12);
  EXPECT_NEAR(identity.yaw, 0.0, 1e-12);
}

TEST(Pose2, MatchesIsometry3) {
  const Pose2 a{0.3, -0.2, 2.5};
  const Eigen::Vector2d p(0.7, 0.4);
  const Eigen::Vector3d q = a.ToIsometry3() * Eigen::Vector3d(p.x(), p.y(), 0.0);
  EXPECT_NEAR((a * p - q.head<2>()).norm(), 0.0, 1e-12);
  const Pose2 back = Pose2::FromIsometry3(a.ToIsometry3());
  EXPECT_NEAR(back.yaw, 2.5, 1e-12);
}

TEST(WrapAngle, StaysInHalfOpenInterval) {
  EXPECT_NEAR(WrapAngle(3 * M_PI), M_PI, 1e-12);
  EXPECT_NEAR(WrapAngle(-M_PI), M_PI, 1e-12);
  EXPECT_NEAR(WrapAngle(-0.5), -0.5, 1e-12);
}

}  // namespace
}  // namespace otslam::geometry
