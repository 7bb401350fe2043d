// `otslam fit-motion`: fits a robot model's motor, friction, variation and battery parameters
// to the thesis's measured timing tables (sim/motion_fit.h) and writes the fitted model. It then
// runs the characterisation on ground truth with the fitted model and prints each table beside
// the measured one with the bar's verdict. Exit 0 when every row meets the bar, 1 otherwise.
#include <cstdio>

#include "sim/motion_experiment.h"
#include "sim/motion_fit.h"
#include "tools/otslam/commands.h"

namespace otslam::cli {
namespace {

struct FitMotionArgs {
  std::string model = "robots/k0073.yaml";
  std::string out;
  int evaluations = 400;
  int runs = 30;
  std::uint64_t seed = 1;
};

// Prints the three tables with `runs` runs per row; returns how many rows fail the bar.
int PrintTables(const sim::RobotModel& model, int runs, std::uint64_t seed) {
  int failures = 0;
  sim::MotionExperimentOptions options;
  options.runs = runs;
  options.seed = seed;
  for (motion::MotionKind kind : motion::kMotionKinds) {
    const auto rows = sim::SimulateMotionTable(model, kind, options);
    std::printf("%s\n", motion::FormatComparison(kind, rows, "simulated").c_str());
    const auto& measured = motion::ThesisMotionTables()[static_cast<int>(kind)].rows;
    for (size_t i = 0; i < rows.size(); ++i) {
      failures += motion::CheckBar(kind, measured[i], rows[i]).ok() ? 0 : 1;
    }
  }
  return failures;
}

}  // namespace

void AddFitMotionCommand(CLI::App& app, Context& context) {
  auto args = std::make_shared<FitMotionArgs>();
  CLI::App* sub = app.add_subcommand(
      "fit-motion",
      "Fit the robot model's motor, friction, variation and battery parameters to the thesis's "
      "timing tables (3.3-3.5) and write the fitted model");
  sub->add_option("--model", args->model, "Robot model to start from")->capture_default_str();
  sub->add_option("--out", args->out, "Where to write the fitted model (default: print only)");
  sub->add_option("--evaluations", args->evaluations, "Budget of the means stage")
      ->capture_default_str();
  sub->add_option("--runs", args->runs, "Runs per row when checking the fitted model")
      ->capture_default_str();
  sub->add_option("--seed", args->seed, "Seed of the check runs")->capture_default_str();
  sub->callback([&context, args] {
    context.action = [args] {
      const sim::RobotModel start = sim::LoadRobotModel(args->model);
      std::printf("fitting %s to the thesis's Tables 3.3, 3.4 and 3.5 ...\n", args->model.c_str());
      sim::MotionFitOptions options;
      options.max_evaluations = args->evaluations;
      sim::MotionFitReport report;
      const sim::RobotModel fitted = sim::FitMotionModel(start, options, &report);
      std::printf("%s\n", report.log.c_str());
      const int failures = PrintTables(fitted, args->runs, args->seed);
      std::printf(
          "bar: %d of 30 rows %s (mean within max(sd, 2 deg / 1 cm), sd within x2; %d "
          "runs per row)\n",
          30 - failures, "meet it", args->runs);
      if (!args->out.empty()) {
        const std::string header =
            "Robot model of the UCTRONICS K0073, fitted by `otslam fit-motion` to the thesis's\n"
            "timing tables (Tables 3.3-3.5, core/motion/data/thesis_motion_tables.csv) and its "
            "battery\n"
            "observation, starting from " +
            args->model + " (" + std::to_string(report.evaluations) +
            " evaluations of the means). Fields: robots/README.md.\n" + "Bar with " +
            std::to_string(args->runs) + " runs per row: " + std::to_string(30 - failures) +
            " of 30 rows.";
        sim::SaveRobotModel(args->out, fitted, header);
        std::printf("wrote %s\n", args->out.c_str());
      }
      return failures == 0 ? kExitOk : kExitFailed;
    };
  });
}

}  // namespace otslam::cli
