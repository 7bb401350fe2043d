#include "core/print/page_render.h"

#include <cairo-pdf.h>
#include <cairo-svg.h>
#include <cairo.h>

#include <algorithm>
#include <cassert>
#include <cctype>
#include <cmath>
#include <stdexcept>

#include "core/io/atomic_file.h"
#include "core/io/cairo_image.h"
#include "core/io/png.h"

namespace otslam::print {
namespace {

constexpr double kMetresPerInch = 0.0254;
constexpr double kPointsPerMetre = 72.0 / kMetresPerInch;
// Cut marks: grey ticks in line with the quiet zone's edges, starting a little outside its
// corners, so that cutting along them keeps the whole quiet zone and none of them touches it.
constexpr double kTickGap = 0.001;
constexpr double kTickLength = 0.003;
constexpr double kTickWidth = 0.0002;
constexpr double kTickGrey = 0.6;

void FillRectangle(cairo_t* cr, double x, double y, double w, double h, double grey) {
  cairo_set_source_rgb(cr, grey, grey, grey);
  cairo_rectangle(cr, x, y, w, h);
  cairo_fill(cr);
}

void DrawCutMarks(cairo_t* cr, double left, double top, double size) {
  cairo_set_source_rgb(cr, kTickGrey, kTickGrey, kTickGrey);
  cairo_set_line_width(cr, kTickWidth);
  for (const double x : {left, left + size}) {
    for (const double y : {top, top + size}) {
      const double out_x = x == left ? -1.0 : 1.0;  // away from the box
      const double out_y = y == top ? -1.0 : 1.0;
      cairo_move_to(cr, x + out_x * kTickGap, y);
      cairo_line_to(cr, x + out_x * (kTickGap + kTickLength), y);
      cairo_move_to(cr, x, y + out_y * kTickGap);
      cairo_line_to(cr, x, y + out_y * (kTickGap + kTickLength));
    }
  }
  cairo_stroke(cr);
}

void DrawMarker(cairo_t* cr, const PrintedMarker& marker) {
  const double side = marker.geometry.side_m;
  const double quiet = marker.geometry.quiet_zone_m;
  const Eigen::Vector2d& origin = marker.square_origin;
  FillRectangle(cr, origin.x(), origin.y(), side, side, 0.0);
  // The triangle: model points 2 and 3 (Table 2.1) and the square's centre.
  const markers::ModelPoints& model = markers::MarkerModelPoints(marker.id);
  const Eigen::Vector2d vertices[3] = {
      model[2], model[3], {markers::kModelSide / 2, markers::kModelSide / 2}};
  cairo_set_source_rgb(cr, 1.0, 1.0, 1.0);
  for (const Eigen::Vector2d& m : vertices) {
    const Eigen::Vector2d p = origin + m * (side / markers::kModelSide);
    cairo_line_to(cr, p.x(), p.y());
  }
  cairo_close_path(cr);
  cairo_fill(cr);
  DrawCutMarks(cr, origin.x() - quiet, origin.y() - quiet, side + 2 * quiet);
}

void DrawChessboard(cairo_t* cr, const PrintedChessboard& board) {
  for (int row = 0; row <= board.inner_rows; ++row) {
    for (int col = 0; col <= board.inner_cols; ++col) {
      if ((row + col) % 2 != 0) continue;
      FillRectangle(cr, board.origin.x() + col * board.square_m,
                    board.origin.y() + row * board.square_m, board.square_m, board.square_m, 0.0);
    }
  }
}

void DrawText(cairo_t* cr, const PrintedText& text) {
  cairo_select_font_face(cr, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, text.font_size_m);
  cairo_text_extents_t extents;
  cairo_text_extents(cr, text.text.c_str(), &extents);
  cairo_set_source_rgb(cr, 0.0, 0.0, 0.0);
  cairo_move_to(cr, text.anchor.x() - extents.x_advance / 2, text.anchor.y());
  cairo_show_text(cr, text.text.c_str());
}

// Draws the page on a surface whose unit is `units_per_metre` (points or pixels).
void DrawPage(cairo_surface_t* surface, const Page& page, double units_per_metre) {
  cairo_t* cr = cairo_create(surface);
  cairo_scale(cr, units_per_metre, units_per_metre);
  // Text metrics must not snap to device units, or labels would move between formats.
  cairo_font_options_t* options = cairo_font_options_create();
  cairo_font_options_set_hint_metrics(options, CAIRO_HINT_METRICS_OFF);
  cairo_set_font_options(cr, options);
  cairo_font_options_destroy(options);

  FillRectangle(cr, 0.0, 0.0, page.width_m, page.height_m, 1.0);
  for (const PrintedChessboard& board : page.chessboards) DrawChessboard(cr, board);
  for (const PrintedMarker& marker : page.markers) DrawMarker(cr, marker);
  for (const PrintedText& text : page.texts) DrawText(cr, text);
  const cairo_status_t status = cairo_status(cr);
  cairo_destroy(cr);
  if (status != CAIRO_STATUS_SUCCESS) {
    throw std::runtime_error(std::string("cairo: ") + cairo_status_to_string(status));
  }
}

std::string VectorDocument(const Page& page, PageFormat format) {
  std::string bytes;
  const double width = page.width_m * kPointsPerMetre, height = page.height_m * kPointsPerMetre;
  cairo_surface_t* surface =
      format == PageFormat::kPdf
          ? cairo_pdf_surface_create_for_stream(io::AppendToString, &bytes, width, height)
          : cairo_svg_surface_create_for_stream(io::AppendToString, &bytes, width, height);
  if (format == PageFormat::kSvg) {
    // Width and height in points ("pt"), so viewers and printers know the true size.
    cairo_svg_surface_set_document_unit(surface, CAIRO_SVG_UNIT_PT);
  } else {
    cairo_pdf_surface_set_metadata(surface, CAIRO_PDF_METADATA_CREATOR, "otslam");
  }
  DrawPage(surface, page, kPointsPerMetre);
  cairo_surface_finish(surface);
  const cairo_status_t status = cairo_surface_status(surface);
  cairo_surface_destroy(surface);
  if (status != CAIRO_STATUS_SUCCESS) {
    throw std::runtime_error(std::string("cairo: ") + cairo_status_to_string(status));
  }
  return bytes;
}

}  // namespace

bool PageFormatFromPath(const std::filesystem::path& file, PageFormat* format, std::string* error) {
  std::string extension = file.extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (extension == ".pdf") {
    *format = PageFormat::kPdf;
  } else if (extension == ".svg") {
    *format = PageFormat::kSvg;
  } else if (extension == ".png") {
    *format = PageFormat::kPng;
  } else {
    if (error) {
      *error = file.string() + ": unknown format '" + extension +
               "'; the file name must end in .pdf or .svg (for printing) or .png";
    }
    return false;
  }
  return true;
}

cv::Mat RasterisePage(const Page& page, double dots_per_inch) {
  assert(dots_per_inch > 0.0);
  const double pixels_per_metre = dots_per_inch / kMetresPerInch;
  const int width = static_cast<int>(std::ceil(page.width_m * pixels_per_metre - 1e-6));
  const int height = static_cast<int>(std::ceil(page.height_m * pixels_per_metre - 1e-6));
  cairo_surface_t* surface = cairo_image_surface_create(CAIRO_FORMAT_RGB24, width, height);
  DrawPage(surface, page, pixels_per_metre);
  cv::Mat grey = io::CairoImagePixels(surface, CV_8UC1);
  cairo_surface_destroy(surface);
  return grey;
}

void WritePage(const Page& page, PageFormat format, const std::filesystem::path& file,
               double png_dots_per_inch) {
  if (format == PageFormat::kPng) {
    io::WriteFileAtomically(
        file, io::EncodePng(RasterisePage(page, png_dots_per_inch), io::PngCompression::kSmall));
    return;
  }
  io::WriteFileAtomically(file, VectorDocument(page, format));
}

}  // namespace otslam::print
