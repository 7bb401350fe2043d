// `otslam fit-motion`: fits a robot model's motor, friction, variation and battery parameters
// to the thesis's measured timing tables, or with --tables to a robot's own (sim/motion_fit.h),
// and writes the fitted model. It then runs the characterisation on ground truth with the fitted
// model and prints each table beside the measured one with the bar's verdict. Exit 0 when every
// row meets the bar, 1 otherwise.
#include <array>
#include <cstdio>
#include <string>

#include "sim/motion_experiment.h"
#include "sim/motion_fit.h"
#include "tools/otslam/commands.h"

namespace otslam::cli {
namespace {

struct FitMotionArgs {
  std::string model = "robots/k0073.yaml";
  std::string out;
  std::string tables;  // empty: the thesis's
  int evaluations = 400;
  int runs = 30;
  std::uint64_t seed = 1;
};

// Prints the three tables with `runs` runs per row beside the measured ones (headed
// `measured_by`); returns how many rows meet the bar, of how many.
motion::BarCount PrintTables(const sim::RobotModel& model,
                             const std::array<motion::MotionTable, 3>& measured,
                             const std::string& measured_by, int runs, std::uint64_t seed) {
  sim::MotionExperimentOptions options;
  options.runs = runs;
  options.seed = seed;
  std::array<std::vector<motion::MotionRow>, 3> simulated;
  for (const motion::MotionTable& table : measured) {
    auto& rows = simulated[static_cast<int>(table.kind)];
    rows = sim::SimulateMotionTable(model, table, options);
    std::printf(
        "%s\n",
        motion::FormatComparison(table.kind, rows, "simulated", table, measured_by).c_str());
  }
  return motion::CountBar(measured, simulated);
}

}  // namespace

void AddFitMotionCommand(CLI::App& app, Context& context) {
  auto args = std::make_shared<FitMotionArgs>();
  CLI::App* sub = app.add_subcommand(
      "fit-motion",
      "Fit the robot model's motor, friction, variation and battery parameters to the thesis's "
      "timing tables (3.3-3.5), or to your robot's, and write the fitted model");
  sub->add_option("--model", args->model, "Robot model to start from")->capture_default_str();
  sub->add_option("--out", args->out, "Where to write the fitted model (default: print only)");
  sub->add_option("--tables", args->tables,
                  "Fit to your robot's tables instead: a directory with turn.csv, arc.csv and "
                  "straight.csv as `otslam characterize --out` writes them (the battery "
                  "parameters are then kept: the tables are taken as measured at nominal)");
  sub->add_option("--evaluations", args->evaluations, "Budget of the means stage")
      ->capture_default_str();
  sub->add_option("--runs", args->runs, "Runs per row when checking the fitted model")
      ->capture_default_str();
  sub->add_option("--seed", args->seed, "Seed of the check runs")->capture_default_str();
  sub->callback([&context, args] {
    context.action = [args] {
      const sim::RobotModel start = sim::LoadRobotModel(args->model);
      sim::MotionFitOptions options;
      options.max_evaluations = args->evaluations;
      std::string source =
          "the thesis's timing tables (Tables 3.3-3.5, "
          "core/motion/data/thesis_motion_tables.csv) and its battery observation";
      if (!args->tables.empty()) {
        options.tables = motion::LoadMotionTables(args->tables);
        options.fit_battery = false;
        source = "the timing tables in " + args->tables;
      }
      const std::string measured_by = args->tables.empty() ? "thesis" : "yours";
      std::printf("fitting %s to %s ...\n", args->model.c_str(), source.c_str());
      sim::MotionFitReport report;
      const sim::RobotModel fitted = sim::FitMotionModel(start, options, &report);
      std::printf("%s\n", report.log.c_str());
      const motion::BarCount bar =
          PrintTables(fitted, options.tables, measured_by, args->runs, args->seed);
      std::printf(
          "bar: %d of %d rows meet it (mean within max(sd, 2 deg / 1 cm), sd within x2; %d "
          "runs per row)\n",
          bar.met, bar.compared, args->runs);
      if (!args->out.empty()) {
        const std::string header =
            "Robot model fitted by `otslam fit-motion` to " + source + ",\nstarting from " +
            args->model + " (" + std::to_string(report.evaluations) +
            " evaluations of the means). Fields: robots/README.md.\n" + "Bar with " +
            std::to_string(args->runs) + " runs per row: " + std::to_string(bar.met) + " of " +
            std::to_string(bar.compared) + " rows.";
        sim::SaveRobotModel(args->out, fitted, header);
        std::printf("wrote %s\n", args->out.c_str());
      }
      return bar.met == bar.compared ? kExitOk : kExitFailed;
    };
  });
}

}  // namespace otslam::cli
