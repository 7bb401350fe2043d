#include "hal/status.h"

#include <gtest/gtest.h>

namespace otslam::hal {
namespace {

TEST(Status, DefaultIsOk) {
  Status status;
  EXPECT_TRUE(status.ok());
  EXPECT_EQ(status.ToString(), "ok");
}

TEST(Status, ErrorNamesCodeAndMessage) {
  Status status(StatusCode::kTimeout, "camera: no frame within 2 s");
  EXPECT_FALSE(status.ok());
  EXPECT_EQ(status.ToString(), "timeout: camera: no frame within 2 s");
}

TEST(Result, HoldsValueOrStatus) {
  Result<int> good = 7;
  ASSERT_TRUE(good.ok());
  EXPECT_EQ(*good, 7);
  Result<int> bad = Status(StatusCode::kDeviceError, "no echo line");
  EXPECT_FALSE(bad.ok());
  EXPECT_EQ(bad.status().code(), StatusCode::kDeviceError);
}

}  // namespace
}  // namespace otslam::hal
