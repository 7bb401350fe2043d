// PNG encoding in the process, through libpng: every picture and photo otslam writes is a PNG
// (maps, rendered photos, printable markers, photos sent by robotd), and OpenCV's image codecs
// would load about a hundred more shared libraries (GDAL, OpenEXR, JPEG XL...) into every run
// to write them. Reading photos of any format goes through io/image_file.h.
#pragma once

#include <cstdint>
#include <opencv2/core/mat.hpp>
#include <string>

namespace otslam::io {

// The pixels are the same either way. kFast: zlib level 1 and each row filtered against the one
// above; kSmall: libpng's defaults (zlib level 6, the best of five filters chosen per row). On a
// 1200x1280 map picture kFast takes a third of kSmall's time (a photo: an eighth) for files a
// quarter larger.
enum class PngCompression { kFast, kSmall };

// The PNG file's bytes for an 8-bit grey (CV_8UC1), BGR (CV_8UC3) or BGRA (CV_8UC4) image, or
// a 16-bit grey one (CV_16UC1). Precondition: one of those types, not empty.
std::string EncodePng(const cv::Mat& image, PngCompression compression = PngCompression::kFast);

// The same for CV_8UC4 pixels whose fourth byte is padding, B, G, R, unused in memory (cairo's
// RGB24 on little-endian machines): an RGB PNG, the padding dropped by libpng row by row instead
// of in a BGR copy of the whole image. Precondition: CV_8UC4, not empty.
std::string EncodeBgrxPng(const cv::Mat& bgrx, PngCompression compression);

}  // namespace otslam::io
