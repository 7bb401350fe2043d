// The Pi robot's motion and safety rules, on the fake GPIO: every timed primitive's bytes, enables
// and timing; refusals; the watchdog when the caller stalls; SIGINT; exit.
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <condition_variable>
#include <cstdio>
#include <fstream>
#include <ranges>
#include <thread>

#include "hal/pi/pi_robot.h"
#include "hal/pi/testing/fake_pi.h"

namespace otslam::pi {
namespace {

using testing::FakeClock;
using testing::FakeGpio;
using testing::LineWrite;
using namespace std::chrono_literals;

using testing::LatchedBytes;

constexpr int kLatch = 21;
const std::set<int> kEnables = {5, 6, 13, 19};

// A fake clock whose long waits (the primitives', not the microsecond edges) can be made to
// hang, as a caller would that is descheduled or blocked.
class StallingClock : public FakeClock {
 public:
  hal::Status WaitUntil(hal::Timestamp t) override {
    if (t - Now() > 1ms) {
      std::unique_lock lock(mutex_);
      ++stalled_;
      changed_.notify_all();
      changed_.wait(lock, [this] { return !stall_; });
      --stalled_;
    }
    return FakeClock::WaitUntil(t);
  }
  void Stall() {
    std::lock_guard lock(mutex_);
    stall_ = true;
  }
  void Release() {
    {
      std::lock_guard lock(mutex_);
      stall_ = false;
    }
    changed_.notify_all();
  }
  int Stalled() {
    std::lock_guard lock(mutex_);
    return stalled_;
  }

 private:
  std::mutex mutex_;
  std::condition_variable changed_;
  bool stall_ = false;
  int stalled_ = 0;
};

using Rig = testing::FakePi;
using testing::FullSpeedConfig;

template <typename Done>
bool WaitFor(Done done) {  // real time, generous: the machine may be busy
  for (int i = 0; i < 1000; ++i) {
    if (done()) return true;
    std::this_thread::sleep_for(5ms);
  }
  return false;
}

TEST(PiDrive, EveryPrimitiveShiftsItsByteRunsItsTimeAndStops) {
  struct Case {
    hal::Motion motion;
    uint8_t byte;
    std::set<int> powered;
  };
  const std::vector<Case> cases = {
      {hal::Motion::kForward, 0x39, kEnables},  {hal::Motion::kBackward, 0xC6, kEnables},
      {hal::Motion::kTurnLeft, 0x95, kEnables}, {hal::Motion::kTurnRight, 0x6A, kEnables},
      {hal::Motion::kArcLeft, 0x11, {6, 19}},   {hal::Motion::kArcRight, 0x28, {5, 13}},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(hal::MotionName(c.motion));
    Rig rig;
    const hal::Timestamp start = rig.clock->Now();
    ASSERT_TRUE(rig.robot->drive().Run(c.motion, 750ms).ok());
    const auto writes = rig.gpio->Writes();
    EXPECT_EQ(LatchedBytes(writes), (std::vector<uint8_t>{c.byte, 0x00}));
    // Shift (26 edges, 1 us apart), enables, then the primitive's time, then the stop.
    const hal::Timestamp running = start + 26us;
    std::vector<LineWrite> expected_enables;
    for (int line : {5, 6, 13, 19})
      expected_enables.push_back({running, line, c.powered.count(line) > 0});
    for (int line : {5, 6, 13, 19})
      expected_enables.push_back({running + 750ms + 26us, line, false});
    EXPECT_EQ(rig.gpio->WritesTo(kEnables), expected_enables);
    EXPECT_EQ(rig.gpio->WritesTo({kLatch}).at(2), (LineWrite{running + 750ms, kLatch, false}));
    EXPECT_EQ(rig.clock->Now(), running + 750ms + 26us);
    EXPECT_EQ(rig.robot->watchdog().Fired(), 0);
  }
}

TEST(PiDrive, StopCommandJustStops) {
  Rig rig;
  const hal::Timestamp start = rig.clock->Now();
  ASSERT_TRUE(rig.robot->drive().Run(hal::Motion::kStop, 5s).ok());
  EXPECT_EQ(LatchedBytes(rig.gpio->Writes()), std::vector<uint8_t>{0x00});
  EXPECT_EQ(rig.clock->Now(), start + 26us);
}

TEST(PiDrive, TooLongOrNegativePrimitiveIsRefusedAndNeverStarts) {
  Rig rig;
  const hal::Status too_long = rig.robot->drive().Run(hal::Motion::kForward, 10s + 1ms);
  EXPECT_EQ(too_long.code(), hal::StatusCode::kInvalidArgument);
  EXPECT_NE(too_long.message().find("0..10.000 s"), std::string::npos) << too_long.message();
  EXPECT_EQ(rig.robot->drive().Run(hal::Motion::kBackward, -1ms).code(),
            hal::StatusCode::kInvalidArgument);
  EXPECT_EQ(LatchedBytes(rig.gpio->Writes()), (std::vector<uint8_t>{0x00, 0x00}));
  EXPECT_TRUE(rig.robot->drive().Run(hal::Motion::kForward, 10s).ok());
}

TEST(PiDrive, RawDutySetsDirectionsPerSide) {
  PiConfig config = FullSpeedConfig();
  Rig rig(config);
  ASSERT_TRUE(rig.robot->drive().SetWheelDuty(1.0, -1.0).ok());
  EXPECT_EQ(LatchedBytes(rig.gpio->Writes()), std::vector<uint8_t>{0x6A});
  ASSERT_TRUE(rig.robot->drive().SetWheelDuty(0.0, 1.0).ok());
  EXPECT_EQ(LatchedBytes(rig.gpio->Writes()), (std::vector<uint8_t>{0x6A, 0x11}));
  EXPECT_EQ(rig.robot->drive().SetWheelDuty(1.5, 0.0).code(), hal::StatusCode::kInvalidArgument);
  EXPECT_EQ(rig.robot->drive().SetWheelDuty(NAN, 0.0).code(), hal::StatusCode::kInvalidArgument);
  EXPECT_EQ(LatchedBytes(rig.gpio->Writes()).back(), 0x00);
}

TEST(PiDrive, WatchdogStopsThePrimitiveOfAStalledCaller) {
  auto stalling = std::make_unique<StallingClock>();
  StallingClock* clock = stalling.get();
  Rig rig(FullSpeedConfig(), false, std::move(stalling));
  clock->Stall();
  const auto begin = std::chrono::steady_clock::now();
  hal::Status status;
  std::thread caller([&] { status = rig.robot->drive().Run(hal::Motion::kForward, 100ms); });
  ASSERT_TRUE(WaitFor([&] { return LatchedBytes(rig.gpio->Writes()).size() == 2; }));
  const auto stopped_after = std::chrono::steady_clock::now() - begin;
  EXPECT_EQ(LatchedBytes(rig.gpio->Writes()), (std::vector<uint8_t>{0x39, 0x00}));
  EXPECT_EQ(clock->Stalled(), 1) << "the caller is still stuck in its wait";
  EXPECT_GE(stopped_after, 150ms) << "not before the primitive's time and the grace";
  EXPECT_EQ(rig.robot->watchdog().Fired(), 1);
  clock->Release();
  caller.join();
  EXPECT_EQ(status.code(), hal::StatusCode::kStopped);
}

TEST(PiDrive, RawDutyIsHeldNoLongerThanTheMaximum) {
  PiConfig config = FullSpeedConfig();
  config.drive.max_primitive = 100ms;
  Rig rig(config);
  ASSERT_TRUE(rig.robot->drive().SetWheelDuty(1.0, 1.0).ok());
  ASSERT_TRUE(WaitFor([&] { return LatchedBytes(rig.gpio->Writes()).size() == 2; }));
  EXPECT_EQ(LatchedBytes(rig.gpio->Writes()), (std::vector<uint8_t>{0x39, 0x00}));
}

TEST(PiDrive, SigintStopsTheMotorsAndRefusesFurtherMotion) {
  Rig rig(FullSpeedConfig(), /*signals=*/true);
  ASSERT_TRUE(rig.robot->drive().SetWheelDuty(1.0, 1.0).ok());
  ASSERT_EQ(raise(SIGINT), 0);
  ASSERT_TRUE(WaitFor([&] { return rig.robot->stop_requested(); }));
  ASSERT_TRUE(WaitFor([&] { return LatchedBytes(rig.gpio->Writes()).size() == 2; }));
  EXPECT_EQ(LatchedBytes(rig.gpio->Writes()), (std::vector<uint8_t>{0x39, 0x00}));
  EXPECT_EQ(rig.robot->drive().Run(hal::Motion::kForward, 1s).code(), hal::StatusCode::kStopped);
  EXPECT_EQ(rig.robot->drive().SetWheelDuty(1.0, 1.0).code(), hal::StatusCode::kStopped);
  for (uint8_t byte : LatchedBytes(rig.gpio->Writes()) | std::views::drop(1)) EXPECT_EQ(byte, 0x00);
}

TEST(PiDriveDeathTest, ExitWithRunningMotorsStopsThem) {
  // "fast" forks and runs the statement in the child, which builds the robot (and its threads)
  // there. The only other threads at the fork can be liblttng-ust's two idle listeners, when a
  // test before this one opened libcamera; glibc's fork keeps malloc consistent. "threadsafe" would
  // re-execute the test binary, which qemu-user cannot do (no binfmt handler: execv fails with
  // ENOEXEC), so the emulated run could not check this.
  GTEST_FLAG_SET(death_test_style, "fast");
  const std::string log =
      ::testing::TempDir() + "pi_exit_writes." + std::to_string(::getpid()) + ".txt";
  std::remove(log.c_str());
  EXPECT_EXIT(
      {
        Rig rig;
        rig.gpio->OnWrite([&](const LineWrite& w) {
          std::ofstream(log, std::ios::app) << w.line << ' ' << w.value << '\n';
        });
        (void)rig.robot->drive().SetWheelDuty(1.0, 1.0);
        std::exit(3);  // no unwinding: the robot's destructor does not run
      },
      ::testing::ExitedWithCode(3), "");
  std::ifstream in(log);
  std::vector<LineWrite> writes;
  for (LineWrite w; in >> w.line >> w.value;) writes.push_back(w);
  EXPECT_EQ(LatchedBytes(writes), (std::vector<uint8_t>{0x39, 0x00}));
  std::remove(log.c_str());
}

}  // namespace
}  // namespace otslam::pi
