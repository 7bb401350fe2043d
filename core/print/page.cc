#include "core/print/page.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdio>

namespace otslam::print {
namespace {

// Page furniture, metres. The margin keeps everything clear of a printer's unprintable edge;
// labels start kLabelGap below a quiet zone so the cut marks (page_render.cc) end above them.
constexpr double kMargin = 0.006;
constexpr double kLabelGap = 0.005;
constexpr double kFontSize = 0.0032;
constexpr double kLineHeight = 1.4 * kFontSize;
constexpr double kMinSingleWidth = 0.080;  // room for the longest label line
constexpr int kSheetLabelLines = 2;
constexpr double kSheetHeader = 0.018;  // the sheet's title line and the space under it
constexpr double kBoardBorder = 0.004;  // white paper around the chessboard's outer squares
constexpr double kBoardFontSize = 0.0028;
constexpr int kBoardLabelLines = 2;

double QuietBox(const markers::MarkerGeometry& g) { return g.side_m + 2 * g.quiet_zone_m; }

std::string SizeLine(const markers::MarkerGeometry& g) {
  return "black square " + FormatMillimetres(g.side_m) + ", quiet zone " +
         FormatMillimetres(g.quiet_zone_m);
}

// Lines of text centred under a box whose bottom edge is at `top`, from `top + kLabelGap` on.
void AddLabel(const std::vector<std::string>& lines, double centre_x, double top, double font,
              Page* page) {
  double baseline = top + kLabelGap + font;
  for (const std::string& line : lines) {
    page->texts.push_back({line, {centre_x, baseline}, font});
    baseline += 1.4 * font;
  }
}

double SheetCellHeight(double box) { return box + kLabelGap + kSheetLabelLines * kLineHeight; }

}  // namespace

std::string FormatMillimetres(double metres) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f", std::round(metres * 1e4) / 10);
  std::string out = text;
  if (out.size() > 2 && out.compare(out.size() - 2, 2, ".0") == 0) out.resize(out.size() - 2);
  return out + " mm";
}

bool IsPrintableGeometry(const markers::MarkerGeometry& geometry, std::string* error) {
  auto fail = [&](const std::string& why) {
    if (error) *error = why;
    return false;
  };
  if (!(geometry.side_m > 0.0 && geometry.side_m <= 1.0)) {
    return fail("the marker size (black square's side) must be between 0 and 1 m");
  }
  if (!(geometry.quiet_zone_m > 0.0 && geometry.quiet_zone_m <= 1.0)) {
    return fail("the quiet zone must be between 0 and 1 m");
  }
  return true;
}

Page SingleMarkerPage(int id, const markers::MarkerGeometry& geometry) {
  assert(id >= 1 && id <= markers::kNumMarkerIds);
  assert(IsPrintableGeometry(geometry, nullptr));
  const double box = QuietBox(geometry);
  Page page;
  page.width_m = std::max(box, kMinSingleWidth) + 2 * kMargin;
  page.height_m = kMargin + box + kLabelGap + 3 * kLineHeight + kMargin;
  const double left = (page.width_m - box) / 2;
  page.markers.push_back(
      {id, {left + geometry.quiet_zone_m, kMargin + geometry.quiet_zone_m}, geometry});
  AddLabel(
      {"otslam marker " + std::to_string(id), SizeLine(geometry), "print at actual size (100 %)"},
      page.width_m / 2, kMargin + box, kFontSize, &page);
  return page;
}

double LargestSheetSquare(double quiet_zone_m) {
  const double by_width = (kA4Width - 3 * kMargin) / 2 - 2 * quiet_zone_m;
  const double by_height = (kA4Height - kSheetHeader - kMargin) / 2 -
                           (kLabelGap + kSheetLabelLines * kLineHeight) - 2 * quiet_zone_m;
  const double side = std::floor(std::min(by_width, by_height) * 1000 + 1e-9) / 1000;
  return std::max(side, 0.0);
}

bool MarkerSheetPage(const markers::MarkerGeometry& geometry, Page* page, std::string* error) {
  assert(IsPrintableGeometry(geometry, nullptr));
  if (geometry.side_m > LargestSheetSquare(geometry.quiet_zone_m) + 1e-9) {
    if (error) {
      const double largest = LargestSheetSquare(geometry.quiet_zone_m);
      *error = "four markers with " + FormatMillimetres(geometry.side_m) + " squares and " +
               FormatMillimetres(geometry.quiet_zone_m) + " quiet zones do not fit on A4; " +
               (largest > 0 ? "the largest square that fits with this quiet zone is " +
                                  FormatMillimetres(largest)
                            : std::string("make the quiet zone smaller"));
    }
    return false;
  }
  const double box = QuietBox(geometry);
  const double cell_height = SheetCellHeight(box);
  // Spread the free space evenly: around and between the two columns, and the two rows.
  const double free_x = kA4Width - 2 * box;
  const double free_y = kA4Height - kSheetHeader - 2 * cell_height;
  *page = Page{};
  page->texts.push_back(
      {"otslam markers 1-4: " + SizeLine(geometry) + "; print at actual size (100 %)",
       {kA4Width / 2, kMargin + kFontSize},
       kFontSize});
  for (int i = 0; i < markers::kNumMarkerIds; ++i) {
    const int column = i % 2, row = i / 2;
    const double left = free_x / 3 * (column + 1) + column * box;
    const double top = kSheetHeader + free_y / 3 * (row + 1) + row * cell_height;
    page->markers.push_back(
        {i + 1, {left + geometry.quiet_zone_m, top + geometry.quiet_zone_m}, geometry});
    AddLabel({"marker " + std::to_string(i + 1), SizeLine(geometry)}, left + box / 2, top + box,
             kFontSize, page);
  }
  return true;
}

bool ChessboardPage(int inner_cols, int inner_rows, double square_m, Page* page,
                    std::string* error) {
  assert(inner_cols >= 2 && inner_rows >= 2 && square_m > 0.0);
  const double board_w = (inner_cols + 1) * square_m;
  const double board_h = (inner_rows + 1) * square_m;
  const bool landscape = board_w > board_h;
  const double page_w = landscape ? kA4Height : kA4Width;
  const double page_h = landscape ? kA4Width : kA4Height;
  const double clear = kMargin + kBoardBorder;
  const double text_h = kLabelGap + kBoardLabelLines * 1.4 * kBoardFontSize;
  if (board_w + 2 * clear > page_w || board_h + 2 * clear + text_h > page_h) {
    if (error) {
      const double largest = std::min((page_w - 2 * clear) / (inner_cols + 1),
                                      (page_h - 2 * clear - text_h) / (inner_rows + 1));
      *error = "a chessboard of " + std::to_string(inner_cols + 1) + "x" +
               std::to_string(inner_rows + 1) + " squares of " + FormatMillimetres(square_m) +
               " does not fit on A4; the largest square that fits is " +
               FormatMillimetres(std::floor(largest * 2000) / 2000);
    }
    return false;
  }
  *page = Page{};
  page->width_m = page_w;
  page->height_m = page_h;
  const Eigen::Vector2d origin((page_w - board_w) / 2,
                               (page_h - board_h - kBoardBorder - text_h) / 2);
  page->chessboards.push_back({inner_cols, inner_rows, square_m, origin});
  const std::string size = std::to_string(inner_cols) + "x" + std::to_string(inner_rows);
  char square_text[32];
  std::snprintf(square_text, sizeof square_text, "%g", square_m);
  AddLabel({"otslam chessboard: " + size + " inner corners, squares " +
                FormatMillimetres(square_m) + "; print at actual size (100 %), mount flat",
            "otslam calibrate --board " + size + " --square " + square_text +
                " --out camera.yaml PHOTOS..."},
           page_w / 2, origin.y() + board_h + kBoardBorder, kBoardFontSize, page);
  return true;
}

}  // namespace otslam::print
