#include "core/camera/calibration.h"

#include <charconv>

namespace otslam::camera {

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
  const bool ok = x != std::string::npos &&
                  std::from_chars(begin, begin + x, cols).ptr == begin + x && x > 0 &&
                  std::from_chars(begin + x + 1, end, rows).ptr == end && x + 1 < text.size();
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

}  // namespace otslam::camera
