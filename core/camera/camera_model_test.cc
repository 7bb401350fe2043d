#include "core/camera/camera_model.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <bit>
#include <cstdint>
#include <fstream>
#include <opencv2/calib3d.hpp>
#include <string>

#include "core/io/input_error.h"

namespace otslam::camera {
namespace {

// `name` in a folder of this test's own: ctest runs tests at once (CameraModel.BadFilesNameTheKey
// and MultiChannelMatricesAreRejected once wrote one file together and read each other's), and
// other checkouts on the machine may run the same tests.
std::filesystem::path ScratchFile(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("otslam_camera_" +
                    std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) +
                    "_" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  return dir / name;
}

TEST(CameraModel, ProjectMatchesOpenCV) {
  const CameraModel model = ThesisCamera();
  std::vector<cv::Point3d> points = {{0.1, -0.05, 0.5}, {-0.3, 0.2, 0.8}, {0.0, 0.0, 1.0}};
  std::vector<cv::Point2d> expected;
  cv::projectPoints(points, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), model.K(),
                    model.DistortionCoefficients(), expected);
  for (size_t i = 0; i < points.size(); ++i) {
    const Eigen::Vector2d px = model.Project({points[i].x, points[i].y, points[i].z});
    EXPECT_NEAR(px.x(), expected[i].x, 1e-9);
    EXPECT_NEAR(px.y(), expected[i].y, 1e-9);
  }
}

TEST(CameraModel, UndistortInvertsProject) {
  const CameraModel model = ThesisCamera();
  for (double x : {-0.4, 0.0, 0.35}) {
    for (double y : {-0.3, 0.1, 0.28}) {
      const Eigen::Vector2d ray = model.Undistort(model.Project({x, y, 1.0}));
      EXPECT_NEAR(ray.x(), x, 1e-9);
      EXPECT_NEAR(ray.y(), y, 1e-9);
    }
  }
}

TEST(CameraModel, UndistortOfManyPixelsGivesUndistortsValues) {
  // Pairs whose iterations end at different steps (the centre beside the folded bottom-right
  // corner, where they run longest), whole rows and an odd count (the last pixel alone): the
  // same bits as one pixel at a time.
  const CameraModel model = ThesisCamera();
  std::vector<Eigen::Vector2d> pixels = {{320, 240}, {639, 479}, {639, 479}, {320, 240}};
  for (int v : {0, 241, 479}) {
    for (int u = 0; u < model.width; u += 3) pixels.emplace_back(u, v);
  }
  pixels.emplace_back(637.5, 478.25);
  ASSERT_EQ(pixels.size() % 2, 1u);
  std::vector<Eigen::Vector2d> rays(pixels.size());
  model.Undistort(pixels, rays);
  for (size_t i = 0; i < pixels.size(); ++i) {
    const Eigen::Vector2d alone = model.Undistort(pixels[i]);
    // Bits, not values: the iteration diverges to NaN where the lens folds.
    EXPECT_EQ(std::bit_cast<std::uint64_t>(rays[i].x()), std::bit_cast<std::uint64_t>(alone.x()))
        << pixels[i].transpose();
    EXPECT_EQ(std::bit_cast<std::uint64_t>(rays[i].y()), std::bit_cast<std::uint64_t>(alone.y()))
        << pixels[i].transpose();
  }
}

TEST(CameraModel, ScaledKeepsTheSameRays) {
  const CameraModel model = ThesisCamera();
  const CameraModel big = model.ScaledTo(1280, 960);
  const Eigen::Vector3d p(0.1, 0.05, 0.7);
  const Eigen::Vector2d small_px = model.Project(p);
  const Eigen::Vector2d big_px = big.Project(p);
  EXPECT_NEAR((big_px.x() + 0.5) / 2 - 0.5, small_px.x(), 1e-9);
  EXPECT_NEAR((big_px.y() + 0.5) / 2 - 0.5, small_px.y(), 1e-9);
}

TEST(CameraModel, SaveLoadRoundTrip) {
  const auto file = ScratchFile("otslam_camera_test.yaml");
  const CameraModel model = ThesisCamera();
  SaveCameraModel(file, model);
  const CameraModel loaded = LoadCameraModel(file);
  EXPECT_EQ(loaded.width, 640);
  EXPECT_EQ(loaded.height, 480);
  EXPECT_DOUBLE_EQ(loaded.fx, model.fx);
  EXPECT_DOUBLE_EQ(loaded.cy, model.cy);
  EXPECT_EQ(loaded.distortion, model.distortion);
  std::filesystem::remove_all(file.parent_path());
}

// The message LoadCameraModel gives for a file of `text`.
std::string LoadError(const std::string& text) {
  const auto file = ScratchFile("otslam_camera_bad.yaml");
  std::ofstream(file) << text;
  std::string message = "no error";
  try {
    LoadCameraModel(file);
  } catch (const io::InputError& e) {
    message = e.what();
  }
  std::filesystem::remove_all(file.parent_path());
  return message;
}

TEST(CameraModel, BadFilesNameTheKey) {
  EXPECT_THAT(LoadError("%YAML:1.0\nimage_width: 640\nimage_height: 480\n"),
              ::testing::HasSubstr("field 'camera_matrix': missing (it is required)"));
  EXPECT_THROW(LoadCameraModel("/nonexistent/camera.yaml"), io::InputError);
}

// A matrix of three-channel elements ("dt: 3d") once passed the 3x3 check and was read as if
// its elements were numbers.
TEST(CameraModel, MultiChannelMatricesAreRejected) {
  std::string data = "300";  // 3x3 elements of 3 numbers each
  for (int i = 1; i < 27; ++i) data += ", 300";
  EXPECT_THAT(LoadError("%YAML:1.0\nimage_width: 640\nimage_height: 480\n"
                        "camera_matrix: !!opencv-matrix {rows: 3, cols: 3, dt: \"3d\", data: [" +
                        data +
                        "]}\ndistortion_coefficients: !!opencv-matrix {rows: 1, cols: 5, dt: d, "
                        "data: [0, 0, 0, 0, 0]}\n"),
              ::testing::HasSubstr("field 'camera_matrix.dt': expected one of u, c, w, s, i, f, "
                                   "d, got '3d'"));
}

// yaml-cpp reports a syntax error where it notices it: the unclosed list at the end of the file.
TEST(CameraModel, ParseErrorsNameTheLine) {
  EXPECT_THAT(LoadError("%YAML:1.0\nimage_width: 640\ncamera_matrix: [1, 2\n"),
              ::testing::EndsWith(
                  "otslam_camera_bad.yaml:4: not valid YAML: end of sequence flow not found"));
}

// What OpenCV's calibration sample writes beside the calibration (and with four coefficients,
// in a column, as float) loads; what the file says must not be silently dropped.
TEST(CameraModel, ReadsOpenCvCalibrationFiles) {
  const std::string opencv_sample =
      "%YAML:1.0\n---\ncalibration_time: \"Sun 13 Dec 2026\"\nnr_of_frames: 37\n"
      "image_width: 640\nimage_height: 480\nflags: 0\n"
      "camera_matrix: !!opencv-matrix\n   rows: 3\n   cols: 3\n   dt: f\n"
      "   data: [ 5.9503e+02, 0., 3.112e+02, 0., 5.9944e+02, 2.3744e+02, 0., 0., 1. ]\n"
      "distortion_coefficients: !!opencv-matrix\n   rows: 4\n   cols: 1\n   dt: d\n"
      "   data: [ 3.866e-02, 2.162e-01, -3.78e-03, -4.5e-04 ]\n"
      "avg_reprojection_error: 2.1e-01\n";
  EXPECT_EQ(LoadError(opencv_sample), "no error");
  std::string skewed = opencv_sample;
  skewed.replace(skewed.find("5.9503e+02, 0."), 14, "5.9503e+02, 3.");
  EXPECT_THAT(LoadError(skewed),
              ::testing::HasSubstr("otslam_camera_bad.yaml:8: field 'camera_matrix': expected a "
                                   "pinhole camera matrix [fx 0 cx, 0 fy cy, 0 0 1]"));
  std::string short_data = opencv_sample;
  short_data.replace(short_data.find("-4.5e-04"), 8, "");
  EXPECT_THAT(LoadError(short_data),
              ::testing::HasSubstr("field 'distortion_coefficients.data': expected rows x cols = "
                                   "4 numbers, got 3"));
}

TEST(CameraModel, IsValidExplains) {
  CameraModel model = ThesisCamera();
  model.fx = -1;
  std::string why;
  EXPECT_FALSE(model.IsValid(&why));
  EXPECT_EQ(why, "focal lengths must be positive");
  EXPECT_TRUE(ThesisCamera().IsValid(&why));
}

}  // namespace
}  // namespace otslam::camera
