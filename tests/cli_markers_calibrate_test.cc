// `otslam markers` and `otslam calibrate` as a user runs them: the files they write, what they
// print, and their exit codes for bad usage.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <string>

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
      {"markers --id 1 --out /nonexistent-dir/x.pdf", "cannot write /nonexistent-dir/x.pdf"},
  };
  for (const auto& [args, message] : cases) {
    const Outcome o = RunOtslam(args);
    EXPECT_EQ(o.exit_code, 2) << args;
    EXPECT_THAT(o.output, HasSubstr(message)) << args;
  }
  EXPECT_FALSE(fs::exists(dir_ / "x.pdf"));
}

}  // namespace
