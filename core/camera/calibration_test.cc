// Calibration on photos rendered through a known camera (the thesis's K and distortion): the
// fit must give back that camera, and bad photos must be reported by name with the reason.
#include "core/camera/calibration.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/camera/chessboard_photos.h"

namespace otslam::camera {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

constexpr int kPhotos = 15;

// Where the board's inner corners are in the picture, truly, for a pose.
std::vector<cv::Point2f> TrueCorners(const CameraModel& camera, const BoardPose& pose) {
  const ChessboardSpec board = DefaultChessboardSpec();
  std::vector<cv::Point2f> corners;
  for (int r = 0; r < board.inner_rows; ++r) {
    for (int c = 0; c < board.inner_cols; ++c) {
      const Eigen::Vector2d px =
          camera.Project(pose.R * Eigen::Vector3d(c, r, 0) * board.square_m + pose.t);
      corners.emplace_back(static_cast<float>(px.x()), static_cast<float>(px.y()));
    }
  }
  return corners;
}

// How far the lens moves each pixel from where the pinhole alone would put it.
Eigen::Vector2d DistortionShift(const CameraModel& camera, const Eigen::Vector2d& pixel) {
  const Eigen::Vector2d ray = camera.Undistort(pixel);
  return pixel - Eigen::Vector2d(camera.fx * ray.x() + camera.cx, camera.fy * ray.y() + camera.cy);
}

// Largest difference, over a grid of the picture within `hull` (the part the photos' corners
// cover: outside it a fit extrapolates), between the distortion shifts of the true camera and
// the fitted one, in pixels. Each side uses its own pinhole, so this measures the lens alone.
double MaxDistortionDifference(const CameraModel& truth, const CameraModel& fitted,
                               const std::vector<cv::Point2f>& hull) {
  double worst = 0;
  for (int r = 0; r <= 48; ++r) {
    for (int c = 0; c <= 64; ++c) {
      const Eigen::Vector2d pixel(c * (truth.width - 1) / 64.0, r * (truth.height - 1) / 48.0);
      if (cv::pointPolygonTest(hull, cv::Point2f(pixel.x(), pixel.y()), false) < 0) continue;
      worst =
          std::max(worst, (DistortionShift(fitted, pixel) - DistortionShift(truth, pixel)).norm());
    }
  }
  return worst;
}

class Calibration : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new fs::path(fs::temp_directory_path() /
                        ("otslam_calibration_test_" + std::to_string(getpid())));
    fs::create_directories(*dir_);
    const ChessboardPhotographer photographer(ThesisCamera(), DefaultChessboardSpec());
    std::mt19937 rng(7);
    files_ = new std::vector<fs::path>;
    std::vector<cv::Point2f> all_corners;
    int i = 0;
    for (const BoardPose& pose : photographer.VariedPoses(kPhotos, 2022)) {
      files_->push_back(*dir_ / ("board" + std::to_string(++i) + ".png"));
      cv::imwrite(files_->back().string(), photographer.Photograph(pose, BoardLook{}, &rng));
      for (const cv::Point2f& p : TrueCorners(ThesisCamera(), pose)) all_corners.push_back(p);
    }
    hull_ = new std::vector<cv::Point2f>;
    cv::convexHull(all_corners, *hull_);
  }
  static void TearDownTestSuite() {
    fs::remove_all(*dir_);
    delete dir_;
    delete files_;
    delete hull_;
  }
  static fs::path* dir_;
  static std::vector<fs::path>* files_;
  static std::vector<cv::Point2f>* hull_;  // of the true corners in every photo
};
fs::path* Calibration::dir_ = nullptr;
std::vector<fs::path>* Calibration::files_ = nullptr;
std::vector<cv::Point2f>* Calibration::hull_ = nullptr;

TEST(ChessboardPhotographer, CornersAreFoundWhereTheCameraPutsThem) {
  const CameraModel camera = ThesisCamera();
  const ChessboardPhotographer photographer(camera, DefaultChessboardSpec());
  std::mt19937 rng(1);
  std::vector<double> errors;
  for (const BoardPose& pose : photographer.VariedPoses(3, 5)) {
    std::vector<cv::Point2f> found;
    ASSERT_TRUE(FindChessboardCorners(photographer.Photograph(pose, BoardLook{}, &rng),
                                      DefaultChessboardSpec(), &found));
    const std::vector<cv::Point2f> truth = TrueCorners(camera, pose);
    // OpenCV may number the corners from the other end.
    const bool reversed =
        cv::norm(found.front() - truth.back()) < cv::norm(found.front() - truth.front());
    for (size_t i = 0; i < truth.size(); ++i) {
      errors.push_back(cv::norm(found[reversed ? truth.size() - 1 - i : i] - truth[i]));
    }
  }
  std::sort(errors.begin(), errors.end());
  EXPECT_LT(errors[errors.size() / 2], 0.05);
  EXPECT_LT(errors.back(), 0.2);
}

TEST_F(Calibration, RecoversTheCameraThatTookThePhotos) {
  const CalibrationResult result = CalibrateFromPhotos(*files_, DefaultCalibrationOptions());
  ASSERT_TRUE(result.ok()) << result.error;
  EXPECT_EQ(result.used, kPhotos);
  const CameraModel truth = ThesisCamera();
  const CameraModel& fit = result.model;
  EXPECT_EQ(fit.width, 640);
  EXPECT_EQ(fit.height, 480);
  // Within a pixel (0.17 % of f), and within three of the fit's own standard deviations.
  const double errors[4] = {fit.fx - truth.fx, fit.fy - truth.fy, fit.cx - truth.cx,
                            fit.cy - truth.cy};
  const char* names[4] = {"fx", "fy", "cx", "cy"};
  for (int i = 0; i < 4; ++i) {
    EXPECT_LT(std::abs(errors[i]), 1.0) << names[i];
    EXPECT_LT(std::abs(errors[i]), 3 * result.sigma_px[i]) << names[i];
    EXPECT_LT(result.sigma_px[i], 0.6) << names[i];
  }
  // The thesis lens moves the picture's corners by about 10 px; the fit gets that to 0.25 px.
  const double difference = MaxDistortionDifference(truth, fit, *hull_);
  EXPECT_LT(difference, 0.25);
  EXPECT_LT(result.rms_px, 0.1);
  EXPECT_GT(result.coverage, 0.6);
  for (const PhotoReport& photo : result.photos) {
    EXPECT_EQ(photo.status, PhotoStatus::kUsed) << photo.file << ": " << photo.reason;
    EXPECT_LT(photo.rms_px, 0.15) << photo.file;
    EXPECT_FALSE(photo.high_error) << photo.file;
  }
  std::printf(
      "fit fx %.3f fy %.3f cx %.3f cy %.3f d %.5f %.5f %.5f %.5f %.5f rms %.4f px, "
      "sigma %.3f %.3f %.3f %.3f, max distortion difference %.3f px\n",
      fit.fx, fit.fy, fit.cx, fit.cy, fit.distortion[0], fit.distortion[1], fit.distortion[2],
      fit.distortion[3], fit.distortion[4], result.rms_px, result.sigma_px[0], result.sigma_px[1],
      result.sigma_px[2], result.sigma_px[3], difference);
}

TEST_F(Calibration, ReportsEveryUnusablePhotoByNameAndWhy) {
  std::vector<fs::path> files = *files_;
  const fs::path blank = *dir_ / "blank.png", small = *dir_ / "small.png",
                 text = *dir_ / "notes.png", missing = *dir_ / "missing.png";
  cv::imwrite(blank.string(), cv::Mat(480, 640, CV_8UC1, cv::Scalar(128)));
  cv::Mat half;
  cv::resize(cv::imread(files[0].string(), cv::IMREAD_GRAYSCALE), half, {320, 240}, 0, 0,
             cv::INTER_AREA);
  cv::imwrite(small.string(), half);
  std::ofstream(text) << "not a picture\n";
  files.insert(files.begin() + 3, {blank, small, text, missing});

  const CalibrationResult result = CalibrateFromPhotos(files, DefaultCalibrationOptions());
  ASSERT_TRUE(result.ok()) << result.error;
  EXPECT_EQ(result.used, kPhotos);
  ASSERT_EQ(result.photos.size(), files.size());
  const PhotoReport* by_name[4] = {&result.photos[3], &result.photos[4], &result.photos[5],
                                   &result.photos[6]};
  EXPECT_EQ(by_name[0]->file, blank);
  EXPECT_EQ(by_name[0]->status, PhotoStatus::kNoBoard);
  EXPECT_THAT(by_name[0]->reason, HasSubstr("no chessboard of 8x6 inner corners"));
  EXPECT_EQ(by_name[1]->file, small);
  EXPECT_EQ(by_name[1]->status, PhotoStatus::kWrongSize);
  EXPECT_EQ(by_name[1]->reason, "wrong size: 320x240, most photos are 640x480");
  EXPECT_EQ(by_name[2]->file, text);
  EXPECT_EQ(by_name[2]->status, PhotoStatus::kUnreadable);
  EXPECT_EQ(by_name[2]->reason, "not an image OpenCV can read");
  EXPECT_EQ(by_name[3]->file, missing);
  EXPECT_EQ(by_name[3]->reason, "no such file");
  for (size_t i : {size_t{0}, size_t{7}, files.size() - 1}) {
    EXPECT_EQ(result.photos[i].status, PhotoStatus::kUsed) << result.photos[i].file;
  }
}

TEST_F(Calibration, APhotoThroughAnotherLensStandsOut) {
  CameraModel other = ThesisCamera();
  other.fx *= 1.1;
  other.fy *= 1.1;
  other.distortion = {-0.3, 0.1, 0.0, 0.0, 0.0};
  const ChessboardPhotographer photographer(other, DefaultChessboardSpec());
  std::mt19937 rng(9);
  std::vector<fs::path> files = *files_;
  files.push_back(*dir_ / "other_lens.png");
  cv::imwrite(files.back().string(),
              photographer.Photograph(photographer.VariedPoses(1, 4)[0], BoardLook{}, &rng));
  const CalibrationResult result = CalibrateFromPhotos(files, DefaultCalibrationOptions());
  ASSERT_TRUE(result.ok()) << result.error;
  for (const PhotoReport& photo : result.photos) {
    EXPECT_EQ(photo.high_error, photo.file == files.back())
        << photo.file << " rms " << photo.rms_px;
  }
}

TEST_F(Calibration, TooFewUsablePhotosSaysHowManyAreNeeded) {
  const std::vector<fs::path> few(files_->begin(), files_->begin() + 4);
  const CalibrationResult result = CalibrateFromPhotos(few, DefaultCalibrationOptions());
  EXPECT_FALSE(result.ok());
  EXPECT_EQ(result.used, 4);
  EXPECT_THAT(result.error, HasSubstr("needs at least 10 usable photos"));
  EXPECT_THAT(result.error, HasSubstr("has 4"));
}

TEST(ChessboardSpec, ParsesBoardSizes) {
  int cols = 0, rows = 0;
  std::string error;
  ASSERT_TRUE(ParseBoardSize("8x6", &cols, &rows, &error));
  EXPECT_EQ(cols, 8);
  EXPECT_EQ(rows, 6);
  for (const char* bad : {"8", "8x", "x6", "8x6x", "8,6", "1x6", "ax6", "8 x 6", ""}) {
    EXPECT_FALSE(ParseBoardSize(bad, &cols, &rows, &error)) << bad;
    EXPECT_THAT(error, HasSubstr("is not COLSxROWS")) << bad;
  }
  ChessboardSpec board;
  board.square_m = 0;
  EXPECT_FALSE(board.IsValid(&error));
  EXPECT_TRUE(DefaultChessboardSpec().IsValid(&error));
}

}  // namespace
}  // namespace otslam::camera
