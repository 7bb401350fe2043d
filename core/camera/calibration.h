// Camera calibration from photos of a printed chessboard (OpenCV's Zhang method): find the inner
// corners in each photo, refine them to sub-pixel accuracy, fit the pinhole camera with the
// 5-parameter distortion of camera_model.h, and say which photos could not be used and why.
// The thesis calibrated its camera this way: 37 photos of a board of 8x6 inner corners with
// 25 mm squares (thesis section 3.2).
#pragma once

#include <array>
#include <filesystem>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "core/camera/camera_model.h"

namespace otslam::camera {

// A chessboard as OpenCV counts it: inner corners (where four squares meet), not squares.
struct ChessboardSpec {
  int inner_cols = 8;       // corners across; the board has inner_cols + 1 squares
  int inner_rows = 6;       // corners down
  double square_m = 0.025;  // side of one square, metres

  // False with a reason for fewer than 2 corners either way, more than 100, or a square that is
  // not between 1 mm and 1 m.
  bool IsValid(std::string* error) const;
};
ChessboardSpec DefaultChessboardSpec();  // the thesis's board

// Reads "COLSxROWS" (inner corners, e.g. "8x6"). False with a message naming the text otherwise.
bool ParseBoardSize(const std::string& text, int* inner_cols, int* inner_rows, std::string* error);

struct CalibrationOptions {
  ChessboardSpec board;
  // Fewer usable photos than this is an error. Three fix the pinhole in theory; the five
  // distortion terms want many views of the board near the picture's edges and corners.
  int min_photos = 10;

  bool IsValid(std::string* error) const;  // valid board, min_photos >= 3
};
CalibrationOptions DefaultCalibrationOptions();

enum class PhotoStatus {
  kUsed,
  kUnreadable,  // missing, or not an image OpenCV can decode
  kWrongSize,   // not the size most of the photos have
  kNoBoard,     // the chessboard's corners were not all found
};

struct PhotoReport {
  std::filesystem::path file;
  PhotoStatus status = PhotoStatus::kUsed;
  std::string reason;         // why it was not used, for people; empty when used
  int width = 0, height = 0;  // pixels; 0 when unreadable
  double rms_px = 0.0;        // used photos: reprojection RMS of its corners after the fit
  bool high_error = false;    // used, but its error stands out (blur, a bent board)
};

struct CalibrationResult {
  std::vector<PhotoReport> photos;  // one per input, in input order
  int used = 0;
  std::string error;                    // empty when calibrated; otherwise why not, for people
  CameraModel model;                    // meaningful only when error is empty
  double rms_px = 0.0;                  // over every corner of every used photo
  std::array<double, 4> sigma_px = {};  // standard deviations of fx, fy, cx, cy
  double coverage = 0.0;  // share of the picture (in an 8x6 grid of cells) holding corners

  bool ok() const { return error.empty(); }
};

// Calibrates from the photo files. Bad photos are reported, never thrown; too few usable ones
// leave `error` set with how many are needed. Precondition: options.IsValid().
CalibrationResult CalibrateFromPhotos(const std::vector<std::filesystem::path>& files,
                                      const CalibrationOptions& options);

// The board's inner corners in an 8-bit grey photo, refined to sub-pixel accuracy, row by row
// (OpenCV's order). False when the board is not found whole.
bool FindChessboardCorners(const cv::Mat& grey, const ChessboardSpec& board,
                           std::vector<cv::Point2f>* corners);

}  // namespace otslam::camera
