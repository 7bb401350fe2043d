#include "core/io/image_file.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

namespace otslam::io {
namespace {

namespace fs = std::filesystem;

fs::path TempDir() {
  const fs::path dir =
      fs::temp_directory_path() /
      ("otslam_image_file_" + std::to_string(getpid()) + "_" +
       std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

TEST(ImageFile, WritesAndReadsThroughOpenCvsCodecs) {
  const fs::path dir = TempDir();
  cv::Mat image(30, 40, CV_8UC3);
  cv::randu(image, 0, 256);
  ASSERT_TRUE(WriteImage(dir / "a.png", image));
  const cv::Mat back = ReadImage(dir / "a.png", cv::IMREAD_UNCHANGED);
  ASSERT_EQ(back.size(), image.size());
  EXPECT_EQ(cv::norm(back, image, cv::NORM_INF), 0.0);
  // Other formats too: a JPEG read grey.
  ASSERT_TRUE(WriteImage(dir / "a.jpg", image));
  const cv::Mat grey = ReadImage(dir / "a.jpg", cv::IMREAD_GRAYSCALE);
  EXPECT_EQ(grey.type(), CV_8UC1);
  EXPECT_EQ(grey.size(), image.size());
  fs::remove_all(dir);
}

TEST(ImageFile, AMissingFileOrAnUnknownFormatIsNoImage) {
  const fs::path dir = TempDir();
  EXPECT_TRUE(ReadImage(dir / "missing.png", cv::IMREAD_GRAYSCALE).empty());
  EXPECT_FALSE(WriteImage(dir / "a.unknown-format", cv::Mat(4, 4, CV_8UC1, cv::Scalar(1))));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace otslam::io
