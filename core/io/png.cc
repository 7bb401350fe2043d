#include "core/io/png.h"

#include <png.h>

#include <cassert>
#include <csetjmp>
#include <stdexcept>
#include <vector>

namespace otslam::io {
namespace {

void Append(png_structp png, png_bytep data, png_size_t length) {
  static_cast<std::string*>(png_get_io_ptr(png))
      ->append(reinterpret_cast<const char*>(data), length);
}

void Flush(png_structp) {}

// libpng reports errors by longjmp to here: no C++ object with a destructor lives in this frame.
// With strip_padding, each pixel's fourth byte is dropped as the rows are written (an RGB image).
bool Write(png_structp png, png_infop info, const cv::Mat& image, int colour_type,
           bool strip_padding, PngCompression compression, png_bytep* rows, std::string* bytes) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_set_write_fn(png, bytes, Append, Flush);
  png_set_IHDR(png, info, static_cast<png_uint_32>(image.cols),
               static_cast<png_uint_32>(image.rows), image.depth() == CV_16U ? 16 : 8, colour_type,
               PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  if (compression == PngCompression::kFast) {
    png_set_compression_level(png, 1);
    png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_UP);
  }
  png_write_info(png, info);
  if (image.channels() >= 3) png_set_bgr(png);
  if (strip_padding) png_set_filler(png, 0, PNG_FILLER_AFTER);
  if (image.depth() == CV_16U) png_set_swap(png);  // PNG is big-endian, cv::Mat native
  png_write_image(png, rows);
  png_write_end(png, nullptr);
  return true;
}

std::string Encode(const cv::Mat& image, int colour_type, bool strip_padding,
                   PngCompression compression) {
  std::vector<png_bytep> rows(static_cast<size_t>(image.rows));
  for (int v = 0; v < image.rows; ++v) rows[v] = const_cast<png_bytep>(image.ptr<png_byte>(v));
  std::string bytes;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  const bool written =
      info && Write(png, info, image, colour_type, strip_padding, compression, rows.data(), &bytes);
  png_destroy_write_struct(&png, &info);
  if (!written) throw std::runtime_error("PNG encoding failed (out of memory?)");
  return bytes;
}

}  // namespace

std::string EncodePng(const cv::Mat& image, PngCompression compression) {
  assert(!image.empty());
  int colour_type = PNG_COLOR_TYPE_GRAY;
  switch (image.type()) {
    case CV_8UC1:
    case CV_16UC1:
      break;
    case CV_8UC3:
      colour_type = PNG_COLOR_TYPE_RGB;
      break;
    case CV_8UC4:
      colour_type = PNG_COLOR_TYPE_RGB_ALPHA;
      break;
    default:
      assert(false && "EncodePng: 8-bit grey, BGR or BGRA, or 16-bit grey");
  }
  return Encode(image, colour_type, false, compression);
}

std::string EncodeBgrxPng(const cv::Mat& bgrx, PngCompression compression) {
  assert(!bgrx.empty() && bgrx.type() == CV_8UC4);
  return Encode(bgrx, PNG_COLOR_TYPE_RGB, true, compression);
}

}  // namespace otslam::io
