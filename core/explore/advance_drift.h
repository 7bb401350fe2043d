// What the robot's straight motions really do to its heading, learned on the way: a side that
// runs slow or drags (a worn gearbox, a wheel rubbing on something) curves every advance toward
// it, and dead reckoning that assumes straight advances puts the next photo's prediction off by
// degrees, which chaining and the origin's gates then reject. Each sample is the change of the
// reference marker's facing error between two photos with only straight motions between them,
// over the signed distance driven (a backward move curves the other way); the rate is the median of
// the last samples' rates, so one mismatched chain does not move it.
#pragma once

#include <algorithm>
#include <cmath>
#include <deque>
#include <optional>
#include <vector>

namespace otslam::explore {

class AdvanceDrift {
 public:
  // Samples shorter than this say more about the markers' pose noise than about the motion.
  static constexpr double kMinDistanceM = 0.08;
  static constexpr size_t kMinSamples = 3;
  static constexpr size_t kKeptSamples = 9;
  // A heading change beyond this between two photos is a reference on another wall.
  static constexpr double kMaxTurnRad = 30.0 * M_PI / 180.0;

  // heading_change_rad: the second photo's heading minus the first's (counter-clockwise
  // positive); signed_distance_m: the advance table's distance, negative backward. Returns
  // whether the sample was long enough to keep.
  bool Add(double heading_change_rad, double signed_distance_m) {
    if (std::abs(signed_distance_m) < kMinDistanceM) return false;
    rates_.push_back(heading_change_rad / signed_distance_m);
    if (rates_.size() > kKeptSamples) rates_.pop_front();
    return true;
  }

  // Radians of heading gained per metre driven (positive: curves left); none until enough
  // samples.
  std::optional<double> RatePerM() const {
    if (rates_.size() < kMinSamples) return std::nullopt;
    std::vector<double> sorted(rates_.begin(), rates_.end());
    std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
    return sorted[sorted.size() / 2];
  }

  size_t samples() const { return rates_.size(); }

 private:
  std::deque<double> rates_;
};

}  // namespace otslam::explore
