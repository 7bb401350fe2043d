#include "core/io/cairo_image.h"

#include <cassert>
#include <opencv2/imgproc.hpp>

#include "core/io/png.h"

namespace otslam::io {
namespace {

// The surface's memory, flushed, as an image of its own (no copy).
cv::Mat Bgrx(cairo_surface_t* surface) {
  assert(cairo_image_surface_get_format(surface) == CAIRO_FORMAT_RGB24);
  cairo_surface_flush(surface);
  // RGB24 is 32-bit native-endian xRGB: B, G, R, unused in memory on the little-endian machines
  // otslam runs on (x86_64, arm64, armhf).
  return cv::Mat(cairo_image_surface_get_height(surface), cairo_image_surface_get_width(surface),
                 CV_8UC4, cairo_image_surface_get_data(surface),
                 static_cast<size_t>(cairo_image_surface_get_stride(surface)));
}

}  // namespace

cv::Mat CairoImagePixels(cairo_surface_t* surface, int cv_type) {
  assert(cv_type == CV_8UC3 || cv_type == CV_8UC1);
  cv::Mat pixels;
  cv::cvtColor(Bgrx(surface), pixels,
               cv_type == CV_8UC3 ? cv::COLOR_BGRA2BGR : cv::COLOR_BGRA2GRAY);
  return pixels;
}

std::string CairoImagePng(cairo_surface_t* surface) {
  return EncodeBgrxPng(Bgrx(surface), PngCompression::kFast);
}

cairo_status_t AppendToString(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

}  // namespace otslam::io
