// What a printable page holds: markers, a calibration chessboard and short lines of text, laid
// out in metres from the page's top-left corner (x right, y down, as printed). The layouts here
// decide where things go; page_render.h draws them with cairo. Keeping the two apart lets the
// tests check a layout against the marker model without parsing a PDF.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/markers/marker_model.h"

namespace otslam::print {

constexpr double kA4Width = 0.210;  // metres, portrait
constexpr double kA4Height = 0.297;

struct PrintedMarker {
  int id = 1;
  Eigen::Vector2d square_origin{0.0, 0.0};  // top-left corner of the black square, metres
  markers::MarkerGeometry geometry;         // square side and quiet zone width
};

struct PrintedChessboard {
  int inner_cols = 8;  // inner corners across (the board has inner_cols + 1 squares)
  int inner_rows = 6;
  double square_m = 0.025;
  Eigen::Vector2d origin{0.0, 0.0};  // top-left corner of the top-left (black) square, metres
};

struct PrintedText {
  std::string text;
  Eigen::Vector2d anchor{0.0, 0.0};  // centre of the line's baseline, metres
  double font_size_m = 0.003;        // em size
};

struct Page {
  double width_m = kA4Width;
  double height_m = kA4Height;
  std::vector<PrintedMarker> markers;
  std::vector<PrintedChessboard> chessboards;
  std::vector<PrintedText> texts;
};

// One marker with its quiet zone, and below the quiet zone (never inside it) the marker's ID,
// its size and the printing advice. The page is just large enough. Precondition: valid geometry.
Page SingleMarkerPage(int id, const markers::MarkerGeometry& geometry);

// Markers 1-4 in a 2x2 grid on one A4 portrait page, each labelled below its quiet zone.
// False with a message (naming the largest square that would fit) when four do not fit.
bool MarkerSheetPage(const markers::MarkerGeometry& geometry, Page* page, std::string* error);
// The largest black square (metres, rounded down to a millimetre) that MarkerSheetPage fits on
// A4 with this quiet zone; 0 when none does.
double LargestSheetSquare(double quiet_zone_m);

// A chessboard for camera calibration, centred on an A4 page (landscape when the board is wider
// than tall) with a white border and, below it, its size and the matching calibrate command.
// False with a message when it does not fit on A4.
bool ChessboardPage(int inner_cols, int inner_rows, double square_m, Page* page,
                    std::string* error);

// "100 mm", "7.5 mm": lengths for people, to a tenth of a millimetre.
std::string FormatMillimetres(double metres);

// False with a reason unless 0 < side <= 1 m and 0 <= quiet zone <= 1 m.
bool IsPrintableGeometry(const markers::MarkerGeometry& geometry, std::string* error);

}  // namespace otslam::print
