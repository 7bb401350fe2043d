// Draws a print::Page with cairo at true scale: PDF and SVG for printing (vector, sizes in
// points, 72 per inch), PNG for tests and previews (8-bit grey at a chosen resolution). Every
// format goes through the same drawing code, so a test that measures a raster measures the PDF.
#pragma once

#include <filesystem>
#include <opencv2/core/mat.hpp>
#include <string>

#include "core/print/page.h"

namespace otslam::print {

enum class PageFormat { kPdf, kSvg, kPng };

// From the file name's extension (.pdf, .svg, .png, any case). False with a message otherwise.
bool PageFormatFromPath(const std::filesystem::path& file, PageFormat* format, std::string* error);

// The page as an 8-bit grey image at `dots_per_inch`. Pixel (c, r) covers the page from
// (c, r) to (c + 1, r + 1) pixel widths, so a page point at x metres lies at OpenCV pixel
// coordinate x * dots_per_inch / 0.0254 - 0.5 (pixel centres at integers).
cv::Mat RasterisePage(const Page& page, double dots_per_inch);

// Writes the page atomically in the given format; `png_dots_per_inch` is used for PNG only.
// Throws std::system_error when the file cannot be written.
void WritePage(const Page& page, PageFormat format, const std::filesystem::path& file,
               double png_dots_per_inch = 300.0);

}  // namespace otslam::print
