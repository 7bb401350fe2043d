// `otslam fit-motion`: tunes a robot model's motor, friction and variation parameters until the
// simulated motion characterisation (on ground truth) matches the thesis's Tables 3.3-3.5, and
// its battery parameters until the thesis's battery observation holds (full charge: a 0.5 s turn
// like the 0.6 s row; nearly flat: like the 0.4 s row). Three stages:
//   1. means: Nelder-Mead over the motor and friction parameters and the chassis's yaw inertia,
//      on runs without variation;
//   2. spread: for each kind of primitive, its duration, common-speed and side-speed sds from
//      each row's sensitivities (finite differences), matched to the measured sds on a log scale;
//   3. battery: the supply factors that move a 0.5 s turn onto the 0.6 s and 0.4 s rows, solved
//      for the motor driver's voltage drop and the nominal state of charge.
#pragma once

#include <array>
#include <cstdint>
#include <string>

#include "core/motion/motion_tables.h"
#include "sim/robot_model.h"

namespace otslam::sim {

struct MotionFitOptions {
  int max_evaluations = 400;  // of the means' cost (each simulates every table row once)
  double settle_s = 0.5;
  // What to fit to: the thesis's tables, or a robot's own (motion::LoadMotionTables).
  std::array<motion::MotionTable, 3> tables = motion::ThesisMotionTables();
  // Stage 3 holds the thesis's battery observation, which belongs to the thesis's robot; fitting
  // a robot's own tables leaves the battery parameters as they were (its tables were measured
  // at the level the model calls nominal).
  bool fit_battery = true;
};

struct MotionFitReport {
  double mean_cost_before = 0.0;
  double mean_cost_after = 0.0;
  int evaluations = 0;
  double full_factor = 0.0;  // supply factor at full charge that matches the 0.6 s row
  double low_factor = 0.0;   // ... and when nearly flat, the 0.4 s row
  bool battery_ok = false;   // false: the battery stage found no physical solution, or did not
                             // run (options.fit_battery); the battery was kept as it was
  std::string log;           // what each stage did, for people
};

// The cost the means stage minimises: the sum over rows of (error / bar tolerance)^2, plus a
// steep penalty beyond 0.8 of the tolerance, for a model without random variation.
double MotionMeanCost(const RobotModel& model, const std::array<motion::MotionTable, 3>& tables,
                      double settle_s);

RobotModel FitMotionModel(const RobotModel& start, const MotionFitOptions& options,
                          MotionFitReport* report);

}  // namespace otslam::sim
