#include "hal/pi/pi_robot.h"

#include <cstdlib>
#include <exception>
#include <mutex>

#include "core/util/log.h"
#include "hal/pi/cameras.h"
#include "hal/pi/gpiod_lines.h"
#include "hal/pi/monotonic_clock.h"

namespace otslam::pi {

class PiRobot::NoCamera : public hal::Camera {
 public:
  hal::Result<hal::Photo> Capture() override {
    return hal::Status(hal::StatusCode::kUnavailable, "this robot's config has camera: none");
  }
};

namespace {

// The motors of the live robot, for stopping them on the way out of a program that ends
// without unwinding (std::exit, an uncaught exception).
std::mutex g_live_mutex;
MotorBoard* g_live_board = nullptr;
std::terminate_handler g_previous_terminate = nullptr;

void StopLiveBoard() {
  std::unique_lock lock(g_live_mutex, std::try_to_lock);
  if (lock.owns_lock() && g_live_board != nullptr) (void)g_live_board->Stop();
}

void RegisterLiveBoard(MotorBoard* board) {
  std::lock_guard lock(g_live_mutex);
  static bool installed = false;
  if (!installed) {
    installed = true;
    std::atexit(StopLiveBoard);
    g_previous_terminate = std::set_terminate([] {
      StopLiveBoard();
      if (g_previous_terminate != nullptr) g_previous_terminate();
      std::abort();
    });
  }
  g_live_board = board;
}

}  // namespace

PiRobot::PiRobot(const PiConfig& config, Devices devices, bool handle_signals)
    : clock_(std::move(devices.clock)),
      gpio_(std::move(devices.gpio)),
      camera_(devices.camera ? std::move(devices.camera) : std::make_unique<NoCamera>()) {
  board_ = std::make_unique<MotorBoard>(*gpio_, *clock_, config.drive);
  watchdog_ = std::make_unique<Watchdog>(
      [this](const std::string& why) {
        LOG_WARNING("pi: " << why << ": stopping the motors");
        if (hal::Status s = board_->Stop(); !s.ok()) LOG_ERROR("pi: stop failed: " << s.ToString());
      },
      stop_requested_);
  if (handle_signals) signals_ = std::make_unique<StopSignals>(*watchdog_);
  drive_ = std::make_unique<PiDrive>(*board_, *clock_, *watchdog_, config.drive, stop_requested_);
  pan_ = std::make_unique<Servo>(*gpio_, *clock_, config.pan, std::move(devices.pan_pwm));
  tilt_ = std::make_unique<Servo>(*gpio_, *clock_, config.tilt, std::move(devices.tilt_pwm));
  ultrasonic_ = std::make_unique<Ultrasonic>(*gpio_, *clock_, config.ultrasonic);
  initial_pan_ = config.pan.initial_angle_rad;
  initial_tilt_ = config.tilt.initial_angle_rad;
  RegisterLiveBoard(board_.get());
}

PiRobot::~PiRobot() {
  RegisterLiveBoard(nullptr);
  if (hal::Status s = board_->Stop(); !s.ok()) LOG_ERROR("pi: stop failed: " << s.ToString());
}

hal::Status PiRobot::Start() {
  if (hal::Status s = board_->Stop(); !s.ok()) return s;
  if (hal::Status s = tilt_->SetAngle(initial_tilt_); !s.ok()) return s;
  return pan_->SetAngle(initial_pan_);
}

hal::Camera& PiRobot::camera() { return *camera_; }

std::vector<int> OutputLines(const PiConfig& c) {
  std::vector<int> lines = {c.drive.latch_line, c.drive.clock_line, c.drive.data_line};
  for (const MotorConfig& m : c.drive.motors) lines.push_back(m.enable_line);
  if (c.pan.sysfs_pwm_chip.empty()) lines.push_back(c.pan.line);
  if (c.tilt.sysfs_pwm_chip.empty()) lines.push_back(c.tilt.line);
  lines.push_back(c.ultrasonic.trigger_line);
  return lines;
}

hal::Result<std::unique_ptr<hal::Robot>> OpenPiRobot(const hal::BackendOptions& options) {
  const PiConfig config = options.config.empty() ? PiConfig{} : LoadPiConfig(options.config);
  auto clock = std::make_unique<MonotonicClock>();
  auto gpio = GpiodLines::Open(
      config.chip,
      GpioRequest{OutputLines(config), {config.ultrasonic.echo_line}, config.active_low, "otslam"},
      *clock);
  if (!gpio.ok()) return gpio.status();

  PiRobot::Devices devices;
  for (auto [servo, pwm] :
       {std::pair{&config.pan, &devices.pan_pwm}, {&config.tilt, &devices.tilt_pwm}}) {
    if (servo->sysfs_pwm_chip.empty()) continue;
    auto opened = SysfsPwm::Open(servo->sysfs_pwm_chip, servo->sysfs_pwm_channel, servo->period);
    if (!opened.ok()) return opened.status();
    pwm->emplace(std::move(*opened));
  }
  switch (config.camera.source) {
    case CameraSource::kLibcamera: {
      auto camera = OpenLibcameraCamera(config.camera, *clock);
      if (!camera.ok()) return camera.status();
      devices.camera = std::move(*camera);
      break;
    }
    case CameraSource::kVideoCapture: {
      auto camera = OpenVideoCaptureCamera(config.camera, *clock);
      if (!camera.ok()) return camera.status();
      devices.camera = std::move(*camera);
      break;
    }
    case CameraSource::kNone:
      break;
  }
  devices.clock = std::move(clock);
  devices.gpio = std::move(*gpio);
  auto robot = std::make_unique<PiRobot>(config, std::move(devices), /*handle_signals=*/true);
  if (hal::Status s = robot->Start(); !s.ok()) return s;
  return std::unique_ptr<hal::Robot>(std::move(robot));
}

}  // namespace otslam::pi
