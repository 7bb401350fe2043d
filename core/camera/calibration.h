// Camera calibration from photos of a printed chessboard (OpenCV's Zhang method): find the inner
// corners in each photo, refine them to sub-pixel accuracy, fit the pinhole camera with the
// 5-parameter distortion of camera_model.h, and say which photos could not be used and why.
// The thesis calibrated its camera this way: 37 photos of a board of 8x6 inner corners with
// 25 mm squares (thesis section 3.2).
#pragma once

#include <string>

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

}  // namespace otslam::camera
