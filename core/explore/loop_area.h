// The area a path encloses, for the exploration's end condition: four evasions and the origin
// seen again close the loop round the arena only when the robot's path went round something
// (phantom obstacles can make it evade four times on the spot, or to and fro along one wall).
// The path is closed back to its first point; the shoelace formula, kept as a running sum.
#ifndef OTSLAM_CORE_EXPLORE_LOOP_AREA_H_
#define OTSLAM_CORE_EXPLORE_LOOP_AREA_H_

#include <cmath>
#include <optional>

namespace otslam::explore {

class LoopArea {
 public:
  // A point of the path (metres, on the floor).
  void Add(double x, double y) {
    if (!first_) {
      first_ = {x, y};
    } else {
      twice_area_ += last_x_ * y - x * last_y_;
    }
    last_x_ = x;
    last_y_ = y;
  }

  // Square metres enclosed by the path so far and the segment back to its first point.
  double Enclosed() const {
    if (!first_) return 0.0;
    const double closing = last_x_ * first_->second - first_->first * last_y_;
    return 0.5 * std::abs(twice_area_ + closing);
  }

 private:
  std::optional<std::pair<double, double>> first_;
  double last_x_ = 0.0, last_y_ = 0.0;
  double twice_area_ = 0.0;
};

}  // namespace otslam::explore

#endif  // OTSLAM_CORE_EXPLORE_LOOP_AREA_H_
