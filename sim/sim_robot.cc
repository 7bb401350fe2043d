#include "sim/sim_robot.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <stdexcept>

#include "core/util/log.h"
#include "sim/camera_mount.h"
#include "sim/random_streams.h"

namespace otslam::sim {
SideDirections DirectionsOf(hal::Motion motion) {
  switch (motion) {
    case hal::Motion::kTurnLeft:
      return {-1.0, 1.0};
    case hal::Motion::kForward:
      return {1.0, 1.0};
    case hal::Motion::kTurnRight:
      return {1.0, -1.0};
    case hal::Motion::kBackward:
      return {-1.0, -1.0};
    case hal::Motion::kStop:
      return {0.0, 0.0};
    case hal::Motion::kArcLeft:
      return {0.0, 1.0};
    case hal::Motion::kArcRight:
      return {1.0, 0.0};
  }
  return {0.0, 0.0};
}

const CommandVariation& VariationOf(const VariationModel& variation, hal::Motion motion) {
  switch (motion) {
    case hal::Motion::kTurnLeft:
    case hal::Motion::kTurnRight:
      return variation.turn;
    case hal::Motion::kArcLeft:
    case hal::Motion::kArcRight:
      return variation.arc;
    default:
      return variation.straight;
  }
}

bool SimOptions::IsValid(std::string* error) const {
  auto fail = [error](const std::string& why) {
    if (error) *error = why;
    return false;
  };
  if (!(std::isfinite(start.x) && std::isfinite(start.y) && std::isfinite(start.yaw))) {
    return fail("the start pose must be finite");
  }
  if (battery_level > 1.0 || std::isnan(battery_level)) {
    return fail("the battery level must be at most 1");
  }
  if (!(trajectory_period_s > 0.0)) return fail("the trajectory period must be positive");
  return camera.IsValid(error) && renderer.IsValid(error) && faults.IsValid(error);
}

SimRobot::SimRobot(World world, RobotModel model, SimOptions options)
    : model_(std::move(model)),
      options_(std::move(options)),
      physics_(world, model_, options_.start),
      battery_(
          model_.battery, model_.motor.driver_drop_v,
          options_.battery_level < 0.0 ? model_.battery.nominal_level : options_.battery_level),
      motion_rng_(RandomStream(options_.seed, kMotionStream)),
      camera_rng_(RandomStream(options_.seed, kCameraStream)),
      view_rng_(RandomStream(options_.seed, kViewStream)),
      ultrasonic_rng_(RandomStream(options_.seed, kUltrasonicStream)),
      faults_(options_.faults, options_.seed),
      photo_faults_(options_.faults, world),
      // sag_per_minute of the capacity each minute: capacity_ah * sag * 60 amperes.
      sag_current_a_(model_.battery.capacity_ah * options_.faults.battery.sag_per_minute * 60.0),
      step_(hal::Seconds(model_.physics_step_s)) {
  assert(model_.IsValid(nullptr));
  assert(options_.IsValid(nullptr));
  physics_.SetScrape(options_.faults.drive.left_scrape_n, options_.faults.drive.right_scrape_n);
  truth_.world = std::move(world);
  truth_.pose = physics_.Pose();
  truth_.battery_level = battery_.level();
  Sample();
}

SimRobot::~SimRobot() = default;

void SimRobot::StepOnce() {
  physics_.Step(battery_.MotorFactor());
  battery_.Drain(physics_.MotorCurrent() + sag_current_a_, model_.physics_step_s);
  now_ += step_;
  ++steps_;
  truth_.pose = physics_.Pose();
  truth_.battery_level = battery_.level();
  for (Touch& touch : physics_.TakeTouches()) {
    // Ground truth in the log (the core never sees it): where a run's collisions happened.
    LOG_INFO("sim: " << hal::ToSeconds(now_) << " s: the robot touched " << touch.what << " at "
                     << touch.speed_mps << " m/s");
    truth_.collisions.push_back({now_, std::move(touch.what), touch.speed_mps, touch.point});
  }
  if (now_ >= next_sample_) Sample();
}

void SimRobot::Sample() {
  if (!truth_.trajectory.empty() && truth_.trajectory.back().time == now_) {
    truth_.trajectory.back().pose = truth_.pose;
  } else {
    truth_.trajectory.push_back({now_, truth_.pose});
  }
  next_sample_ = now_ + hal::Seconds(options_.trajectory_period_s);
}

hal::Status SimRobot::WaitUntil(hal::Timestamp t) {
  while (now_ < t) StepOnce();
  return {};
}

hal::Status SimRobot::Run(hal::Motion motion, hal::Duration duration) {
  const double seconds = hal::ToSeconds(duration);
  if (!(seconds >= 0.0) || seconds > model_.drive.max_duration_s) {
    return {hal::StatusCode::kInvalidArgument,
            std::string("drive: ") + hal::MotionName(motion) + " for " + std::to_string(seconds) +
                " s refused (allowed 0 to " + std::to_string(model_.drive.max_duration_s) + " s)"};
  }
  if (motion == hal::Motion::kStop) return Stop();
  // Draw in a fixed order whatever the model's sds are, so that changing one sd does not shift
  // every later random number.
  const CommandVariation& variation = VariationOf(model_.variation, motion);
  std::normal_distribution<double> unit(0.0, 1.0);
  const double jitter = variation.duration_sd_s * unit(motion_rng_);
  const double common = 1.0 + variation.common_speed_sd * unit(motion_rng_);
  const double left_factor = common * (1.0 + variation.side_speed_sd * unit(motion_rng_));
  const double right_factor = common * (1.0 + variation.side_speed_sd * unit(motion_rng_));
  const SideDirections dir = DirectionsOf(motion);
  const double duty = model_.drive.primitive_duty;
  SetSideDuty(dir.left * duty * left_factor, dir.right * duty * right_factor);
  hal::Status status = WaitFor(hal::Seconds(std::max(0.0, seconds + jitter)));
  physics_.SetDuty(0.0, 0.0);
  Sample();
  return status;
}

hal::Status SimRobot::SetWheelDuty(double left, double right) {
  if (!(std::abs(left) <= 1.0 && std::abs(right) <= 1.0)) {
    return {hal::StatusCode::kInvalidArgument, "drive: wheel duty must be in [-1, 1]"};
  }
  SetSideDuty(left, right);
  return {};
}

void SimRobot::SetSideDuty(double left, double right) {
  const DriveFaults& side = options_.faults.drive;
  physics_.SetDuty(left * side.left_speed_factor, right * side.right_speed_factor);
}

hal::Status SimRobot::Stop() {
  physics_.SetDuty(0.0, 0.0);
  return {};
}

hal::Status SimRobot::SetAngle(double angle_rad) {
  const CameraMountModel& mount = model_.camera;
  if (!(angle_rad >= mount.pan_min_rad && angle_rad <= mount.pan_max_rad)) {
    return {hal::StatusCode::kInvalidArgument,
            "pan: " + std::to_string(angle_rad) + " rad is outside the servo's range [" +
                std::to_string(mount.pan_min_rad) + ", " + std::to_string(mount.pan_max_rad) + "]"};
  }
  const double travel = std::abs(angle_rad - pan_commanded_rad_);
  hal::Status status =
      WaitFor(hal::Seconds(travel / mount.pan_speed_radps + (travel > 0 ? mount.pan_settle_s : 0)));
  if (travel > 0) {
    pan_commanded_rad_ = angle_rad;
    truth_.pan_rad = std::clamp(faults_.ServoEnd(angle_rad), mount.pan_min_rad, mount.pan_max_rad);
  }
  return status;
}

hal::PanRange SimRobot::Range() const {
  return {model_.camera.pan_min_rad, model_.camera.pan_max_rad};
}

Eigen::Isometry3d SimRobot::CameraPose() const {
  return CameraPoseInWorld(truth_.pose, truth_.pan_rad, model_.camera);
}

void SimRobot::PlaceRobot(const geometry::Pose2& pose) {
  physics_.Place(pose);
  truth_.pose = physics_.Pose();
  Sample();
}

RenderBody SimRobot::Body() const {
  RenderBody body;
  body.size_m = {model_.chassis.length_m, model_.chassis.width_m, model_.chassis.height_m};
  body.T_world_body = truth_.pose.ToIsometry3();
  PlacedMarker marker;
  marker.id = model_.back_marker.id;
  marker.side_m = model_.back_marker.side_m;
  marker.quiet_zone_m = model_.back_marker.quiet_zone_m;
  marker.surface = "robot top";
  marker.name = "back";
  // On the top face, z into the body (down), y toward the robot's back, x = y cross z (right).
  Eigen::Matrix3d R_body_marker;
  R_body_marker << 0, -1, 0, -1, 0, 0, 0, 0, -1;
  marker.T_world_marker.linear() = R_body_marker;
  marker.T_world_marker.translation() = Eigen::Vector3d(
      model_.back_marker.position_m.x(), model_.back_marker.position_m.y(), body.size_m.z());
  body.markers.push_back(marker);
  return body;
}

cv::Mat SimRobot::RenderView(const Eigen::Isometry3d& T_world_camera,
                             const camera::CameraModel& camera, bool with_robot) {
  return Render(T_world_camera, camera, with_robot, view_rng_);
}

cv::Mat SimRobot::Render(const Eigen::Isometry3d& T_world_camera, const camera::CameraModel& camera,
                         bool with_robot, std::mt19937_64& rng) {
  if (!renderer_) renderer_ = std::make_unique<Renderer>(truth_.world, options_.renderer);
  std::vector<RenderBody> bodies;
  if (with_robot) bodies.push_back(Body());
  return renderer_->RenderCamera(T_world_camera, camera, rng, bodies);
}

hal::Result<hal::Photo> SimRobot::Capture() {
  // Rendered at the middle of the exposure, where the photo's stamp is.
  const hal::Duration half = hal::Seconds(model_.camera.photo_time_s / 2);
  const FaultInjector::PhotoFault fault = faults_.NextPhoto();
  if (hal::Status waited = WaitFor(half); !waited.ok()) return waited;
  if (fault == FaultInjector::PhotoFault::kDropped) {
    if (hal::Status waited = WaitFor(half); !waited.ok()) return waited;
    return hal::Status(hal::StatusCode::kTimeout,
                       "camera: no frame came (simulated fault: a dropped photo)");
  }
  const std::optional<double> blur = faults_.NextBlur();
  hal::Photo photo;
  try {
    photo.image = Render(CameraPose(), options_.camera, false, camera_rng_);
  } catch (const std::runtime_error& e) {
    return hal::Status(hal::StatusCode::kDeviceError, std::string("camera: ") + e.what());
  }
  // The world's light and prints first, then the lens's smear of all of it.
  photo_faults_.Apply(photo.image, options_.camera, CameraPose());
  if (blur) {
    LOG_DEBUG("sim: " << hal::ToSeconds(now_) << " s: the photo smeared by motion, "
                      << *blur * 180.0 / M_PI << " deg");
    BlurPhoto(photo.image, options_.faults.camera.blur_length_px, *blur);
  }
  // Rendered all the same, so that the run's noise stays that of the run without the fault.
  if (fault == FaultInjector::PhotoFault::kBlack) photo.image.setTo(0);
  photo.stamp = now_;
  photo.number = ++photos_taken_;
  Sample();
  if (hal::Status waited = WaitFor(half); !waited.ok()) return waited;
  return photo;
}

hal::Result<hal::RangeReading> SimRobot::Measure() {
  const UltrasonicModel& us = model_.ultrasonic;
  hal::Status waited = WaitFor(hal::Seconds(us.measure_time_s));
  if (!waited.ok()) return waited;
  const geometry::Pose2& pose = truth_.pose;
  const Eigen::Vector2d origin = pose * us.position_m;
  std::optional<double> nearest;
  for (int j = 0; j < us.rays; ++j) {
    const double offset = us.rays == 1 ? 0.0 : us.cone_rad * (j / (us.rays - 1.0) - 0.5);
    const auto hit = physics_.CastRay(origin, pose.yaw + us.yaw_rad + offset, us.max_range_m);
    if (hit && (!nearest || *hit < *nearest)) nearest = hit;
  }
  std::normal_distribution<double> unit(0.0, 1.0);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  const double noise = us.noise_sd_m * unit(ultrasonic_rng_);
  const bool missed = uniform(ultrasonic_rng_) < us.missed_echo_probability;
  Sample();
  hal::RangeReading reading;
  reading.stamp = now_;
  if (nearest && !missed) {
    const double d = *nearest + noise;
    if (d <= us.max_range_m) reading.distance_m = std::max(us.min_range_m, d);
  }
  reading.distance_m = faults_.Echo(reading.distance_m);
  return reading;
}

}  // namespace otslam::sim
