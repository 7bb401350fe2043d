#include "sim/skid_steer.h"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace otslam::sim {
namespace {

constexpr double kGravity = 9.81;
constexpr double kU = kBox2dUnitsPerMetre;
constexpr int kVelocityIterations = 8;
constexpr int kPositionIterations = 3;
// A released robot slower than this stands still: 1 um/s, and a wheel 10 cm from the centre
// as slow.
constexpr double kRestSpeedMps = 1e-6;
constexpr double kRestYawRateRadps = 1e-5;
// A friction sub-step is at most this fraction of the chassis's slip time constant: at 1 ms,
// two sub-steps, whose turns and runs stay within 0.2 degree and 0.1 cm of a fine integration.
constexpr double kSubstepOfTau = 0.05;

b2Vec2 ToB2(const Eigen::Vector2d& p) {
  return b2Vec2(static_cast<float>(p.x() * kU), static_cast<float>(p.y() * kU));
}
Eigen::Vector2d FromB2(const b2Vec2& p) { return {p.x / kU, p.y / kU}; }

// One step of a side's surface speed under `force`, with Coulomb gear friction that holds a
// stopped side until the force exceeds it and never reverses it within a step. `step_per_mass`
// is the step over the side's reflected mass, shortened by the force's damping (below).
double GearStep(double speed, double force, double friction, double step_per_mass) {
  if (speed == 0.0) {
    if (std::abs(force) <= friction) return 0.0;
    return step_per_mass * (force - std::copysign(friction, force));
  }
  const double next = speed + step_per_mass * (force - std::copysign(friction, speed));
  return (next > 0.0) == (speed > 0.0) ? next : 0.0;
}

}  // namespace

class SkidSteer::ContactListener : public b2ContactListener {
 public:
  ContactListener(const b2Body* chassis, const std::vector<std::string>* names)
      : chassis_(chassis), names_(names) {}

  void BeginContact(b2Contact* contact) override {
    b2Fixture* a = contact->GetFixtureA();
    b2Fixture* b = contact->GetFixtureB();
    if (b->GetBody() == chassis_) std::swap(a, b);
    if (a->GetBody() != chassis_) return;
    b2WorldManifold manifold;
    contact->GetWorldManifold(&manifold);
    const b2Vec2 point =
        contact->GetManifold()->pointCount > 0 ? manifold.points[0] : chassis_->GetPosition();
    const b2Vec2 v = chassis_->GetLinearVelocityFromWorldPoint(point);
    Touch touch;
    touch.what = (*names_)[b->GetUserData().pointer - 1];
    touch.speed_mps = std::abs(b2Dot(v, manifold.normal)) / kU;
    touch.point = FromB2(point);
    touches.push_back(std::move(touch));
  }

  std::vector<Touch> touches;

 private:
  const b2Body* chassis_;
  const std::vector<std::string>* names_;
};

SkidSteer::SkidSteer(const World& world, const RobotModel& model, const geometry::Pose2& start)
    : model_(model), world_(std::make_unique<b2World>(b2Vec2(0.0f, 0.0f))) {
  world_->SetAllowSleeping(false);

  // Walls: one box per edge of the inner outline, lying outside it.
  b2BodyDef static_def;
  b2Body* statics = world_->CreateBody(&static_def);
  const auto& poly = world.walls.polygon;
  const double half_t = world.walls.thickness_m / 2;
  for (size_t i = 0; i < poly.size(); ++i) {
    const Eigen::Vector2d a = poly[i], b = poly[(i + 1) % poly.size()];
    const Eigen::Vector2d along = (b - a).normalized();
    const Eigen::Vector2d outward(along.y(), -along.x());  // right of a counter-clockwise edge
    // Extend each box by the thickness so that corners are closed.
    AddStaticBox(statics, (a + b) / 2 + outward * half_t, (b - a).norm() / 2 + 2 * half_t, half_t,
                 std::atan2(along.y(), along.x()), "wall " + std::to_string(i));
  }
  for (const Box& box : world.boxes) {
    AddStaticBox(statics, {box.pose.x, box.pose.y}, box.size_m.x() / 2, box.size_m.y() / 2,
                 box.pose.yaw, "box " + box.name);
  }

  b2BodyDef def;
  def.type = b2_dynamicBody;
  def.position = ToB2({start.x, start.y});
  def.angle = static_cast<float>(start.yaw);
  def.allowSleep = false;
  chassis_ = world_->CreateBody(&def);
  b2PolygonShape shape;
  shape.SetAsBox(static_cast<float>(model.chassis.length_m / 2 * kU),
                 static_cast<float>(model.chassis.width_m / 2 * kU));
  b2FixtureDef fixture;
  fixture.shape = &shape;
  fixture.density = 1.0f;
  fixture.friction = 0.3f;  // chassis against walls
  fixture.restitution = 0.0f;
  chassis_->CreateFixture(&fixture);
  b2MassData mass;
  mass.mass = static_cast<float>(model.chassis.mass_kg);
  mass.center = b2Vec2(0.0f, 0.0f);
  mass.I = static_cast<float>(model.YawInertia() * kU * kU);
  chassis_->SetMassData(&mass);

  listener_ = std::make_unique<ContactListener>(chassis_, &fixture_names_);
  world_->SetContactListener(listener_.get());
  substeps_ = FrictionSubsteps();
}

SkidSteer::~SkidSteer() = default;

void SkidSteer::AddStaticBox(b2Body* body, const Eigen::Vector2d& centre, double half_x,
                             double half_y, double angle, std::string name) {
  b2PolygonShape shape;
  shape.SetAsBox(static_cast<float>(half_x * kU), static_cast<float>(half_y * kU), ToB2(centre),
                 static_cast<float>(angle));
  b2FixtureDef fixture;
  fixture.shape = &shape;
  fixture.friction = 0.3f;
  fixture_names_.push_back(std::move(name));
  fixture.userData.pointer = fixture_names_.size();
  body->CreateFixture(&fixture);
}

int SkidSteer::FrictionSubsteps() const {
  // Near zero slip each friction force acts like a damper of gain mu N / smoothing; the chassis's
  // explicit update is stable when a sub-step is well below the resulting time constant (the
  // sides' far faster ones are taken semi-implicitly).
  const double normal = model_.chassis.mass_kg * kGravity / kNumWheels;
  const double mu = std::max(model_.friction.longitudinal, model_.friction.lateral);
  const double gain = mu * normal / model_.friction.slip_smoothing_mps;
  const double body_tau = model_.chassis.mass_kg / kNumWheels / gain;
  return std::max(1,
                  static_cast<int>(std::ceil(model_.physics_step_s / (kSubstepOfTau * body_tau))));
}

void SkidSteer::SetDuty(double left, double right) {
  duty_ = {std::clamp(left, -1.0, 1.0), std::clamp(right, -1.0, 1.0)};
}

void SkidSteer::SetScrape(double left_n, double right_n) {
  assert(left_n >= 0.0 && right_n >= 0.0);
  scrape_n_ = {left_n, right_n};
}

bool SkidSteer::Released() const {
  return duty_[0] == 0.0 && duty_[1] == 0.0 && side_speed_mps_[0] == 0.0 &&
         side_speed_mps_[1] == 0.0;
}

bool SkidSteer::AtRest() const {
  if (!Released()) return false;
  const b2Vec2 v = chassis_->GetLinearVelocity();
  if (v.x != 0.0f || v.y != 0.0f || chassis_->GetAngularVelocity() != 0.0f) return false;
  for (const b2ContactEdge* edge = chassis_->GetContactList(); edge != nullptr; edge = edge->next) {
    if (edge->contact->IsTouching()) return false;
  }
  return true;
}

void SkidSteer::Step(double motor_factor) {
  // At rest every force below is exactly zero and Box2D would integrate zero velocities: the
  // step would leave every number as it is, so it is skipped.
  if (AtRest()) {
    motor_current_a_ = 0.0;
    return;
  }
  const MotorModel& motor = model_.motor;
  const FrictionModel& friction = model_.friction;
  const double h = model_.physics_step_s / substeps_;
  const double mass = model_.chassis.mass_kg;
  const double inertia = model_.YawInertia();
  const double normal = mass * kGravity / kNumWheels;
  const double eps2 = friction.slip_smoothing_mps * friction.slip_smoothing_mps;

  const double yaw = chassis_->GetAngle();
  const double c = std::cos(yaw), s = std::sin(yaw);
  const b2Vec2 v_b2 = chassis_->GetLinearVelocity();
  double vx = v_b2.x / kU, vy = v_b2.y / kU;
  double w = chassis_->GetAngularVelocity();
  double current = 0.0;

  // The wheels' contact points in the world frame: the chassis turns by the step's end only.
  std::array<double, kNumWheels> rx, ry;
  for (int i = 0; i < kNumWheels; ++i) {
    rx[i] = c * model_.wheels[i].x() - s * model_.wheels[i].y();
    ry[i] = s * model_.wheels[i].x() + c * model_.wheels[i].y();
  }
  for (int k = 0; k < substeps_; ++k) {
    double fx = 0.0, fy = 0.0, torque = 0.0;
    std::array<double, 2> reaction{0.0, 0.0};
    // How fast each side's force falls as the side speeds up (N per m/s): the ground's pull on
    // its wheels and the motor's back-EMF.
    std::array<double, 2> damping{0.0, 0.0};
    for (int i = 0; i < kNumWheels; ++i) {
      const int side = (i == kFrontLeft || i == kRearLeft) ? 0 : 1;
      const double cvx = vx - w * ry[i], cvy = vy + w * rx[i];  // contact point velocity
      const double slip_long = c * cvx + s * cvy - side_speed_mps_[side];
      const double slip_lat = -s * cvx + c * cvy;
      const double slip2 = slip_long * slip_long + slip_lat * slip_lat + eps2;
      const double scale = normal / std::sqrt(slip2);
      const double f_long = -friction.longitudinal * slip_long * scale;
      const double f_lat = -friction.lateral * slip_lat * scale;
      double wfx = c * f_long - s * f_lat;
      double wfy = s * f_long + c * f_lat;
      if (scrape_n_[side] != 0.0) {
        // The scrape rubs on the point's motion over the ground, not on its slip.
        const double rub = 0.5 * scrape_n_[side] / std::sqrt(cvx * cvx + cvy * cvy + eps2);
        wfx -= rub * cvx;
        wfy -= rub * cvy;
      }
      fx += wfx;
      fy += wfy;
      torque += rx[i] * wfy - ry[i] * wfx;
      reaction[side] -= f_long;
      damping[side] += friction.longitudinal * scale * (slip_lat * slip_lat + eps2) / slip2;
    }
    for (int side = 0; side < 2; ++side) {
      // DC motor: force falls linearly with speed (back-EMF); a released side brakes by a
      // fraction of the shorted motor's back-EMF.
      const double emf = side_speed_mps_[side] / motor.no_load_speed_mps;
      const bool driven = duty_[side] != 0.0;
      const double emf_gain = driven ? 1.0 : motor.release_brake;
      const double drive =
          motor.stall_force_n * ((driven ? duty_[side] * motor_factor : 0.0) - emf_gain * emf);
      damping[side] += emf_gain * motor.stall_force_n / motor.no_load_speed_mps;
      // Torque is proportional to current; under PWM the battery supplies the duty's share.
      current += motor.stall_current_a * std::abs(drive / motor.stall_force_n * duty_[side]);
      // Semi-implicit: a side's 5 g of reflected mass against that damping settles within a
      // tenth of a millisecond, which an explicit step would have to resolve; this step takes the
      // force at the step's end, linearised, and is stable at any length.
      const double step_per_mass = h / motor.reflected_mass_kg;
      side_speed_mps_[side] =
          GearStep(side_speed_mps_[side], drive + reaction[side], motor.gear_friction_n,
                   step_per_mass / (1.0 + step_per_mass * damping[side]));
    }
    vx += h * fx / mass;
    vy += h * fy / mass;
    w += h * torque / inertia;
  }
  motor_current_a_ = current / substeps_;
  // Stiction: under the regularised friction a released robot with its wheels held creeps on
  // (a time constant of about 0.1 s) without ever stopping; below these speeds it stands, and
  // the steps it stands for are skipped (half of a thesis run's steps: photos, servo, waits).
  if (Released() && std::hypot(vx, vy) < kRestSpeedMps && std::abs(w) < kRestYawRateRadps) {
    vx = vy = w = 0.0;
  }

  chassis_->SetLinearVelocity(b2Vec2(static_cast<float>(vx * kU), static_cast<float>(vy * kU)));
  chassis_->SetAngularVelocity(static_cast<float>(w));
  world_->Step(static_cast<float>(model_.physics_step_s), kVelocityIterations, kPositionIterations);
}

geometry::Pose2 SkidSteer::Pose() const {
  const Eigen::Vector2d p = FromB2(chassis_->GetPosition());
  return {p.x(), p.y(), geometry::WrapAngle(chassis_->GetAngle())};
}

Eigen::Vector2d SkidSteer::Velocity() const { return FromB2(chassis_->GetLinearVelocity()); }

double SkidSteer::YawRate() const { return chassis_->GetAngularVelocity(); }

void SkidSteer::Place(const geometry::Pose2& pose) {
  chassis_->SetTransform(ToB2({pose.x, pose.y}), static_cast<float>(pose.yaw));
  chassis_->SetLinearVelocity(b2Vec2(0.0f, 0.0f));
  chassis_->SetAngularVelocity(0.0f);
  side_speed_mps_ = {0.0, 0.0};
}

std::optional<double> SkidSteer::CastRay(const Eigen::Vector2d& from, double yaw_rad,
                                         double max_m) const {
  class Closest : public b2RayCastCallback {
   public:
    explicit Closest(const b2Body* skip) : skip_(skip) {}
    float ReportFixture(b2Fixture* fixture, const b2Vec2&, const b2Vec2&, float fraction) override {
      if (fixture->GetBody() == skip_) return -1.0f;  // ignore, continue
      best = std::min(best, fraction);
      return fraction;  // clip the ray here and keep looking for closer hits
    }
    float best = 2.0f;

   private:
    const b2Body* skip_;
  };
  Closest callback(chassis_);
  const Eigen::Vector2d to = from + max_m * Eigen::Vector2d(std::cos(yaw_rad), std::sin(yaw_rad));
  world_->RayCast(&callback, ToB2(from), ToB2(to));
  if (callback.best > 1.0f) return std::nullopt;
  return callback.best * max_m;
}

std::vector<Touch> SkidSteer::TakeTouches() {
  std::vector<Touch> out;
  out.swap(listener_->touches);
  return out;
}

}  // namespace otslam::sim

// Box2D 2.4 times each stage of every b2World::Step for b2World::GetProfile, reading the wall
// clock (gettimeofday) about ten times a step. Nothing here reads the profile, and on this
// virtual machine those reads were a tenth of the scripted drive's CPU (perf, sim_bench). These
// definitions take the place of the library's (its own calls go through its PLT), so the
// simulator reads no wall clock and the profile stays zero (SkidSteer.Box2DsProfileTimersAreOff).
b2Timer::b2Timer() : m_start_sec(0), m_start_usec(0) {}
void b2Timer::Reset() {}
float b2Timer::GetMilliseconds() const { return 0.0f; }
