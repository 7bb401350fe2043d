#include "core/io/png.h"

#include <gtest/gtest.h>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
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

TEST(Png, EveryImageTypeDecodesToTheSamePixelsEitherWay) {
  cv::RNG rng(7);
  for (const int type : {CV_8UC1, CV_8UC3, CV_8UC4, CV_16UC1}) {
    cv::Mat image(37, 53, type);  // odd sizes: rows are not padded
    rng.fill(image, cv::RNG::UNIFORM, 0, type == CV_16UC1 ? 65536 : 256);
    image(cv::Rect(0, 0, 20, 10)).setTo(cv::Scalar::all(9));  // and something to compress
    for (const PngCompression compression : {PngCompression::kFast, PngCompression::kSmall}) {
      EXPECT_TRUE(SamePixels(Decode(EncodePng(image, compression)), image))
          << "type " << type << (compression == PngCompression::kFast ? " fast" : " small");
    }
  }
}

TEST(Png, PaddedPixelsAreWrittenAsRgbWithoutTheirPadding) {
  cv::Mat bgrx(29, 41, CV_8UC4);
  cv::RNG(3).fill(bgrx, cv::RNG::UNIFORM, 0, 256);  // the padding bytes too: they must not show
  cv::Mat bgr;
  cv::cvtColor(bgrx, bgr, cv::COLOR_BGRA2BGR);
  for (const PngCompression compression : {PngCompression::kFast, PngCompression::kSmall}) {
    EXPECT_TRUE(SamePixels(Decode(EncodeBgrxPng(bgrx, compression)), bgr))
        << (compression == PngCompression::kFast ? "fast" : "small");
  }
  const cv::Mat roi = bgrx(cv::Rect(3, 4, 17, 9));  // rows with a stride of their own
  EXPECT_TRUE(
      SamePixels(Decode(EncodeBgrxPng(roi, PngCompression::kFast)), bgr(cv::Rect(3, 4, 17, 9))));
}

TEST(Png, ARoiIsEncodedAsItsOwnPixels) {
  cv::Mat image(40, 40, CV_8UC1);
  cv::randu(image, 0, 256);
  const cv::Mat roi = image(cv::Rect(5, 7, 21, 13));
  EXPECT_TRUE(SamePixels(Decode(EncodePng(roi)), roi));
}

TEST(Png, FastIsLargerButNotWildly) {
  // A drawing-like picture: flat areas and lines.
  cv::Mat image(300, 400, CV_8UC3, cv::Scalar::all(255));
  for (int k = 0; k < 40; ++k) image.row(7 * k).setTo(cv::Scalar(k, 255 - k, 90));
  const size_t fast = EncodePng(image, PngCompression::kFast).size();
  const size_t small = EncodePng(image, PngCompression::kSmall).size();
  EXPECT_LE(small, fast);
  EXPECT_LT(fast, 3 * small);
}

}  // namespace
}  // namespace otslam::io
