// The real GPIO: lines of one chip through libgpiod 1.6 (the kernel's character device, v1
// API, as on Debian 12 and Raspberry Pi OS bookworm). Every line the backend uses is requested
// once at start, outputs low, the echo input for both-edge events; the kernel releases them
// when the process ends. Compiled everywhere, only run on the Pi.
#pragma once

#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "hal/pi/gpio.h"
#include "hal/pi/monotonic_clock.h"

namespace gpiod {
class chip;
class line;
}  // namespace gpiod

namespace otslam::pi {

struct GpioRequest {
  std::vector<int> outputs;      // requested as outputs, initially (logically) low
  std::vector<int> edge_inputs;  // requested as inputs with both-edge events
  std::vector<int> active_low;   // lines whose logical level is inverted
  std::string consumer = "otslam";
};

class GpiodLines : public Gpio {
 public:
  // `chip`: a name ("gpiochip0"), a path or a label. kUnavailable when the chip or a line
  // cannot be had (not a Pi, no permission: add the user to group gpio, line busy).
  static hal::Result<std::unique_ptr<GpiodLines>> Open(const std::string& chip,
                                                       const GpioRequest& request,
                                                       const MonotonicClock& clock);
  ~GpiodLines() override;

  hal::Status Write(int line, bool value) override;
  hal::Result<bool> Read(int line) override;
  hal::Result<std::optional<EdgeEvent>> WaitEdge(int line, hal::Duration timeout) override;

 private:
  GpiodLines(std::unique_ptr<gpiod::chip> chip, const MonotonicClock& clock);
  hal::Result<gpiod::line*> Find(int line);

  std::unique_ptr<gpiod::chip> chip_;
  std::map<int, std::unique_ptr<gpiod::line>> lines_;
  const MonotonicClock& clock_;
  std::mutex write_mutex_;
};

}  // namespace otslam::pi
