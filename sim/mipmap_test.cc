#include "sim/mipmap.h"

#define GL_GLEXT_PROTOTYPES
#include <GL/osmesa.h>
// After osmesa.h, which brings GL/gl.h: glGenerateMipmap.
#include <GL/glext.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <random>

namespace otslam::sim {
namespace {

cv::Mat RandomImage(int width, int height, int type, unsigned seed) {
  cv::Mat image(height, width, type);
  std::mt19937 rng(seed);
  for (size_t k = 0; k < image.total() * image.elemSize(); ++k) image.data[k] = rng() & 0xff;
  return image;
}

TEST(Mipmap, EvenSizesAreTheRoundedMeanOfEach2x2Block) {
  const cv::Mat base = RandomImage(6, 4, CV_8UC3, 1);
  const cv::Mat next = HalveLevel(base);
  ASSERT_EQ(next.size(), cv::Size(3, 2));
  for (int j = 0; j < 2; ++j) {
    for (int i = 0; i < 3; ++i) {
      for (int c = 0; c < 3; ++c) {
        auto at = [&](int x, int y) { return static_cast<int>(base.at<cv::Vec3b>(y, x)[c]); };
        // Two lerps at weight 1/2 across, one down, each rounded half up.
        const int upper = (at(2 * i, 2 * j) + at(2 * i + 1, 2 * j) + 1) / 2;
        const int lower = (at(2 * i, 2 * j + 1) + at(2 * i + 1, 2 * j + 1) + 1) / 2;
        EXPECT_EQ(next.at<cv::Vec3b>(j, i)[c], (upper + lower + 1) / 2) << i << ", " << j;
      }
    }
  }
}

TEST(Mipmap, LevelsGoDownToOnePixel) {
  const std::vector<cv::Mat> levels = MipmapLevels(RandomImage(11, 3, CV_8UC1, 2));
  ASSERT_EQ(levels.size(), 3u);
  EXPECT_EQ(levels[0].size(), cv::Size(5, 1));
  EXPECT_EQ(levels[1].size(), cv::Size(2, 1));
  EXPECT_EQ(levels[2].size(), cv::Size(1, 1));
  EXPECT_TRUE(MipmapLevels(cv::Mat(1, 1, CV_8UC1, cv::Scalar(7))).empty());
}

TEST(Mipmap, AConstantImageStaysConstantAtOddSizes) {
  for (const cv::Mat& level : MipmapLevels(cv::Mat(13, 7, CV_8UC1, cv::Scalar(201)))) {
    EXPECT_EQ(cv::countNonZero(level != 201), 0) << level.size();
  }
}

// Against llvmpipe's own glGenerateMipmap, which the renderer used before: every texel of levels
// halved from an even size, and within one grey level (one texel in 200 off) from odd sizes.
TEST(Mipmap, MatchesLlvmpipesGenerateMipmap) {
  setenv("LP_NUM_THREADS", "0", /*overwrite=*/0);
  const int attributes[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_PROFILE, OSMESA_COMPAT_PROFILE, 0};
  OSMesaContext context = OSMesaCreateContextAttribs(attributes, nullptr);
  ASSERT_NE(context, nullptr);
  std::vector<unsigned char> window(16 * 16 * 4);
  ASSERT_TRUE(OSMesaMakeCurrent(context, window.data(), GL_UNSIGNED_BYTE, 16, 16));
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  for (const cv::Size size : {cv::Size(600, 64), cv::Size(375, 131)}) {
    const cv::Mat base = RandomImage(size.width, size.height, CV_8UC1, 3);
    GLuint texture = 0;
    glGenTextures(1, &texture);
    glBindTexture(GL_TEXTURE_2D, texture);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_LUMINANCE8, base.cols, base.rows, 0, GL_LUMINANCE,
                 GL_UNSIGNED_BYTE, base.data);
    glGenerateMipmap(GL_TEXTURE_2D);
    cv::Mat above = base;
    int level = 0;
    for (const cv::Mat& ours : MipmapLevels(base)) {
      cv::Mat theirs(ours.size(), CV_8UC1);
      // Each level from llvmpipe's level above, so that one level's differences do not carry.
      const cv::Mat from_theirs = HalveLevel(above);
      glGetTexImage(GL_TEXTURE_2D, ++level, GL_LUMINANCE, GL_UNSIGNED_BYTE, theirs.data);
      cv::Mat difference;
      cv::absdiff(from_theirs, theirs, difference);
      double worst = 0.0;
      cv::minMaxLoc(difference, nullptr, &worst);
      const bool even = above.cols % 2 == 0 && above.rows % 2 == 0;
      EXPECT_LE(worst, even ? 0.0 : 1.0) << size << " level " << level;
      EXPECT_LE(cv::countNonZero(difference), static_cast<int>(difference.total() / 50) + 1)
          << size << " level " << level;
      above = theirs;
    }
    glDeleteTextures(1, &texture);
  }
  OSMesaDestroyContext(context);
}

}  // namespace
}  // namespace otslam::sim
