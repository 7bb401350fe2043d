// The simulated robot's physical description: chassis, wheel contacts, motors, friction,
// per-command variation, battery, camera mount, ultrasonic sensor. One file per robot
// (robots/README.md documents every field and its unit); the default robots/k0073.yaml is the
// one `otslam fit-motion` calibrated against the thesis's timing tables. SI units throughout.
#pragma once

#include <Eigen/Core>
#include <array>
#include <filesystem>
#include <string>

namespace otslam::sim {

struct ChassisModel {
  double length_m = 0.23;  // footprint along x (the collision box)
  double width_m = 0.15;   // footprint along y
  double height_m = 0.12;  // for drawing the robot in other cameras
  double mass_kg = 1.1;    // with batteries
  // Yaw moment of inertia about the centre, kg m^2; 0 means a uniform box of the footprint.
  double yaw_inertia_kgm2 = 0.0;
};

// Wheel contact points in the robot frame B (docs/conventions.md), metres.
inline constexpr int kFrontLeft = 0, kRearLeft = 1, kFrontRight = 2, kRearRight = 3;
inline constexpr int kNumWheels = 4;

// One DC gear motor model per side (the two motors of a side are wired in parallel and share one
// speed). Figures are at the wheel surface and at the nominal battery level.
struct MotorModel {
  double no_load_speed_mps = 0.6;  // surface speed at full duty, no load
  double stall_force_n = 4.0;      // surface force of one side at full duty, standing still
  double reflected_mass_kg = 0.1;  // rotor, gears and wheels as seen at the surface (lag)
  double gear_friction_n = 0.3;    // Coulomb friction of one side's gearboxes, at the surface
  // A released side (duty 0: stop, and the idle side of an arc turn) brakes by this fraction of
  // the shorted motor's back-EMF (0 coasts, 1 is a full electrical brake).
  double release_brake = 0.5;
  double driver_drop_v = 3.0;    // lost in the motor driver: speed scales with V - drop
  double stall_current_a = 1.5;  // one side's current at stall, full duty (battery drain)
};

// Coulomb friction at each contact, with the slip direction smoothed below slip_smoothing_mps
// (a regularised friction ellipse): a skid-steer turn needs the wheels to slide sideways.
struct FrictionModel {
  double longitudinal = 0.8;
  double lateral = 0.6;
  double slip_smoothing_mps = 0.02;
};

// Random variation drawn once per timed primitive, for each kind of primitive on its own: a turn
// in place skids all four wheels sideways, an arc pivots on its stopped side, a straight run
// only rolls, so each meets the floor differently and the thesis measured a different spread for
// each (the sd columns of Tables 3.3-3.5). The effective duration spread holds the Pi's timing
// and the motors' start, which also differ with the load.
struct CommandVariation {
  double duration_sd_s = 0.01;    // the motors run for t + N(0, sd)
  double common_speed_sd = 0.02;  // relative, both sides together (supply, grip of the floor)
  double side_speed_sd = 0.03;    // relative, each side independently
};

struct VariationModel {
  CommandVariation turn;      // turn left, turn right
  CommandVariation arc;       // arc left, arc right
  CommandVariation straight;  // forward, backward

  // By kind in the tables' order, as motion::MotionKind counts: 0 turn, 1 arc, 2 straight.
  CommandVariation& operator[](int kind);
  const CommandVariation& operator[](int kind) const;
};
// The kinds' keys in the file, in the same order.
inline constexpr std::array<const char*, 3> kVariationKinds = {"turn", "arc", "straight"};

struct BatteryModel {
  double full_v = 8.4;  // two Li-ion cells
  double empty_v = 6.0;
  // State of charge (0..1) of the named levels; "nominal" is where the thesis's tables hold.
  double nominal_level = 0.5;
  double low_level = 0.05;
  double capacity_ah = 2.0;
  double idle_current_a = 0.5;  // the Pi, the camera, the servo at rest
};

struct DriveModel {
  double primitive_duty = 0.5;  // duty of timed primitives (the vendor's default PWM)
  double max_duration_s = 2.0;  // longer timed primitives are refused
};

struct CameraMountModel {
  double height_m = 0.14;   // optical centre above the floor
  double forward_m = 0.09;  // optical centre ahead of the robot frame's origin
  double pan_min_rad = -1.5707963267948966;
  double pan_max_rad = 1.5707963267948966;
  double pan_speed_radps = 5.0;  // servo slew rate
  double pan_settle_s = 0.05;    // after the slew
  double photo_time_s = 0.25;    // exposure and transfer, simulated time per photo
};

struct UltrasonicModel {
  Eigen::Vector2d position_m = Eigen::Vector2d(0.11, 0.0);  // in B
  double yaw_rad = 0.0;                                     // beam axis from B's x
  double cone_rad = 0.26;                                   // full beam angle
  int rays = 7;                                             // spread evenly over the cone
  double min_range_m = 0.02;
  double max_range_m = 4.0;
  double noise_sd_m = 0.003;
  double missed_echo_probability = 0.02;
  double measure_time_s = 0.06;  // echo flight and the median of readings
};

// Marker stuck on the robot's top (the thesis's characterisation marker), drawn by the renderer.
struct BackMarkerModel {
  int id = 1;
  double side_m = 0.10;
  double quiet_zone_m = 0.025;
  Eigen::Vector2d position_m = Eigen::Vector2d(-0.03, 0.0);  // centre, in B (on the top face)
};

struct RobotModel {
  std::filesystem::path file;  // where it was loaded from, for messages
  std::string name = "robot";
  ChassisModel chassis;
  std::array<Eigen::Vector2d, kNumWheels> wheels = {
      Eigen::Vector2d(0.065, 0.072), Eigen::Vector2d(-0.065, 0.072), Eigen::Vector2d(0.065, -0.072),
      Eigen::Vector2d(-0.065, -0.072)};
  MotorModel motor;
  FrictionModel friction;
  VariationModel variation;
  BatteryModel battery;
  DriveModel drive;
  CameraMountModel camera;
  UltrasonicModel ultrasonic;
  BackMarkerModel back_marker;
  double physics_step_s = 0.001;  // fixed Box2D step

  // Yaw inertia with the uniform-box default resolved.
  double YawInertia() const;
  // False with a reason when a value is out of its physical range or the parts do not fit
  // together (a wheel outside the chassis, left wheels not on the left, a step over 1 ms ...).
  bool IsValid(std::string* error) const;
};

// Throws io::InputError naming the file, the line and the field.
RobotModel LoadRobotModel(const std::filesystem::path& file);
RobotModel ParseRobotModel(const std::string& text, const std::filesystem::path& origin);
// The model as YAML in the documented schema (what LoadRobotModel reads back); `header` goes
// first as comment lines.
std::string RobotModelToYaml(const RobotModel& model, const std::string& header);
// Written atomically.
void SaveRobotModel(const std::filesystem::path& file, const RobotModel& model,
                    const std::string& header);

}  // namespace otslam::sim
