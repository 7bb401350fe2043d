#include "core/camera/calibration.h"

#include <algorithm>
#include <cassert>
#include <cfloat>
#include <charconv>
#include <cmath>
#include <map>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgcodecs.hpp>  // cv::IMREAD_GRAYSCALE
#include <opencv2/imgproc.hpp>

#include "core/io/image_file.h"
#include "core/util/log.h"

namespace otslam::camera {
namespace {

// A used photo's error stands out when it exceeds both this many times the median and a
// fraction of a pixel that good photos stay well under.
constexpr double kHighErrorFactor = 3.0;
constexpr double kHighErrorFloorPx = 0.5;
constexpr int kCoverageCols = 8, kCoverageRows = 6;

std::string SizeText(int width, int height) {
  return std::to_string(width) + "x" + std::to_string(height);
}

// The photos' common size: the most frequent among the readable ones (the first on a tie).
cv::Size CommonSize(const std::vector<PhotoReport>& photos) {
  std::map<std::pair<int, int>, int> counts;
  cv::Size best;
  int best_count = 0;
  for (const PhotoReport& photo : photos) {
    if (photo.status == PhotoStatus::kUnreadable) continue;
    const int count = ++counts[{photo.width, photo.height}];
    if (count > best_count) best_count = count, best = {photo.width, photo.height};
  }
  return best;
}

double Median(std::vector<double> values) {
  assert(!values.empty());
  std::nth_element(values.begin(), values.begin() + values.size() / 2, values.end());
  return values[values.size() / 2];
}

double Coverage(const std::vector<std::vector<cv::Point2f>>& corners, cv::Size size) {
  std::vector<bool> hit(kCoverageCols * kCoverageRows, false);
  for (const auto& photo : corners) {
    for (const cv::Point2f& p : photo) {
      const int col =
          std::clamp(static_cast<int>(p.x * kCoverageCols / size.width), 0, kCoverageCols - 1);
      const int row =
          std::clamp(static_cast<int>(p.y * kCoverageRows / size.height), 0, kCoverageRows - 1);
      hit[row * kCoverageCols + col] = true;
    }
  }
  return static_cast<double>(std::count(hit.begin(), hit.end(), true)) / hit.size();
}

}  // namespace

bool ChessboardSpec::IsValid(std::string* error) const {
  auto fail = [&](const std::string& why) {
    if (error) *error = why;
    return false;
  };
  if (inner_cols < 2 || inner_rows < 2 || inner_cols > 100 || inner_rows > 100) {
    return fail("a chessboard needs 2 to 100 inner corners each way");
  }
  if (!(square_m >= 0.001 && square_m <= 1.0)) {
    return fail("the chessboard's square must be between 0.001 and 1 m");
  }
  return true;
}

ChessboardSpec DefaultChessboardSpec() { return ChessboardSpec{}; }

bool ParseBoardSize(const std::string& text, int* inner_cols, int* inner_rows, std::string* error) {
  const size_t x = text.find_first_of("xX");
  int cols = 0, rows = 0;
  const char* begin = text.data();
  const char* end = begin + text.size();
  const bool ok = x != std::string::npos && x > 0 && x + 1 < text.size() &&
                  std::from_chars(begin, begin + x, cols).ptr == begin + x &&
                  std::from_chars(begin + x + 1, end, rows).ptr == end;
  if (!ok || cols < 2 || rows < 2) {
    if (error) {
      *error = "board size '" + text +
               "' is not COLSxROWS, the inner corners across and down, e.g. 8x6 (a board of "
               "9x7 squares)";
    }
    return false;
  }
  *inner_cols = cols;
  *inner_rows = rows;
  return true;
}

bool CalibrationOptions::IsValid(std::string* error) const {
  if (!board.IsValid(error)) return false;
  if (min_photos < 3) {
    if (error) *error = "at least 3 photos are needed to calibrate";
    return false;
  }
  return true;
}

CalibrationOptions DefaultCalibrationOptions() { return CalibrationOptions{}; }

bool FindChessboardCorners(const cv::Mat& grey, const ChessboardSpec& board,
                           std::vector<cv::Point2f>* corners) {
  assert(grey.type() == CV_8UC1);
  const cv::Size pattern(board.inner_cols, board.inner_rows);
  if (!cv::findChessboardCorners(
          grey, pattern, *corners,
          cv::CALIB_CB_ADAPTIVE_THRESH | cv::CALIB_CB_NORMALIZE_IMAGE | cv::CALIB_CB_FAST_CHECK)) {
    return false;
  }
  // The refinement window must stay inside the squares around each corner: a third of the
  // shortest distance to a neighbouring corner, within OpenCV's usual 11 px.
  double spacing = 1e9;
  for (int r = 0; r < board.inner_rows; ++r) {
    for (int c = 0; c < board.inner_cols; ++c) {
      const cv::Point2f& p = (*corners)[r * board.inner_cols + c];
      if (c + 1 < board.inner_cols) {
        spacing = std::min(spacing, cv::norm(p - (*corners)[r * board.inner_cols + c + 1]));
      }
      if (r + 1 < board.inner_rows) {
        spacing = std::min(spacing, cv::norm(p - (*corners)[(r + 1) * board.inner_cols + c]));
      }
    }
  }
  const int half = std::clamp(static_cast<int>(spacing / 3), 2, 11);
  cv::cornerSubPix(grey, *corners, {half, half}, {-1, -1},
                   {cv::TermCriteria::EPS + cv::TermCriteria::COUNT, 100, 1e-4});
  return true;
}

CalibrationResult CalibrateFromPhotos(const std::vector<std::filesystem::path>& files,
                                      const CalibrationOptions& options) {
  assert(options.IsValid(nullptr));
  CalibrationResult result;
  std::vector<std::vector<cv::Point2f>> found(files.size());
  for (size_t i = 0; i < files.size(); ++i) {
    PhotoReport& photo = result.photos.emplace_back();
    photo.file = files[i];
    std::error_code ec;
    if (!std::filesystem::is_regular_file(files[i], ec)) {
      photo.status = PhotoStatus::kUnreadable;
      photo.reason = std::filesystem::exists(files[i], ec) ? "not a file" : "no such file";
      continue;
    }
    const cv::Mat grey = io::ReadImage(files[i], cv::IMREAD_GRAYSCALE);
    if (grey.empty()) {
      photo.status = PhotoStatus::kUnreadable;
      photo.reason = "not an image OpenCV can read";
      continue;
    }
    photo.width = grey.cols;
    photo.height = grey.rows;
    if (!FindChessboardCorners(grey, options.board, &found[i])) {
      photo.status = PhotoStatus::kNoBoard;
      photo.reason = "no chessboard of " +
                     SizeText(options.board.inner_cols, options.board.inner_rows) +
                     " inner corners found whole";
    }
    LOG_DEBUG("calibrate: " << files[i].string() << ": " << SizeText(grey.cols, grey.rows)
                            << (photo.reason.empty() ? ", board found" : ", " + photo.reason));
  }

  // Photos of another size than most are from another camera mode: reported, never mixed in.
  const cv::Size size = CommonSize(result.photos);
  std::vector<std::vector<cv::Point2f>> image_points;
  std::vector<size_t> used;
  for (size_t i = 0; i < files.size(); ++i) {
    PhotoReport& photo = result.photos[i];
    if (photo.status == PhotoStatus::kUnreadable) continue;
    if (photo.width != size.width || photo.height != size.height) {
      photo.status = PhotoStatus::kWrongSize;
      photo.reason = "wrong size: " + SizeText(photo.width, photo.height) + ", most photos are " +
                     SizeText(size.width, size.height);
      continue;
    }
    if (photo.status == PhotoStatus::kUsed) {
      image_points.push_back(found[i]);
      used.push_back(i);
    }
  }
  result.used = static_cast<int>(used.size());
  if (result.used < options.min_photos) {
    result.error = "calibration needs at least " + std::to_string(options.min_photos) +
                   " usable photos of the chessboard and has " + std::to_string(result.used) +
                   "; take more, tilted and spread over the whole picture";
    return result;
  }

  std::vector<cv::Point3f> board_points;
  for (int r = 0; r < options.board.inner_rows; ++r) {
    for (int c = 0; c < options.board.inner_cols; ++c) {
      board_points.emplace_back(static_cast<float>(c * options.board.square_m),
                                static_cast<float>(r * options.board.square_m), 0.0f);
    }
  }
  const std::vector<std::vector<cv::Point3f>> object_points(used.size(), board_points);
  cv::Mat k, d, sigma_intrinsics, sigma_extrinsics, per_view;
  std::vector<cv::Mat> rvecs, tvecs;
  result.rms_px = cv::calibrateCamera(
      object_points, image_points, size, k, d, rvecs, tvecs, sigma_intrinsics, sigma_extrinsics,
      per_view, 0, {cv::TermCriteria::COUNT + cv::TermCriteria::EPS, 100, DBL_EPSILON});

  result.model.width = size.width;
  result.model.height = size.height;
  result.model.fx = k.at<double>(0, 0);
  result.model.fy = k.at<double>(1, 1);
  result.model.cx = k.at<double>(0, 2);
  result.model.cy = k.at<double>(1, 2);
  for (int i = 0; i < 5; ++i) result.model.distortion[i] = d.at<double>(i);
  for (int i = 0; i < 4; ++i) result.sigma_px[i] = sigma_intrinsics.at<double>(i);
  std::vector<double> errors;
  for (size_t j = 0; j < used.size(); ++j) {
    result.photos[used[j]].rms_px = per_view.at<double>(static_cast<int>(j));
    errors.push_back(result.photos[used[j]].rms_px);
  }
  const double median = Median(errors);
  for (size_t i : used) {
    PhotoReport& photo = result.photos[i];
    photo.high_error = photo.rms_px > kHighErrorFactor * median && photo.rms_px > kHighErrorFloorPx;
  }
  result.coverage = Coverage(image_points, size);
  std::string why;
  if (!result.model.IsValid(&why)) result.error = "the fit failed: " + why;
  return result;
}

}  // namespace otslam::camera
