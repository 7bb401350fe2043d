// The Pi camera's path on a machine without one: the libcamera module loads, libcamera starts,
// and opening fails as unavailable with the reason, never a crash. On a Pi with its camera
// enabled the camera opens instead and the test says so.
#include <gtest/gtest.h>

#include "hal/pi/cameras.h"

namespace otslam::pi {
namespace {

TEST(LibcameraCamera, OpensOrSaysWhyNotThroughItsModule) {
  const MonotonicClock clock;
  auto camera = OpenLibcameraCamera(CameraConfig{}, clock);
  if (camera.ok()) GTEST_SKIP() << "a camera is attached: this test is for machines without one";
  EXPECT_EQ(camera.status().code(), hal::StatusCode::kUnavailable);
  EXPECT_EQ(camera.status().message().rfind("libcamera: ", 0), 0u) << camera.status().message();
}

}  // namespace
}  // namespace otslam::pi
