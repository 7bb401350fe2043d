// The simulated robot behind hal::Robot. Time is simulated: it advances only inside the HAL's
// waits (a timed primitive, a servo move, a photo, a range reading), each of which steps the
// Box2D physics at its fixed step (ArduPilot SITL style), so a run is as fast as the computer
// and repeats exactly for the same world, robot model, seed and commands (single-threaded; one
// generator per source of chance, each derived from the seed by sim/random_streams.h's rule, so
// that an extra photo or range reading leaves the motions alone). What really happened (the true
// pose, the trajectory, collisions) is kept as ground truth for evaluation code and tests only: the
// core reaches the robot through the HAL and cannot see it.
#pragma once

#include <cstdint>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "core/camera/camera_model.h"
#include "core/geometry/pose2.h"
#include "hal/robot.h"
#include "sim/battery.h"
#include "sim/faults.h"
#include "sim/photo_faults.h"
#include "sim/renderer.h"
#include "sim/robot_model.h"
#include "sim/skid_steer.h"
#include "sim/world.h"

namespace otslam::sim {

// Each side's direction in a timed primitive (Table 3.1, the vendor's motor bytes): +1
// forward, -1 backward, 0 released.
struct SideDirections {
  double left = 0.0;
  double right = 0.0;
};
SideDirections DirectionsOf(hal::Motion motion);
// The spread a timed primitive draws from (forward and backward: the straight one).
const CommandVariation& VariationOf(const VariationModel& variation, hal::Motion motion);

struct SimOptions {
  geometry::Pose2 start;        // robot frame B in the world frame W
  double battery_level = -1.0;  // state of charge 0..1; < 0 means the model's nominal level
  std::uint64_t seed = 1;
  double trajectory_period_s = 0.1;                     // ground-truth samples between events
  camera::CameraModel camera = camera::ThesisCamera();  // the robot's camera (true intrinsics)
  RendererOptions renderer = DefaultRendererOptions();  // sensor effects of every photo
  FaultOptions faults;                                  // none by default

  bool IsValid(std::string* error) const;
};

struct TrajectorySample {
  hal::Timestamp time{};
  geometry::Pose2 pose;  // B in W
};

struct Collision {
  hal::Timestamp time{};
  std::string what;  // "wall 2", "box b1"
  double speed_mps = 0.0;
  Eigen::Vector2d point = Eigen::Vector2d::Zero();  // W, metres
};

struct GroundTruth {
  World world;
  geometry::Pose2 pose;  // now
  double pan_rad = 0.0;  // the servo's true angle
  double battery_level = 0.0;
  // At least at the start, at every primitive's end, every photo and range reading, and every
  // SimOptions::trajectory_period_s in between; times strictly increasing.
  std::vector<TrajectorySample> trajectory;
  std::vector<Collision> collisions;
};

class SimRobot : public hal::Robot,
                 hal::Clock,
                 hal::Drive,
                 hal::PanServo,
                 hal::Camera,
                 hal::RangeSensor {
 public:
  // Preconditions: model.IsValid(), options.IsValid() (the factory checks both).
  SimRobot(World world, RobotModel model, SimOptions options);
  ~SimRobot() override;

  std::string BackendName() const override { return "sim"; }
  hal::Clock& clock() override { return *this; }
  hal::Drive& drive() override { return *this; }
  hal::PanServo& pan() override { return *this; }
  hal::Camera& camera() override { return *this; }
  hal::RangeSensor& range() override { return *this; }

  // Evaluation and set-up only (never through the HAL).
  const GroundTruth& ground_truth() const { return truth_; }
  const RobotModel& model() const { return model_; }
  const camera::CameraModel& camera_model() const { return options_.camera; }
  // The robot's camera (OpenCV frame C) in W at the current pose and pan angle.
  Eigen::Isometry3d CameraPose() const;
  // Puts the robot at `pose`, at rest: the thesis's "put the robot back by hand" between
  // characterisation runs. Recorded in the trajectory.
  void PlaceRobot(const geometry::Pose2& pose);
  // The robot as other cameras see it: its chassis box with the back marker on top.
  RenderBody Body() const;
  // A photo of the world from any camera (the overhead camera of the characterisation), with
  // the robot's body in it or not. Its noise draws from the "view" stream (the robot's own
  // photos draw from "camera"); costs no robot time.
  // Throws std::runtime_error when OSMesa is unusable.
  cv::Mat RenderView(const Eigen::Isometry3d& T_world_camera, const camera::CameraModel& camera,
                     bool with_robot);
  // Physics steps taken so far.
  std::int64_t steps() const { return steps_; }

 private:
  // hal::Clock
  hal::Timestamp Now() const override { return now_; }
  hal::Status WaitUntil(hal::Timestamp t) override;
  // hal::Drive
  hal::Status Run(hal::Motion motion, hal::Duration duration) override;
  hal::Status SetWheelDuty(double left, double right) override;
  hal::Status Stop() override;
  // hal::PanServo
  hal::Status SetAngle(double angle_rad) override;
  // What the servo was told: the HAL cannot see where a jittering servo really ended.
  double Angle() const override { return pan_commanded_rad_; }
  hal::PanRange Range() const override;
  // hal::Camera
  hal::Result<hal::Photo> Capture() override;
  // hal::RangeSensor
  hal::Result<hal::RangeReading> Measure() override;

  void StepOnce();
  void Sample();
  // Each side's duty as the motors get it, after a slower or stalled side.
  void SetSideDuty(double left, double right);
  cv::Mat Render(const Eigen::Isometry3d& T_world_camera, const camera::CameraModel& camera,
                 bool with_robot, std::mt19937_64& rng);

  RobotModel model_;
  SimOptions options_;
  SkidSteer physics_;
  Battery battery_;
  std::mt19937_64 motion_rng_;      // per-command variation
  std::mt19937_64 camera_rng_;      // the robot camera's noise
  std::mt19937_64 view_rng_;        // other cameras' noise (RenderView)
  std::mt19937_64 ultrasonic_rng_;  // range noise and missed echoes
  FaultInjector faults_;
  PhotoFaults photo_faults_;    // glare, shadows and posters over the robot camera's photos
  double sag_current_a_ = 0.0;  // the battery sag as a current drawn all the time
  double pan_commanded_rad_ = 0.0;
  GroundTruth truth_;
  hal::Timestamp now_{};
  hal::Duration step_{};
  hal::Timestamp next_sample_{};
  std::int64_t steps_ = 0;
  int photos_taken_ = 0;
  std::unique_ptr<Renderer> renderer_;  // made at the first photo
};

}  // namespace otslam::sim
