// The overhead rig's geometry on exact poses: whatever the camera's height and tilt, the motion
// read from two detections through the floor reference is the back marker's motion on the
// floor. The whole rig, with photos and the detector, is tested on the simulator
// (sim/overhead_rig_test.cc).
#include "core/motion/overhead_rig.h"

#include <gtest/gtest.h>

#include <numbers>
#include <string>

namespace otslam::motion {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// A flat marker's frame (z into the floor, -y its printed top along `pose.yaw`) at height
// `height_m` over the floor point `pose`: the floor marker (height 0) or the back marker.
Eigen::Isometry3d FlatMarker(const geometry::Pose2& pose, double height_m) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  const Eigen::Vector3d top(std::cos(pose.yaw), std::sin(pose.yaw), 0.0);
  const Eigen::Vector3d z(0, 0, -1);
  const Eigen::Vector3d y = -top;
  T.linear().col(0) = y.cross(z);
  T.linear().col(1) = y;
  T.linear().col(2) = z;
  T.translation() = Eigen::Vector3d(pose.x, pose.y, height_m);
  return T;
}

// A camera 1.3 m up, looking down but tilted 20 degrees and turned: a webcam on a stand.
Eigen::Isometry3d TiltedCamera() {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = (Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(std::numbers::pi - 20 * kDeg, Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  T.translation() = Eigen::Vector3d(0.2, -0.4, 1.3);
  return T;
}

TEST(OverheadRig, MeasuresTheBackMarkerOnTheFloorWhateverTheCameraTilt) {
  const Eigen::Isometry3d T_world_camera = TiltedCamera();
  const Eigen::Isometry3d T_camera_world = T_world_camera.inverse();
  // The floor marker lies somewhere with its top along any heading: only its plane matters.
  const Eigen::Isometry3d T_camera_floor_marker = T_camera_world * FlatMarker({0.5, 0.3, 2.0}, 0);
  const Eigen::Isometry3d T_camera_floor = FlatMarkerFrame(T_camera_floor_marker);

  struct Case {
    MotionKind kind;
    geometry::Pose2 before, after;
  };
  const Case cases[] = {
      {MotionKind::kTurn, {0.1, 0.0, 0.3}, {0.12, 0.05, 0.3 + 150 * kDeg}},
      {MotionKind::kArc, {-0.2, 0.1, -1.0}, {-0.1, 0.2, -1.0 + 100 * kDeg}},
      {MotionKind::kStraight, {-0.25, 0.0, 0.1}, {0.2, 0.04, 0.12}},
  };
  for (const Case& c : cases) {
    // The back marker 12 cm above the floor, on a robot whose pose is the marker's own.
    const MotionMeasure seen =
        MeasureFromDetections(c.kind, T_camera_floor, T_camera_world * FlatMarker(c.before, 0.12),
                              T_camera_world * FlatMarker(c.after, 0.12));
    const MotionMeasure truth =
        MeasureFromPoses(c.kind, c.before, c.after, Eigen::Vector2d::Zero());
    const std::string what = MotionKindName(c.kind);
    EXPECT_NEAR(seen.deg, truth.deg, 1e-9) << what;
    EXPECT_NEAR(seen.cm, truth.cm, 1e-9) << what;
    EXPECT_GT(std::abs(truth.deg) + std::abs(truth.cm), 5.0) << what;
  }
}

TEST(OverheadRig, FloorPoseOfTheBackMarkerIsItsPoseInTheFloorMarkersFrame) {
  const Eigen::Isometry3d T_camera_world = TiltedCamera().inverse();
  const geometry::Pose2 floor_marker{0.5, 0.3, std::numbers::pi / 2};
  const Eigen::Isometry3d T_camera_floor =
      FlatMarkerFrame(T_camera_world * FlatMarker(floor_marker, 0));
  // 20 cm ahead of the floor marker's top and 10 cm to its left, turned 30 degrees left of it.
  const geometry::Pose2 back{0.5 - 0.1, 0.3 + 0.2, std::numbers::pi / 2 + 30 * kDeg};
  const geometry::Pose2 seen =
      FloorPoseOfFlatMarker(T_camera_floor, T_camera_world * FlatMarker(back, 0.1));
  EXPECT_NEAR(seen.x, 0.2, 1e-12);
  EXPECT_NEAR(seen.y, 0.1, 1e-12);
  EXPECT_NEAR(seen.yaw, 30 * kDeg, 1e-12);
}

TEST(OverheadRig, AFlatMarkersFrameHasItsTopForwardAndZUp) {
  const geometry::Pose2 pose{0.3, -0.2, 0.9};
  const Eigen::Isometry3d flat = FlatMarkerFrame(FlatMarker(pose, 0.05));
  EXPECT_TRUE(flat.linear().col(0).isApprox(Eigen::Vector3d(std::cos(0.9), std::sin(0.9), 0)));
  EXPECT_TRUE(flat.linear().col(2).isApprox(Eigen::Vector3d::UnitZ()));
  EXPECT_NEAR(flat.linear().determinant(), 1.0, 1e-12);
  EXPECT_TRUE(flat.translation().isApprox(Eigen::Vector3d(0.3, -0.2, 0.05)));
}

TEST(OverheadRig, FloorMarkerOptionsNameWhatIsWrong) {
  std::string error;
  EXPECT_TRUE(FloorMarkerOptions{}.IsValid(&error)) << error;
  EXPECT_FALSE((FloorMarkerOptions{.id = 7}).IsValid(&error));
  EXPECT_EQ(error, "floor marker ID 7: the printable markers are 1 to 4 (thesis Table 2.1)");
  EXPECT_FALSE((FloorMarkerOptions{.side_m = 0.0}).IsValid(&error));
  EXPECT_FALSE((FloorMarkerOptions{.photos = 0}).IsValid(&error));
}

}  // namespace
}  // namespace otslam::motion
