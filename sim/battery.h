// The robot's battery: a state of charge that drains with the current drawn, and the voltage it
// gives the motors. The thesis saw its timing tables shift with the charge (full: a 0.5 s turn
// went as far as the 0.6 s row; nearly flat: as the 0.4 s row); the motors here see
// (V - driver drop) / (V_nominal - driver drop) of their nominal speed and force.
#pragma once

#include <string>

#include "sim/robot_model.h"

namespace otslam::sim {

// "full", "nominal", "low" or a number in [0, 1] to a state of charge; false with a reason
// otherwise.
bool ParseBatteryLevel(const std::string& text, const BatteryModel& model, double* level,
                       std::string* error);

class Battery {
 public:
  Battery(const BatteryModel& model, double driver_drop_v, double level);

  double level() const { return level_; }
  double Voltage() const;
  // Motor supply relative to the nominal level's (1 at nominal, > 1 when fuller), >= 0.
  double MotorFactor() const;
  // Draws `current_a` for `seconds` (the idle current is added here).
  void Drain(double current_a, double seconds);

 private:
  double VoltageAt(double level) const;

  BatteryModel model_;
  double driver_drop_v_;
  double level_;
};

}  // namespace otslam::sim
