// `otslam calibrate`: the camera model from photos of a printed chessboard, as a table of the
// photos (used or why not, and each one's error), the fit with its uncertainty, and the OpenCV
// YAML file that --calib options read.
#include <algorithm>
#include <cstdio>
#include <system_error>

#include "core/camera/calibration.h"
#include "tools/otslam/commands.h"

namespace otslam::cli {
namespace {

// Above this the fit is suspect (blur, a bent board, a wrong --board); good ones are ~0.1-0.5.
constexpr double kSuspectRmsPx = 1.0;

struct CalibrateArgs {
  std::string board;  // COLSxROWS
  double square_m = 0.0;
  std::string out;
  int min_photos = camera::DefaultCalibrationOptions().min_photos;
  std::vector<std::string> photos;
};

int Fail(const std::string& message) {
  std::fprintf(stderr, "otslam calibrate: %s\n", message.c_str());
  return kExitBadInput;
}

void PrintPhotoTable(const camera::CalibrationResult& result) {
  int name_width = 5;
  for (const auto& photo : result.photos) {
    name_width = std::max(name_width, static_cast<int>(photo.file.string().size()));
  }
  auto row = [&](const std::string& name, const std::string& size, const std::string& rms,
                 const std::string& note) {
    std::string line(256 + name.size() + note.size(), '\0');
    line.resize(std::snprintf(line.data(), line.size(), "%-*s  %-9s  %7s  %s", name_width,
                              name.c_str(), size.c_str(), rms.c_str(), note.c_str()));
    line.erase(line.find_last_not_of(' ') + 1);
    std::printf("%s\n", line.c_str());
  };
  row("photo", "size", "rms px", "");
  for (const auto& photo : result.photos) {
    const std::string size =
        photo.width > 0 ? std::to_string(photo.width) + "x" + std::to_string(photo.height) : "-";
    char rms[32] = "-";
    if (photo.status == camera::PhotoStatus::kUsed && result.ok()) {
      std::snprintf(rms, sizeof rms, "%.3f", photo.rms_px);
    }
    const std::string note =
        photo.status != camera::PhotoStatus::kUsed ? "not used: " + photo.reason
        : !result.ok()                             ? "board found"
        : photo.high_error ? "high: blurred, or the board not flat? try without it"
                           : "";
    row(photo.file.string(), size, rms, note);
  }
}

int RunCalibrate(const CalibrateArgs& args) {
  camera::CalibrationOptions options;
  std::string error;
  if (!camera::ParseBoardSize(args.board, &options.board.inner_cols, &options.board.inner_rows,
                              &error)) {
    return Fail(error);
  }
  options.board.square_m = args.square_m;
  options.min_photos = args.min_photos;
  if (!options.IsValid(&error)) return Fail(error);

  const std::vector<std::filesystem::path> files(args.photos.begin(), args.photos.end());
  const camera::CalibrationResult result = camera::CalibrateFromPhotos(files, options);
  PrintPhotoTable(result);
  if (!result.ok()) return Fail(result.error);

  const camera::CameraModel& m = result.model;
  std::printf("\ncalibrated from %d of %zu photos: RMS reprojection error %.3f px\n", result.used,
              result.photos.size(), result.rms_px);
  std::printf("the board's corners cover %.0f %% of the picture (in 8x6 cells)\n",
              100 * result.coverage);
  std::printf("image size  %d x %d\n", m.width, m.height);
  std::printf(
      "fx %.2f  fy %.2f  cx %.2f  cy %.2f  px   (standard deviations %.2f %.2f %.2f %.2f)\n", m.fx,
      m.fy, m.cx, m.cy, result.sigma_px[0], result.sigma_px[1], result.sigma_px[2],
      result.sigma_px[3]);
  std::printf("distortion  k1 %.5f  k2 %.5f  p1 %.5f  p2 %.5f  k3 %.5f\n", m.distortion[0],
              m.distortion[1], m.distortion[2], m.distortion[3], m.distortion[4]);
  if (result.rms_px > kSuspectRmsPx) {
    std::fprintf(stderr,
                 "otslam calibrate: warning: RMS %.2f px is high (good calibrations are under "
                 "0.5 px): check for blurred photos or a board that is not flat\n",
                 result.rms_px);
  }
  try {
    camera::SaveCameraModel(args.out, m);
  } catch (const std::system_error& e) {
    return Fail("cannot write " + args.out + ": " + e.what());
  }
  std::printf("wrote %s (use it with --calib %s)\n", args.out.c_str(), args.out.c_str());
  return kExitOk;
}

}  // namespace

void AddCalibrateCommand(CLI::App& app, Context& context) {
  auto args = std::make_shared<CalibrateArgs>();
  CLI::App* sub =
      app.add_subcommand("calibrate", "Calibrate the camera from photos of a printed chessboard");
  sub->footer(
      "Print the board with 'otslam markers --chessboard 8x6 --square 0.025 --out board.pdf'.\n"
      "Example (the thesis's board): otslam calibrate --board 8x6 --square 0.025 "
      "--out camera.yaml photos/*.png\n"
      "See docs/calibration.md.\n");
  sub->add_option("--board", args->board,
                  "Inner corners across and down, COLSxROWS (8x6 is a board of 9x7 squares)")
      ->required();
  sub->add_option("--square", args->square_m, "Side of one square, metres")->required();
  sub->add_option("--out", args->out, "Camera file to write (OpenCV YAML)")->required();
  sub->add_option("--min-photos", args->min_photos, "Fewest usable photos to accept")
      ->capture_default_str();
  sub->add_option("photos", args->photos, "Photos of the board (any format OpenCV reads)")
      ->required();
  sub->callback([&context, args] { context.action = [args] { return RunCalibrate(*args); }; });
}

}  // namespace otslam::cli
