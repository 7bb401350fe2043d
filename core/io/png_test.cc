#include "core/io/png.h"

#include <gtest/gtest.h>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <random>
#include <vector>

namespace otslam::io {
namespace {

cv::Mat Decode(const std::string& png) {
  const std::vector<uchar> bytes(png.begin(), png.end());
  return cv::imdecode(bytes, cv::IMREAD_UNCHANGED);
}

bool SamePixels(const cv::Mat& a, const cv::Mat& b) {
  return a.type() == b.type() && a.size() == b.size() && cv::norm(a, b, cv::NORM_INF) == 0.0;
}

TEST(Png, EveryImageTypeDecodesToTheSamePixelsAtEveryLevel) {
  cv::RNG rng(7);
  for (const int type : {CV_8UC1, CV_8UC3, CV_8UC4, CV_16UC1}) {
    cv::Mat image(37, 53, type);  // odd sizes: rows are not padded
    rng.fill(image, cv::RNG::UNIFORM, 0, type == CV_16UC1 ? 65536 : 256);
    image(cv::Rect(0, 0, 20, 10)).setTo(cv::Scalar::all(9));  // and something to compress
    for (const int level : {0, kPngFast, kPngSmall, 9}) {
      EXPECT_TRUE(SamePixels(Decode(EncodePng(image, level)), image))
          << "type " << type << " level " << level;
    }
  }
}

TEST(Png, ARoiIsEncodedAsItsOwnPixels) {
  cv::Mat image(40, 40, CV_8UC1);
  cv::randu(image, 0, 256);
  const cv::Mat roi = image(cv::Rect(5, 7, 21, 13));
  EXPECT_TRUE(SamePixels(Decode(EncodePng(roi)), roi));
}

TEST(Png, TheFastLevelIsLargerButNotWildly) {
  // A drawing-like picture: flat areas and lines.
  cv::Mat image(300, 400, CV_8UC3, cv::Scalar::all(255));
  for (int k = 0; k < 40; ++k) image.row(7 * k).setTo(cv::Scalar(k, 255 - k, 90));
  const size_t fast = EncodePng(image, kPngFast).size(), small = EncodePng(image, kPngSmall).size();
  EXPECT_LE(small, fast);
  EXPECT_LT(fast, 3 * small);
}

}  // namespace
}  // namespace otslam::io
