#include "sim/battery.h"

#include <algorithm>
#include <cassert>
#include <charconv>

namespace otslam::sim {

bool ParseBatteryLevel(const std::string& text, const BatteryModel& model, double* level,
                       std::string* error) {
  if (text == "full") {
    *level = 1.0;
  } else if (text == "nominal") {
    *level = model.nominal_level;
  } else if (text == "low") {
    *level = model.low_level;
  } else {
    double value = 0.0;
    auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (ec != std::errc() || ptr != text.data() + text.size() || !(value >= 0.0 && value <= 1.0)) {
      if (error) {
        *error = "expected full, nominal, low or a state of charge from 0 to 1, got '" + text + "'";
      }
      return false;
    }
    *level = value;
  }
  return true;
}

Battery::Battery(const BatteryModel& model, double driver_drop_v, double level)
    : model_(model), driver_drop_v_(driver_drop_v), level_(level) {
  assert(level >= 0.0 && level <= 1.0);
}

double Battery::VoltageAt(double level) const {
  return model_.empty_v + (model_.full_v - model_.empty_v) * level;
}

double Battery::Voltage() const { return VoltageAt(level_); }

double Battery::MotorFactor() const {
  const double nominal = VoltageAt(model_.nominal_level) - driver_drop_v_;
  return std::max(0.0, Voltage() - driver_drop_v_) / nominal;
}

void Battery::Drain(double current_a, double seconds) {
  const double used_ah = (current_a + model_.idle_current_a) * seconds / 3600.0;
  level_ = std::max(0.0, level_ - used_ah / model_.capacity_ah);
}

}  // namespace otslam::sim
