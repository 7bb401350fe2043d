// `otslam markers`: printable order-type markers at true scale (one marker, or all four on an
// A4 sheet) and the chessboard for `otslam calibrate`, as PDF or SVG for printing or PNG.
#include <cstdio>
#include <optional>
#include <system_error>

#include "core/camera/calibration.h"
#include "core/print/page.h"
#include "core/print/page_render.h"
#include "tools/otslam/commands.h"

namespace otslam::cli {
namespace {

struct MarkersArgs {
  std::optional<int> id;
  bool sheet = false;
  std::optional<std::string> chessboard;  // COLSxROWS inner corners
  std::string out;
  std::optional<double> size_m;
  std::optional<double> quiet_zone_m;
  double square_m = 0.025;
  bool square_given = false;
  double dpi = 300;
};

int Fail(const std::string& message) {
  std::fprintf(stderr, "otslam markers: %s\n", message.c_str());
  return kExitBadInput;
}

struct Printable {
  print::Page page;
  std::string what;  // for the confirmation line
};

std::string SizeText(const markers::MarkerGeometry& geometry) {
  return "black square " + print::FormatMillimetres(geometry.side_m) + ", quiet zone " +
         print::FormatMillimetres(geometry.quiet_zone_m);
}

// The page the arguments ask for, or a message saying what is wrong with them.
std::optional<Printable> BuildPage(const MarkersArgs& args, std::string* error) {
  if (args.chessboard) {
    camera::ChessboardSpec board;
    board.square_m = args.square_m;
    if (!camera::ParseBoardSize(*args.chessboard, &board.inner_cols, &board.inner_rows, error) ||
        !board.IsValid(error)) {
      return std::nullopt;
    }
    Printable out;
    if (!print::ChessboardPage(board.inner_cols, board.inner_rows, board.square_m, &out.page,
                               error)) {
      return std::nullopt;
    }
    out.what = "chessboard of " + *args.chessboard + " inner corners, squares " +
               print::FormatMillimetres(board.square_m);
    return out;
  }
  // One marker defaults to the thesis's 10 cm; four on A4 to the largest whole centimetre
  // that fits. The quiet zone defaults to a quarter of the square, as the thesis's 2.5 cm.
  markers::MarkerGeometry geometry;
  geometry.side_m = args.size_m.value_or(args.sheet ? 0.06 : 0.10);
  geometry.quiet_zone_m = args.quiet_zone_m.value_or(geometry.side_m / 4);
  if (!print::IsPrintableGeometry(geometry, error)) return std::nullopt;
  if (args.sheet) {
    Printable out{{}, "markers 1-4 on A4, " + SizeText(geometry)};
    if (!print::MarkerSheetPage(geometry, &out.page, error)) return std::nullopt;
    return out;
  }
  return Printable{print::SingleMarkerPage(*args.id, geometry),
                   "marker " + std::to_string(*args.id) + ", " + SizeText(geometry)};
}

int RunMarkers(const MarkersArgs& args) {
  const int choices = (args.id ? 1 : 0) + (args.sheet ? 1 : 0) + (args.chessboard ? 1 : 0);
  if (choices != 1) {
    return Fail(
        "choose exactly one of --id N (one marker), --sheet (all four on A4) or "
        "--chessboard COLSxROWS");
  }
  if (args.chessboard && (args.size_m || args.quiet_zone_m)) {
    return Fail("--size and --quiet-zone are for markers; a chessboard takes --square");
  }
  if (!args.chessboard && args.square_given) {
    return Fail("--square is for --chessboard; a marker's size is --size");
  }
  if (args.id && (*args.id < 1 || *args.id > markers::kNumMarkerIds)) {
    return Fail("--id must be 1, 2, 3 or 4 (the thesis's four markers), not " +
                std::to_string(*args.id));
  }
  if (!(args.dpi >= 10 && args.dpi <= 2400)) return Fail("--dpi must be between 10 and 2400");
  std::string error;
  print::PageFormat format;
  if (!print::PageFormatFromPath(args.out, &format, &error)) return Fail(error);
  const std::optional<Printable> printable = BuildPage(args, &error);
  if (!printable) return Fail(error);
  const print::Page& page = printable->page;
  try {
    print::WritePage(page, format, args.out, args.dpi);
  } catch (const std::system_error& e) {
    return Fail("cannot write " + args.out + ": " + e.what());
  }
  std::printf("wrote %s: %s (page %s x %s)\n", args.out.c_str(), printable->what.c_str(),
              print::FormatMillimetres(page.width_m).c_str(),
              print::FormatMillimetres(page.height_m).c_str());
  if (format != print::PageFormat::kPng) {
    std::printf(
        "print it at actual size (100 %%, no fit-to-page) and check the squares with a "
        "ruler\n");
  }
  return kExitOk;
}

}  // namespace

void AddMarkersCommand(CLI::App& app, Context& context) {
  auto args = std::make_shared<MarkersArgs>();
  CLI::App* sub = app.add_subcommand(
      "markers", "Write a printable marker, all four markers, or a calibration chessboard");
  sub->footer(
      "The format follows the file name: .pdf or .svg for printing (true scale), .png for tests.\n"
      "Examples:\n"
      "  otslam markers --id 1 --out marker1.pdf             10 cm marker 1\n"
      "  otslam markers --sheet --out markers.pdf            markers 1-4 (6 cm) on one A4 page\n"
      "  otslam markers --chessboard 8x6 --square 0.025 --out board.pdf\n");
  sub->add_option("--id", args->id, "Marker ID, 1 to 4");
  sub->add_flag("--sheet", args->sheet, "All four markers on one A4 page");
  sub->add_option("--chessboard", args->chessboard,
                  "A calibration chessboard of COLSxROWS inner corners, e.g. 8x6");
  sub->add_option("--out", args->out, "Output file: .pdf, .svg or .png")->required();
  sub->add_option("--size", args->size_m,
                  "Black square's side in metres (default 0.10; 0.06 with --sheet)");
  sub->add_option("--quiet-zone", args->quiet_zone_m,
                  "White border around the square in metres (default: a quarter of --size)");
  sub->add_option("--square", args->square_m, "Chessboard square in metres")->capture_default_str();
  sub->add_option("--dpi", args->dpi, "Resolution of PNG output")->capture_default_str();
  sub->callback([&context, args, sub] {
    args->square_given = sub->count("--square") > 0;
    context.action = [args] { return RunMarkers(*args); };
  });
}

}  // namespace otslam::cli
