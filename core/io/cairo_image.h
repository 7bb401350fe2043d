// otslam draws its pictures with cairo (maps, routes, printable pages) and encodes its PNGs
// itself (io/png.h, faster than cairo's writer); these are the bridges each drawing needs: the
// pixels of an image surface as an OpenCV image or a PNG, and the bytes of a vector surface as a
// string.
#pragma once

#include <cairo.h>

#include <opencv2/core/mat.hpp>
#include <string>

namespace otslam::io {

// A copy of the pixels of a CAIRO_FORMAT_RGB24 image surface, as BGR (cv_type CV_8UC3) or grey
// (CV_8UC1). Flushes the surface first. Precondition: an RGB24 image surface, one of those types.
cv::Mat CairoImagePixels(cairo_surface_t* surface, int cv_type);

// The PNG file's bytes of a CAIRO_FORMAT_RGB24 image surface, an RGB picture encoded
// PngCompression::kFast (io/png.h) straight from the surface's memory. Flushes the surface
// first. Precondition: an RGB24 image surface.
std::string CairoImagePng(cairo_surface_t* surface);

// A cairo_write_func_t that appends to the std::string passed as its closure: for SVG and PDF
// surfaces drawn into memory (cairo_svg_surface_create_for_stream and the like).
cairo_status_t AppendToString(void* closure, const unsigned char* data, unsigned int length);

}  // namespace otslam::io
