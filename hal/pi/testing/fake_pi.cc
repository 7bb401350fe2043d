#include "hal/pi/testing/fake_pi.h"

#include <cassert>

namespace otslam::pi::testing {

hal::Result<hal::Photo> FakeCamera::Capture() {
  const hal::Timestamp start = clock_.Now();
  if (hal::Status s = clock_.WaitFor(exposure_); !s.ok()) return s;
  hal::Photo photo;
  photo.number = ++count_;
  photo.stamp = start + exposure_ / 2;
  if (!scene_.empty()) {
    photo.image = scene_.clone();
    return photo;
  }
  photo.image.create(480, 640, CV_8UC1);
  for (int r = 0; r < photo.image.rows; ++r) {
    uint8_t* row = photo.image.ptr<uint8_t>(r);
    for (int c = 0; c < photo.image.cols; ++c) {
      row[c] = static_cast<uint8_t>(r * 3 + c * 7 + photo.number * 11);
    }
  }
  return photo;
}

PiConfig FullSpeedConfig() {
  PiConfig config;
  config.drive.duty = 1.0;
  config.camera.source = CameraSource::kNone;
  return config;
}

FakePi::FakePi(const PiConfig& config, bool handle_signals, std::unique_ptr<FakeClock> fake_clock,
               cv::Mat scene)
    : clock(fake_clock.get()) {
  auto fake_gpio = std::make_unique<FakeGpio>(*clock);
  gpio = fake_gpio.get();
  robot = std::make_unique<PiRobot>(
      config,
      PiRobot::Devices{std::move(fake_clock),
                       std::move(fake_gpio),
                       std::make_unique<FakeCamera>(*clock, std::move(scene)),
                       {},
                       {}},
      handle_signals);
  [[maybe_unused]] const hal::Status started = robot->Start();
  assert(started.ok());
  gpio->ClearWrites();
}

}  // namespace otslam::pi::testing
