// Speed control of the DC motors: the motor board's enable lines are plain GPIOs, so a duty
// between 0 and 1 is made in software, as the vendor does (100 Hz). One thread owns the enable
// lines while any duty is fractional; full and zero duty are written once and need no thread.
#pragma once

#include <condition_variable>
#include <mutex>
#include <thread>
#include <vector>

#include "hal/pi/gpio.h"

namespace otslam::pi {

struct PwmChannel {
  int line = 0;
  double duty = 0.0;  // in [0, 1]
};

// One period starting at `start`: lines with duty > 0 go high at `start` and low after
// duty * period (duty 1 stays high); returns at start + period.
hal::Status RunPwmPeriod(Gpio& gpio, hal::Clock& clock, const std::vector<PwmChannel>& channels,
                         hal::Duration period, hal::Timestamp start);

class SoftwarePwm {
 public:
  // `clock` paces the periods (a real clock: the thread runs freely).
  SoftwarePwm(Gpio& gpio, hal::Clock& clock, hal::Duration period);
  ~SoftwarePwm();
  // Starts driving `channels` period by period; an empty list stops the thread's writes and
  // returns only once it has finished its current period (so no write follows). The lines are
  // left as the last period left them: the caller writes their idle level.
  void Drive(std::vector<PwmChannel> channels);
  // The first write error the thread met since the last Drive (it stops driving on error).
  hal::Status LastError();

 private:
  void Loop();

  Gpio& gpio_;
  hal::Clock& clock_;
  const hal::Duration period_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::vector<PwmChannel> channels_;
  bool busy_ = false;
  bool quit_ = false;
  hal::Status error_;
  std::thread thread_;
};

}  // namespace otslam::pi
