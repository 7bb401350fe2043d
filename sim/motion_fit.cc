#include "sim/motion_fit.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "sim/motion_experiment.h"
#include "sim/nelder_mead.h"

namespace otslam::sim {
namespace {

double Logit(double p) { return std::log(p / (1.0 - p)); }
double Logistic(double x) { return 1.0 / (1.0 + std::exp(-x)); }

RobotModel Quiet(RobotModel model) {
  for (int k = 0; k < 3; ++k) model.variation[k] = {0.0, 0.0, 0.0};
  return model;
}

// The means stage's parameters, in an unconstrained space.
std::vector<double> EncodeMeans(const RobotModel& m) {
  return {std::log(m.motor.no_load_speed_mps),
          std::log(m.motor.stall_force_n),
          std::log(m.motor.reflected_mass_kg),
          Logit(std::clamp(m.motor.gear_friction_n / m.motor.stall_force_n, 0.01, 0.9)),
          Logit(std::clamp(m.motor.release_brake, 0.01, 0.99)),
          std::log(m.friction.longitudinal),
          std::log(m.friction.lateral),
          std::log(m.friction.slip_smoothing_mps),
          std::log(m.YawInertia())};
}

RobotModel DecodeMeans(RobotModel m, const std::vector<double>& x) {
  m.motor.no_load_speed_mps = std::exp(x[0]);
  m.motor.stall_force_n = std::exp(x[1]);
  m.motor.reflected_mass_kg = std::clamp(std::exp(x[2]), 0.005, 5.0);
  m.motor.gear_friction_n = m.motor.stall_force_n * std::min(Logistic(x[3]), 0.95);
  m.motor.release_brake = Logistic(x[4]);
  m.friction.longitudinal = std::clamp(std::exp(x[5]), 0.05, 3.0);
  m.friction.lateral = std::clamp(std::exp(x[6]), 0.05, 3.0);
  m.friction.slip_smoothing_mps = std::clamp(std::exp(x[7]), 0.005, 0.5);
  m.chassis.yaw_inertia_kgm2 = std::clamp(std::exp(x[8]), 1e-3, 0.1);
  return m;
}

double Quantity(motion::MotionKind kind, const motion::MotionMeasure& m) {
  return kind == motion::MotionKind::kStraight ? m.cm : m.deg;
}

// Stage 2: predicted sd of each row from its sensitivities to the duration and to each side's
// speed, fitted to the measured sds.
struct RowSensitivity {
  motion::MotionKind kind = motion::MotionKind::kTurn;
  double d_duration = 0.0;  // quantity per second of extra motor time
  double d_common = 0.0;    // quantity per relative speed of both sides together
  double d_sides2 = 0.0;    // sum of squared sensitivities to the two sides' relative speed
  double measured_sd = 0.0;
};

std::vector<RowSensitivity> Sensitivities(const RobotModel& model,
                                          const std::array<motion::MotionTable, 3>& tables,
                                          double settle_s) {
  const RobotModel quiet = Quiet(model);
  constexpr double kDt = 0.01, kDs = 0.05;
  std::vector<RowSensitivity> rows;
  for (motion::MotionKind kind : motion::kMotionKinds) {
    for (const motion::MotionRow& row : tables[static_cast<int>(kind)].rows) {
      auto q = [&](const RunDeviation& d) {
        return Quantity(kind, SimulateRun(quiet, kind, row.t_s, d, settle_s));
      };
      RowSensitivity s;
      s.kind = kind;
      s.d_duration = (q({kDt, 1, 1}) - q({-kDt, 1, 1})) / (2 * kDt);
      const double dl = (q({0, 1 + kDs, 1}) - q({0, 1 - kDs, 1})) / (2 * kDs);
      const double dr = (q({0, 1, 1 + kDs}) - q({0, 1, 1 - kDs})) / (2 * kDs);
      s.d_sides2 = dl * dl + dr * dr;
      s.d_common = (q({0, 1 + kDs, 1 + kDs}) - q({0, 1 - kDs, 1 - kDs})) / (2 * kDs);
      s.measured_sd = motion::BarQuantityOf(kind, row).sd;
      rows.push_back(s);
    }
  }
  return rows;
}

// Stage 3: the 0.5 s turn's mean angle with the supply scaled by `factor`.
double TurnAngleAt(const RobotModel& model, double factor, double settle_s) {
  RobotModel scaled = Quiet(model);
  scaled.drive.primitive_duty = std::min(1.0, model.drive.primitive_duty * factor);
  return SimulateRun(scaled, motion::MotionKind::kTurn, 0.5, {}, settle_s).deg;
}

// The supply factor at which a 0.5 s turn reaches `target_deg` (bisection; the angle grows with
// the supply).
double FactorForTurn(const RobotModel& model, double target_deg, double settle_s) {
  double lo = 0.2, hi = 1.0 / model.drive.primitive_duty;
  for (int i = 0; i < 40; ++i) {
    const double mid = (lo + hi) / 2;
    (TurnAngleAt(model, mid, settle_s) < target_deg ? lo : hi) = mid;
  }
  return (lo + hi) / 2;
}

const motion::MotionRow& TurnRow(double t_s) {
  for (const motion::MotionRow& row :
       motion::ThesisMotionTables()[static_cast<int>(motion::MotionKind::kTurn)].rows) {
    if (std::abs(row.t_s - t_s) < 1e-9) return row;
  }
  return motion::ThesisMotionTables()[0].rows.front();
}

// Stage 3: the thesis's battery observation, solved for the driver's drop and the nominal level.
void FitBattery(RobotModel* model, double settle_s, MotionFitReport* out, std::ostream& log) {
  out->full_factor = FactorForTurn(*model, TurnRow(0.6).deg_mean, settle_s);
  out->low_factor = FactorForTurn(*model, TurnRow(0.4).deg_mean, settle_s);
  BatteryModel& b = model->battery;
  const double v_low = b.empty_v + (b.full_v - b.empty_v) * b.low_level;
  const double span = (b.full_v - v_low) / (out->full_factor - out->low_factor);  // V_nom - drop
  const double drop = b.full_v - out->full_factor * span;
  const double nominal_level = (drop + span - b.empty_v) / (b.full_v - b.empty_v);
  RobotModel with_battery = *model;
  with_battery.motor.driver_drop_v = drop;
  with_battery.battery.nominal_level = nominal_level;
  out->battery_ok = out->full_factor > out->low_factor && with_battery.IsValid(nullptr);
  if (out->battery_ok) *model = with_battery;
  log << "battery: a 0.5 s turn matches the 0.6 s row at supply x" << out->full_factor
      << " and the 0.4 s row at x" << out->low_factor << "; "
      << (out->battery_ok ? "driver drop " + std::to_string(drop) + " V, nominal level " +
                                std::to_string(nominal_level)
                          : std::string("no physical drop and nominal level fit; kept"))
      << "\n";
}

}  // namespace

double MotionMeanCost(const RobotModel& model, const std::array<motion::MotionTable, 3>& tables,
                      double settle_s) {
  const RobotModel quiet = Quiet(model);
  double cost = 0.0;
  for (motion::MotionKind kind : motion::kMotionKinds) {
    for (const motion::MotionRow& row : tables[static_cast<int>(kind)].rows) {
      motion::MotionRow simulated;
      const motion::MotionMeasure m = SimulateRun(quiet, kind, row.t_s, {}, settle_s);
      simulated.deg_mean = m.deg;
      simulated.cm_mean = m.cm;
      const double tolerance = motion::CheckBar(kind, row, simulated).mean_tolerance;
      const double e = std::abs(motion::BarQuantityOf(kind, simulated).mean -
                                motion::BarQuantityOf(kind, row).mean) /
                       tolerance;
      const double beyond = std::max(0.0, e - 0.8);
      cost += e * e + 20.0 * beyond * beyond;
    }
  }
  return cost;
}

RobotModel FitMotionModel(const RobotModel& start, const MotionFitOptions& options,
                          MotionFitReport* report) {
  std::ostringstream log;
  log.precision(4);
  RobotModel model = start;

  // 1. Means.
  const double before = MotionMeanCost(model, options.tables, options.settle_s);
  // Nelder-Mead stalls on this piecewise-smooth cost; restarting from the best point with a
  // fresh simplex is the usual cure.
  NelderMeadOptions nm;
  nm.initial_step = 0.15;
  std::vector<double> means_x = EncodeMeans(model);
  double best_cost = before;
  int evaluations = 0;
  for (int restart = 0; restart < 4 && evaluations < options.max_evaluations; ++restart) {
    nm.max_evaluations = (options.max_evaluations - evaluations) / (4 - restart);
    const NelderMeadResult means = MinimizeNelderMead(
        [&](const std::vector<double>& candidate_x) {
          const RobotModel candidate = DecodeMeans(model, candidate_x);
          return candidate.IsValid(nullptr)
                     ? MotionMeanCost(candidate, options.tables, options.settle_s)
                     : 1e12;
        },
        means_x, nm);
    evaluations += means.evaluations;
    if (means.cost < best_cost) {
      best_cost = means.cost;
      means_x = means.x;
    }
    log << "means, round " << restart + 1 << ": cost " << means.cost << " after " << evaluations
        << " evaluations\n";
  }
  model = DecodeMeans(model, means_x);
  int row_count = 0;
  for (const motion::MotionTable& table : options.tables) {
    row_count += static_cast<int>(table.rows.size());
  }
  log << "means: cost " << before << " -> " << best_cost << " over " << row_count << " rows\n";

  // 2. Spread, each kind of primitive on its own.
  const std::vector<RowSensitivity> rows = Sensitivities(model, options.tables, options.settle_s);
  for (motion::MotionKind kind : motion::kMotionKinds) {
    CommandVariation& variation = model.variation[static_cast<int>(kind)];
    auto spread_cost = [&](const std::vector<double>& x) {
      const double sd_t = std::exp(x[0]), sd_c = std::exp(x[1]), sd_s = std::exp(x[2]);
      double cost = 0.0;
      for (const RowSensitivity& r : rows) {
        if (r.kind != kind) continue;
        const double predicted =
            std::sqrt(r.d_duration * r.d_duration * sd_t * sd_t +
                      r.d_common * r.d_common * sd_c * sd_c + r.d_sides2 * sd_s * sd_s);
        // Log-ratio to the measured sd, and steeply beyond 1.6x (the bar allows 2x; ten runs
        // per row scatter the sample sd by about a quarter).
        const double e = std::abs(std::log(std::max(predicted, 1e-9) / r.measured_sd));
        const double beyond = std::max(0.0, e - std::log(1.6));
        cost += e * e + 20.0 * beyond * beyond;
      }
      return cost;
    };
    NelderMeadOptions nm2;
    nm2.initial_step = 0.5;
    nm2.max_evaluations = 400;
    const NelderMeadResult spread =
        MinimizeNelderMead(spread_cost,
                           {std::log(std::max(variation.duration_sd_s, 1e-3)),
                            std::log(std::max(variation.common_speed_sd, 1e-3)),
                            std::log(std::max(variation.side_speed_sd, 1e-3))},
                           nm2);
    variation.duration_sd_s = std::min(0.2, std::exp(spread.x[0]));
    variation.common_speed_sd = std::min(0.49, std::exp(spread.x[1]));
    variation.side_speed_sd = std::min(0.49, std::exp(spread.x[2]));
    log << "spread, " << motion::MotionKindName(kind) << ": duration sd " << variation.duration_sd_s
        << " s, common speed sd " << variation.common_speed_sd << ", side speed sd "
        << variation.side_speed_sd << " (cost " << spread.cost << ")\n";
  }

  // 3. Battery.
  MotionFitReport local;
  MotionFitReport& out = report ? *report : local;
  out.mean_cost_before = before;
  out.evaluations = evaluations;
  if (options.fit_battery) {
    FitBattery(&model, options.settle_s, &out, log);
  } else {
    log << "battery: kept as it was (the tables were measured at the model's nominal level)\n";
  }
  out.mean_cost_after = MotionMeanCost(model, options.tables, options.settle_s);
  out.log = log.str();
  return model;
}

}  // namespace otslam::sim
