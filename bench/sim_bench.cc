// Simulator speed, the figures the README quotes (never run by ctest):
//   1. physics steps per second: the Box2D skid-steer alone, driving timed primitives;
//   2. a scripted 2-minute drive in the thesis arena with a photo at every stop, as simulated
//      seconds per CPU second of this process, beside ArduPilot SITL's "about 100x real time" (the
//      issue's target: >= 100x).
// Usage: sim_bench [--no-photos]
#include <chrono>
#include <cstdio>
#include <cstring>
#include <ctime>

#include "sim/sim_robot.h"
#include "sim/skid_steer.h"
#include "sim/world_loader.h"

namespace {

using namespace otslam;
using Clock = std::chrono::steady_clock;

double SecondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// This process's CPU time: the wall clock overstates the cost on a shared machine.
double CpuSeconds() { return static_cast<double>(std::clock()) / CLOCKS_PER_SEC; }

// Drives about the arena: forward while the ultrasonic sees more than 35 cm ahead, else turns
// left in place by 0.3 s at a time until it does, a photo at every stop. (Turning by arcs, as an
// earlier version did, travels up to 10 cm toward the wall it evades and scraped it.) Each stop
// waits for the robot to come to rest before it looks, as the exploration does (photo.settle_s):
// read at once, the echo comes from a robot still coasting, and a turn's spin carried 20 degrees
// into the next forward run (38 touches of the boxes and walls without photos, when the photo's
// 0.25 s was the only pause).
constexpr double kSettleS = 0.3;
struct DriveFigures {
  double simulated_s = 0.0;
  double wall_s = 0.0;
  double cpu_s = 0.0;
  int photos = 0;
  int primitives = 0;
  std::int64_t steps = 0;
  size_t collisions = 0;
};

DriveFigures ScriptedDrive(const sim::World& world, const sim::RobotModel& model, bool photos) {
  sim::SimOptions options;
  options.start = {0.3, 0.3, 0.0};
  options.seed = 7;
  sim::SimRobot robot(world, model, options);
  DriveFigures f;
  const Clock::time_point start = Clock::now();
  const double cpu_start = CpuSeconds();
  auto stop_and_look = [&] {
    (void)robot.clock().WaitFor(hal::Seconds(kSettleS));
    if (!photos) return;
    auto photo = robot.camera().Capture();
    f.photos += photo.ok() ? 1 : 0;
  };
  while (robot.clock().Now() < hal::Seconds(120.0)) {
    auto reading = robot.range().Measure();
    const bool blocked = reading.ok() && reading->distance_m && *reading->distance_m < 0.35;
    (void)robot.drive().Run(blocked ? hal::Motion::kTurnLeft : hal::Motion::kForward,
                            hal::Seconds(blocked ? 0.3 : 0.2));
    ++f.primitives;
    stop_and_look();
  }
  f.wall_s = SecondsSince(start);
  f.cpu_s = CpuSeconds() - cpu_start;
  f.simulated_s = hal::ToSeconds(robot.clock().Now());
  f.steps = robot.steps();
  f.collisions = robot.ground_truth().collisions.size();
  for (const sim::Collision& c : robot.ground_truth().collisions) {
    std::printf("touch at %.2f s: %s at %.3f, %.3f m, %.3f m/s\n", hal::ToSeconds(c.time),
                c.what.c_str(), c.point.x(), c.point.y(), c.speed_mps);
  }
  return f;
}

}  // namespace

int main(int argc, char** argv) {
  const bool photos = !(argc > 1 && std::strcmp(argv[1], "--no-photos") == 0);
  const sim::World world = sim::LoadWorld(OTSLAM_SOURCE_DIR "/worlds/thesis-arena.yaml");
  const sim::RobotModel model = sim::LoadRobotModel(OTSLAM_SOURCE_DIR "/robots/k0073.yaml");

  // 1. Physics alone: turn, forward, arc, brake, 200 000 steps.
  sim::SkidSteer physics(world, model, {1.0, 0.6, 0.0});
  const int kSteps = 200000;
  const Clock::time_point start = Clock::now();
  const double cpu_start = CpuSeconds();
  for (int i = 0; i < kSteps; ++i) {
    switch ((i / 500) % 4) {
      case 0:
        physics.SetDuty(-0.5, 0.5);
        break;
      case 1:
        physics.SetDuty(0.5, 0.5);
        break;
      case 2:
        physics.SetDuty(0.0, 0.5);
        break;
      default:
        physics.SetDuty(0.0, 0.0);
        break;
    }
    physics.Step(1.0);
    (void)physics.TakeTouches();
  }
  const double physics_wall_s = SecondsSince(start);
  const double physics_s = CpuSeconds() - cpu_start;
  std::printf(
      "physics: %d steps of %.1f ms in %.3f CPU s (%.3f wall s): %.0f steps/s, %.0fx "
      "real time\n",
      kSteps, model.physics_step_s * 1e3, physics_s, physics_wall_s, kSteps / physics_s,
      kSteps * model.physics_step_s / physics_s);

  // 2. The scripted drive.
  const DriveFigures f = ScriptedDrive(world, model, photos);
  const double speed = f.simulated_s / f.cpu_s;
  std::printf(
      "scripted drive: %.1f simulated s, %d primitives, %d photos, %zu touches of walls and boxes, "
      "in %.2f CPU s "
      "(%.2f wall s): %.0fx real time (ArduPilot SITL: about 100x; ratio %.1f)\n",
      f.simulated_s, f.primitives, f.photos, f.collisions, f.cpu_s, f.wall_s, speed, speed / 100.0);
  return 0;
}
