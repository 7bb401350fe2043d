#include "hal/pi/frame_convert.h"

#include <gtest/gtest.h>

#include <opencv2/core.hpp>
#include <vector>

namespace otslam::pi {
namespace {

// A 2x2 frame whose rows are 8 bytes apart (2 bytes of padding), pixels red, green / blue, white.
std::vector<uint8_t> Frame(ByteOrder order) {
  auto px = [order](uint8_t r, uint8_t g, uint8_t b) {
    return order == ByteOrder::kRgb ? std::vector<uint8_t>{r, g, b} : std::vector<uint8_t>{b, g, r};
  };
  std::vector<uint8_t> bytes;
  for (auto p : {px(255, 0, 0), px(0, 255, 0)}) bytes.insert(bytes.end(), p.begin(), p.end());
  bytes.insert(bytes.end(), {77, 77});
  for (auto p : {px(0, 0, 255), px(255, 255, 255)}) bytes.insert(bytes.end(), p.begin(), p.end());
  bytes.insert(bytes.end(), {77, 77});
  return bytes;
}

TEST(ConvertFrame, ColourComesOutBgrWhateverTheByteOrder) {
  for (ByteOrder order : {ByteOrder::kRgb, ByteOrder::kBgr}) {
    const std::vector<uint8_t> bytes = Frame(order);
    const cv::Mat image = ConvertFrame(bytes.data(), 2, 2, 8, order, true);
    ASSERT_EQ(image.type(), CV_8UC3);
    EXPECT_EQ(image.at<cv::Vec3b>(0, 0), cv::Vec3b(0, 0, 255));  // red
    EXPECT_EQ(image.at<cv::Vec3b>(0, 1), cv::Vec3b(0, 255, 0));
    EXPECT_EQ(image.at<cv::Vec3b>(1, 0), cv::Vec3b(255, 0, 0));  // blue
    EXPECT_EQ(image.at<cv::Vec3b>(1, 1), cv::Vec3b(255, 255, 255));
    EXPECT_NE(image.data, bytes.data()) << "the photo owns its pixels";
  }
}

TEST(ConvertFrame, GreyUsesTheRightWeights) {
  const std::vector<uint8_t> bytes = Frame(ByteOrder::kRgb);
  const cv::Mat grey = ConvertFrame(bytes.data(), 2, 2, 8, ByteOrder::kRgb, false);
  ASSERT_EQ(grey.type(), CV_8UC1);
  EXPECT_EQ(grey.at<uint8_t>(0, 0), 76);   // 0.299 * 255
  EXPECT_EQ(grey.at<uint8_t>(0, 1), 150);  // 0.587 * 255
  EXPECT_EQ(grey.at<uint8_t>(1, 0), 29);   // 0.114 * 255
  EXPECT_EQ(grey.at<uint8_t>(1, 1), 255);
}

}  // namespace
}  // namespace otslam::pi
