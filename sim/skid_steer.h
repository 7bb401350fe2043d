// Top-down Box2D physics of a skid-steer car: one chassis body on a frictionless plane (zero
// gravity), pushed by wheel forces at its four contact points, with the walls and boxes of the
// world as static bodies. The wheels are not bodies: each side's two wheels share one surface
// speed driven by a DC motor model, and each contact applies Coulomb friction against its slip
// (regularised below a small slip speed), so turning in place makes the wheels skid sideways.
// Box2D integrates the pose and resolves collisions; touches of walls and boxes are reported.
//
// Box2D works in its own length unit (kBox2dUnitsPerMetre) so that its fixed slops (0.5 cm
// and a 1 cm polygon skin at one unit per metre) shrink to millimetres at the robot's scale.
#pragma once

#include <box2d/box2d.h>

#include <Eigen/Core>
#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/geometry/pose2.h"
#include "sim/robot_model.h"
#include "sim/world.h"

namespace otslam::sim {

inline constexpr double kBox2dUnitsPerMetre = 10.0;

// The chassis touched something static.
struct Touch {
  std::string what;                                 // "wall 3" (edge from polygon[3]), "box b1"
  double speed_mps = 0.0;                           // approach speed along the contact normal
  Eigen::Vector2d point = Eigen::Vector2d::Zero();  // world frame, metres
};

class SkidSteer {
 public:
  SkidSteer(const World& world, const RobotModel& model, const geometry::Pose2& start);
  ~SkidSteer();
  SkidSteer(const SkidSteer&) = delete;
  SkidSteer& operator=(const SkidSteer&) = delete;

  // Duty per side in [-1, 1], positive forward; 0 brakes (the driver shorts the motor).
  void SetDuty(double left, double right);
  // Something rubs on each side's wheels (a wall the robot runs along, a fender on a tyre):
  // Coulomb friction of this many newtons per side, shared by its two wheels' contact points,
  // against each point's velocity (regularised like the wheels' slip). Zero by default.
  void SetScrape(double left_n, double right_n);
  // One fixed step of model.physics_step_s. `motor_factor` scales the motors' supply
  // (Battery::MotorFactor()).
  void Step(double motor_factor);

  geometry::Pose2 Pose() const;
  Eigen::Vector2d Velocity() const;  // world frame, m/s
  double YawRate() const;            // rad/s
  // Battery current of both motors during the last step, A.
  double MotorCurrent() const { return motor_current_a_; }
  // Puts the robot at `pose`, at rest (experiment set-up, never part of a run).
  void Place(const geometry::Pose2& pose);
  // Distance to the first wall or box along the ray, world frame, or nothing within `max_m`.
  std::optional<double> CastRay(const Eigen::Vector2d& from, double yaw_rad, double max_m) const;
  // Touches since the last call.
  std::vector<Touch> TakeTouches();

 private:
  class ContactListener;
  void AddStaticBox(b2Body* body, const Eigen::Vector2d& centre, double half_x, double half_y,
                    double angle, std::string name);
  // No motor drives and the gear friction holds both sides' wheels.
  bool Released() const;
  // Released, the chassis still and touching nothing: a step would change nothing.
  bool AtRest() const;
  // How many friction sub-steps a physics step needs for the chassis's explicit friction update
  // to stay stable and within a fine integration.
  int FrictionSubsteps() const;

  RobotModel model_;
  std::unique_ptr<b2World> world_;
  std::unique_ptr<ContactListener> listener_;
  b2Body* chassis_ = nullptr;
  std::vector<std::string> fixture_names_;          // fixture user data is 1 + an index here
  std::array<double, 2> duty_{0.0, 0.0};            // left, right
  std::array<double, 2> scrape_n_{0.0, 0.0};        // left, right
  std::array<double, 2> side_speed_mps_{0.0, 0.0};  // wheel surface speed per side
  double motor_current_a_ = 0.0;
  int substeps_ = 1;
};

}  // namespace otslam::sim
