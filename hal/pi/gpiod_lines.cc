#include "hal/pi/gpiod_lines.h"

#include <algorithm>
#include <exception>
#include <gpiod.hpp>

namespace otslam::pi {
namespace {

hal::Status DeviceError(const std::string& what, const std::exception& e) {
  return hal::Status(hal::StatusCode::kDeviceError, what + ": " + e.what());
}

}  // namespace

GpiodLines::GpiodLines(std::unique_ptr<gpiod::chip> chip, const MonotonicClock& clock)
    : chip_(std::move(chip)), clock_(clock) {}

GpiodLines::~GpiodLines() {
  for (auto& [offset, line] : lines_) {
    try {
      line->release();
    } catch (const std::exception&) {
      // Released by the kernel when the process ends anyway.
    }
  }
}

hal::Result<std::unique_ptr<GpiodLines>> GpiodLines::Open(const std::string& chip_name,
                                                          const GpioRequest& request,
                                                          const MonotonicClock& clock) {
  std::unique_ptr<GpiodLines> lines;
  try {
    lines.reset(new GpiodLines(std::make_unique<gpiod::chip>(chip_name), clock));
  } catch (const std::exception& e) {
    return hal::Status(hal::StatusCode::kUnavailable,
                       "gpio chip '" + chip_name + "': " + e.what() +
                           " (is this a Raspberry Pi, and is the user in group gpio?)");
  }
  auto add = [&](int offset, int type) -> hal::Status {
    try {
      auto line = std::make_unique<gpiod::line>(lines->chip_->get_line(offset));
      gpiod::line_request config{request.consumer, type, 0};
      if (std::count(request.active_low.begin(), request.active_low.end(), offset) != 0) {
        config.flags |= gpiod::line_request::FLAG_ACTIVE_LOW;
      }
      line->request(config, 0);
      lines->lines_[offset] = std::move(line);
      return {};
    } catch (const std::exception& e) {
      return hal::Status(hal::StatusCode::kUnavailable, "gpio line " + std::to_string(offset) +
                                                            " of '" + chip_name + "': " + e.what());
    }
  };
  for (int offset : request.outputs) {
    if (hal::Status s = add(offset, gpiod::line_request::DIRECTION_OUTPUT); !s.ok()) return s;
  }
  for (int offset : request.edge_inputs) {
    if (hal::Status s = add(offset, gpiod::line_request::EVENT_BOTH_EDGES); !s.ok()) return s;
  }
  return lines;
}

hal::Result<gpiod::line*> GpiodLines::Find(int offset) {
  auto it = lines_.find(offset);
  if (it == lines_.end()) {
    return hal::Status(hal::StatusCode::kDeviceError,
                       "gpio line " + std::to_string(offset) + " was not requested");
  }
  return it->second.get();
}

hal::Status GpiodLines::Write(int offset, bool value) {
  auto line = Find(offset);
  if (!line.ok()) return line.status();
  try {
    std::lock_guard lock(write_mutex_);
    (*line)->set_value(value ? 1 : 0);
    return {};
  } catch (const std::exception& e) {
    return DeviceError("gpio line " + std::to_string(offset) + " write", e);
  }
}

hal::Result<bool> GpiodLines::Read(int offset) {
  auto line = Find(offset);
  if (!line.ok()) return line.status();
  try {
    return (*line)->get_value() != 0;
  } catch (const std::exception& e) {
    return DeviceError("gpio line " + std::to_string(offset) + " read", e);
  }
}

hal::Result<std::optional<EdgeEvent>> GpiodLines::WaitEdge(int offset, hal::Duration timeout) {
  auto line = Find(offset);
  if (!line.ok()) return line.status();
  try {
    if (!(*line)->event_wait(timeout)) return std::optional<EdgeEvent>();
    const gpiod::line_event event = (*line)->event_read();
    return std::optional<EdgeEvent>(EdgeEvent{event.event_type == gpiod::line_event::RISING_EDGE,
                                              clock_.FromMonotonic(event.timestamp)});
  } catch (const std::exception& e) {
    return DeviceError("gpio line " + std::to_string(offset) + " events", e);
  }
}

}  // namespace otslam::pi
