// PNG encoding in the process, through libpng: every picture and photo otslam writes is a PNG
// (maps, rendered photos, printable markers, photos sent by robotd), and OpenCV's image codecs
// would load about a hundred more shared libraries (GDAL, OpenEXR, JPEG XL...) into every run
// to write them. Reading photos of any format goes through io/image_file.h.
#pragma once

#include <cstdint>
#include <opencv2/core/mat.hpp>
#include <string>

namespace otslam::io {

// zlib's levels: 1 is about three times faster than 6 (libpng's default) on our pictures and
// makes files a fifth to a half larger; the pixels are the same at every level.
constexpr int kPngFast = 1;
constexpr int kPngSmall = 6;

// The PNG file's bytes for an 8-bit grey (CV_8UC1), BGR (CV_8UC3) or BGRA (CV_8UC4) image, or
// a 16-bit grey one (CV_16UC1). Precondition: one of those types, not empty, level 0..9.
std::string EncodePng(const cv::Mat& image, int compression_level = kPngFast);

}  // namespace otslam::io
