// `otslam markers` and `otslam calibrate` as a user runs them: the files they write, what they
// print, and their exit codes for bad usage.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <sstream>
#include <string>

#include "core/camera/camera_model.h"
#include "core/camera/chessboard_photos.h"
#include "core/print/page.h"
#include "core/print/page_render.h"
#include "tests/run_otslam.h"

namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

using otslam::cli_testing::Outcome;
using otslam::cli_testing::RunOtslam;

class CliMarkers : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("otslam_cli_markers_" + std::to_string(getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(CliMarkers, WritesThePngTheLibraryDraws) {
  const fs::path png = dir_ / "marker2.png";
  const Outcome out = RunOtslam("markers --id 2 --size 0.05 --out " + png.string() + " --dpi 100");
  EXPECT_EQ(out.exit_code, 0) << out.output;
  EXPECT_THAT(out.output, HasSubstr("marker 2, black square 50 mm, quiet zone 12.5 mm"));
  const cv::Mat written = cv::imread(png.string(), cv::IMREAD_UNCHANGED);
  const cv::Mat expected =
      otslam::print::RasterisePage(otslam::print::SingleMarkerPage(2, {0.05, 0.0125}), 100);
  ASSERT_EQ(written.size(), expected.size());
  EXPECT_EQ(cv::norm(written, expected, cv::NORM_INF), 0.0);
}

TEST_F(CliMarkers, WritesPdfSheetAndChessboard) {
  const Outcome sheet = RunOtslam("markers --sheet --out " + (dir_ / "sheet.pdf").string());
  EXPECT_EQ(sheet.exit_code, 0) << sheet.output;
  EXPECT_THAT(sheet.output, HasSubstr("print it at actual size"));
  const Outcome board =
      RunOtslam("markers --chessboard 8x6 --square 0.025 --out " + (dir_ / "b.svg").string());
  EXPECT_EQ(board.exit_code, 0) << board.output;
  EXPECT_GT(fs::file_size(dir_ / "sheet.pdf"), 1000u);
  EXPECT_GT(fs::file_size(dir_ / "b.svg"), 1000u);
}

TEST_F(CliMarkers, BadUsageExitsTwoWithAMessage) {
  const std::string out = " --out " + (dir_ / "x.pdf").string();
  const std::pair<std::string, std::string> cases[] = {
      {"markers --id 7" + out, "--id must be 1, 2, 3 or 4"},
      {"markers" + out, "choose exactly one of --id N"},
      {"markers --id 1 --sheet" + out, "choose exactly one of --id N"},
      {"markers --id 1 --out x.jpg", "must end in .pdf or .svg"},
      {"markers --sheet --size 0.1" + out, "do not fit on A4"},
      {"markers --id 1 --size -1" + out, "must be between 0 and 1 m"},
      {"markers --chessboard 8by6" + out, "is not COLSxROWS"},
      {"markers --chessboard 8x6 --size 0.1" + out, "a chessboard takes --square"},
      {"markers --id 1 --square 0.03" + out, "--square is for --chessboard"},
      {"markers --id 1 --out /nonexistent-dir/x.pdf", "cannot write /nonexistent-dir/x.pdf"},
  };
  for (const auto& [args, message] : cases) {
    const Outcome o = RunOtslam(args);
    EXPECT_EQ(o.exit_code, 2) << args;
    EXPECT_THAT(o.output, HasSubstr(message)) << args;
  }
  EXPECT_FALSE(fs::exists(dir_ / "x.pdf"));
}

// The table row that starts with a photo's name ("" when there is none).
std::string LineFor(const std::string& output, const fs::path& photo) {
  std::istringstream lines(output);
  std::string line;
  while (std::getline(lines, line)) {
    if (line.rfind(photo.string() + " ", 0) == 0) return line;
  }
  return "";
}

class CliCalibrate : public CliMarkers {
 protected:
  // Photos of the thesis board through the thesis camera, and two that cannot be used.
  std::string WritePhotos(int count) {
    using namespace otslam::camera;
    const ChessboardPhotographer photographer(ThesisCamera(), DefaultChessboardSpec());
    std::mt19937 rng(3);
    std::string list;
    int i = 0;
    for (const BoardPose& pose : photographer.VariedPoses(count, 11)) {
      const fs::path file = dir_ / ("board" + std::to_string(++i) + ".png");
      cv::imwrite(file.string(), photographer.Photograph(pose, BoardLook{}, &rng));
      list += " " + file.string();
    }
    return list;
  }
};

TEST_F(CliCalibrate, CalibratesReportsBadPhotosAndWritesTheFile) {
  std::string photos = WritePhotos(12);
  cv::imwrite((dir_ / "blank.png").string(), cv::Mat(480, 640, CV_8UC1, cv::Scalar(128)));
  cv::imwrite((dir_ / "small.png").string(), cv::Mat(240, 320, CV_8UC1, cv::Scalar(128)));
  photos += " " + (dir_ / "blank.png").string() + " " + (dir_ / "small.png").string();
  const fs::path out = dir_ / "camera.yaml";
  const Outcome run =
      RunOtslam("calibrate --board 8x6 --square 0.025 --out " + out.string() + photos);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_THAT(LineFor(run.output, dir_ / "blank.png"),
              ::testing::MatchesRegex(".* 640x480 +- +not used: no chessboard of 8x6 inner "
                                      "corners found whole"));
  EXPECT_THAT(LineFor(run.output, dir_ / "small.png"),
              ::testing::MatchesRegex(".* 320x240 +- +not used: wrong size: 320x240, most "
                                      "photos are 640x480"));
  EXPECT_THAT(LineFor(run.output, dir_ / "board1.png"),
              ::testing::MatchesRegex(".* 640x480 +0\\.0[0-9]+"));
  EXPECT_THAT(run.output, HasSubstr("calibrated from 12 of 14 photos: RMS reprojection error 0.0"));
  EXPECT_THAT(run.output, HasSubstr("wrote " + out.string()));
  const otslam::camera::CameraModel fit = otslam::camera::LoadCameraModel(out);
  const otslam::camera::CameraModel truth = otslam::camera::ThesisCamera();
  EXPECT_EQ(fit.width, 640);
  EXPECT_NEAR(fit.fx, truth.fx, 1.5);
  EXPECT_NEAR(fit.fy, truth.fy, 1.5);
  EXPECT_NEAR(fit.cx, truth.cx, 1.5);
  EXPECT_NEAR(fit.cy, truth.cy, 1.5);
}

TEST_F(CliCalibrate, BadUsageExitsTwoWithAMessage) {
  const std::string photos = WritePhotos(3);
  const std::string out = " --out " + (dir_ / "camera.yaml").string();
  const std::pair<std::string, std::string> cases[] = {
      {"calibrate --board 8by6 --square 0.025" + out + photos, "is not COLSxROWS"},
      {"calibrate --board 8x6 --square 0" + out + photos, "square must be between"},
      {"calibrate --board 8x6 --square 0.025" + out, "photos is required"},
      {"calibrate --board 8x6 --square 0.025" + out + photos,
       "needs at least 10 usable photos of the chessboard and has 3"},
      {"calibrate --board 8x6 --square 0.025" + out + " " + (dir_ / "none.png").string(),
       "not used: no such file"},
  };
  for (const auto& [args, message] : cases) {
    const Outcome o = RunOtslam(args);
    EXPECT_EQ(o.exit_code, 2) << args << "\n" << o.output;
    EXPECT_THAT(o.output, HasSubstr(message)) << args;
  }
  EXPECT_FALSE(fs::exists(dir_ / "camera.yaml"));
}

}  // namespace
