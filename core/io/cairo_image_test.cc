#include "core/io/cairo_image.h"

#include <cairo-svg.h>
#include <gtest/gtest.h>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <vector>

namespace otslam::io {
namespace {

TEST(CairoImagePixels, AreBgrOrGreyInOpenCvOrder) {
  cairo_surface_t* surface = cairo_image_surface_create(CAIRO_FORMAT_RGB24, 7, 5);
  cairo_t* cr = cairo_create(surface);
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  cairo_set_source_rgb(cr, 1, 0, 0);  // a red pixel at column 3, row 2
  cairo_rectangle(cr, 3, 2, 1, 1);
  cairo_fill(cr);
  cairo_destroy(cr);

  const cv::Mat bgr = CairoImagePixels(surface, CV_8UC3);
  ASSERT_EQ(bgr.type(), CV_8UC3);
  ASSERT_EQ(bgr.size(), cv::Size(7, 5));
  EXPECT_EQ(bgr.at<cv::Vec3b>(2, 3), cv::Vec3b(0, 0, 255));
  EXPECT_EQ(bgr.at<cv::Vec3b>(0, 0), cv::Vec3b(255, 255, 255));

  const cv::Mat grey = CairoImagePixels(surface, CV_8UC1);
  ASSERT_EQ(grey.type(), CV_8UC1);
  EXPECT_EQ(grey.at<uchar>(0, 0), 255);
  EXPECT_EQ(grey.at<uchar>(2, 3), 76);  // OpenCV's grey of pure red: 0.299 * 255
  cairo_surface_destroy(surface);
}

TEST(CairoImagePng, DecodesToTheSurfacesPixels) {
  cairo_surface_t* surface = cairo_image_surface_create(CAIRO_FORMAT_RGB24, 31, 17);
  cairo_t* cr = cairo_create(surface);
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  cairo_set_source_rgba(cr, 0.2, 0.4, 0.85, 0.8);  // antialiased, translucent: many colours
  cairo_arc(cr, 12.3, 8.7, 6.1, 0, 6.3);
  cairo_fill(cr);
  cairo_destroy(cr);
  const std::string png = CairoImagePng(surface);
  const cv::Mat decoded =
      cv::imdecode(std::vector<uchar>(png.begin(), png.end()), cv::IMREAD_UNCHANGED);
  const cv::Mat bgr = CairoImagePixels(surface, CV_8UC3);
  ASSERT_EQ(decoded.type(), CV_8UC3);
  ASSERT_EQ(decoded.size(), bgr.size());
  EXPECT_EQ(cv::norm(decoded, bgr, cv::NORM_INF), 0.0);
  cairo_surface_destroy(surface);
}

TEST(AppendToString, CollectsAVectorSurfacesBytes) {
  std::string bytes = "kept:";
  cairo_surface_t* surface = cairo_svg_surface_create_for_stream(AppendToString, &bytes, 10, 10);
  cairo_surface_finish(surface);
  cairo_surface_destroy(surface);
  EXPECT_EQ(bytes.rfind("kept:", 0), 0u);
  EXPECT_NE(bytes.find("<svg"), std::string::npos);
}

}  // namespace
}  // namespace otslam::io
