// `otslam characterize`: the thesis's motion characterisation (section 3.6). With the camera
// (the default) it photographs the robot's back marker from above before and after each timed
// primitive and reads the motion from the detections, as the thesis did; with --ground-truth
// (simulator only) it reads the simulator's true poses instead. Prints the three tables beside
// the thesis's and, with --out, writes turn.csv, arc.csv and straight.csv.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numbers>

#include "core/io/atomic_file.h"
#include "sim/camera_characterization.h"
#include "sim/fixed_camera.h"
#include "sim/motion_experiment.h"
#include "sim/sim_robot.h"
#include "tools/otslam/commands.h"

namespace otslam::cli {
namespace {

struct CharacterizeArgs {
  std::string backend = "sim";
  std::string config = "scenarios/characterize.yaml";
  std::string out;
  int runs = 10;
  bool ground_truth = false;
};

// The simulated rig: a calibrated camera 1.1 m above the floor's centre, image right along the
// robot's start heading; straight runs start 25 cm before the centre so they stay in view.
constexpr double kOverheadHeightM = 1.1;
constexpr double kOverheadPhotoS = 0.1;
constexpr double kStraightStartM = -0.25;

const char* kYExplanation =
    "Y cm (turn, arc): the back marker's displacement along the robot's start heading. The\n"
    "thesis's Y grows with the angle far faster than a marker on a robot turning about its own\n"
    "centre can move (45.85 cm after 149 degrees would need the marker 25 cm behind the centre,\n"
    "yet 5 cm after 51 degrees puts it 14 cm behind): its real rotation centre wandered, which\n"
    "this symmetric model (equal weight and friction on all four wheels) does not reproduce, so\n"
    "the simulated Y stays small; it is reported beside the thesis's, not fitted.\n";

int Report(const std::array<std::vector<sim::MotionRow>, 3>& tables, const std::string& out) {
  int failures = 0;
  for (sim::MotionKind kind : sim::kMotionKinds) {
    const auto& rows = tables[static_cast<int>(kind)];
    std::printf("%s\n", sim::FormatComparison(kind, rows).c_str());
    const auto& measured = sim::ThesisMotionTables()[static_cast<int>(kind)].rows;
    for (size_t i = 0; i < rows.size() && i < measured.size(); ++i) {
      failures += sim::CheckBar(kind, measured[i], rows[i]).ok() ? 0 : 1;
    }
  }
  std::printf("bar: %d of 30 rows meet it (mean within max(sd, 2 deg / 1 cm), sd within x2)\n%s",
              30 - failures, kYExplanation);
  if (!out.empty()) {
    std::filesystem::create_directories(out);
    for (sim::MotionKind kind : sim::kMotionKinds) {
      const auto file =
          std::filesystem::path(out) / (std::string(sim::MotionKindName(kind)) + ".csv");
      io::WriteFileAtomically(file, sim::RowsToCsv(tables[static_cast<int>(kind)]));
      std::printf("wrote %s\n", file.string().c_str());
    }
  }
  return kExitOk;
}

int Characterize(const CharacterizeArgs& args, const Context& context) {
  auto opened = context.backends.Open(args.backend, {.config = args.config, .settings = {}});
  if (!opened.ok()) {
    std::fprintf(stderr, "otslam: characterize: %s\n", opened.status().ToString().c_str());
    return kExitBadInput;
  }
  auto* sim_robot = dynamic_cast<sim::SimRobot*>(opened->get());
  if (!sim_robot) {
    std::fprintf(stderr,
                 "otslam: characterize: backend '%s' has no overhead camera yet (a USB camera "
                 "behind hal::Camera is open work); only --backend sim runs today\n",
                 args.backend.c_str());
    return kExitBadInput;
  }
  std::array<std::vector<sim::MotionRow>, 3> tables;
  if (args.ground_truth) {
    sim::MotionExperimentOptions options;
    options.runs = args.runs;
    for (sim::MotionKind kind : sim::kMotionKinds) {
      tables[static_cast<int>(kind)] = sim::SimulateMotionTable(sim_robot->model(), kind, options);
    }
    std::printf("motion measured on the simulator's ground truth, %d runs per row\n\n", args.runs);
    return Report(tables, args.out);
  }
  const camera::CameraModel overhead_model = camera::ThesisCamera();
  sim::FixedCamera overhead(*sim_robot,
                            sim::LookingDown({0.0, 0.0}, kOverheadHeightM, std::numbers::pi / 2),
                            overhead_model, kOverheadPhotoS);
  sim::CharacterizationRig rig;
  rig.robot = sim_robot;
  rig.overhead = &overhead;
  rig.overhead_model = overhead_model;
  rig.reposition = [sim_robot](sim::MotionKind kind) {
    sim_robot->PlaceRobot({kind == sim::MotionKind::kStraight ? kStraightStartM : 0.0, 0.0, 0.0});
    return hal::Status::Ok();
  };
  sim::CharacterizationOptions options;
  options.runs = args.runs;
  options.detector.marker_side_m = sim_robot->model().back_marker.side_m;
  auto result = sim::RunCameraCharacterization(
      rig, options, [](sim::MotionKind kind, const sim::MotionRow& row) {
        std::fprintf(stderr, "\r%s %.1f s done   ", sim::MotionKindName(kind), row.t_s);
      });
  std::fprintf(stderr, "\n");
  if (!result.ok()) {
    std::fprintf(stderr, "otslam: characterize: %s\n", result.status().ToString().c_str());
    return kExitFailed;
  }
  std::printf(
      "motion measured by detecting the back marker from a camera %.1f m above, %d runs "
      "per row (%d runs left out: marker not seen)\n\n",
      kOverheadHeightM, args.runs, result->runs_without_marker);
  for (sim::MotionKind kind : sim::kMotionKinds) {
    tables[static_cast<int>(kind)] = result->tables[static_cast<int>(kind)];
  }
  return Report(tables, args.out);
}

}  // namespace

void AddCharacterizeCommand(CLI::App& app, Context& context) {
  auto args = std::make_shared<CharacterizeArgs>();
  CLI::App* sub = app.add_subcommand(
      "characterize",
      "Repeat the thesis's motion characterisation (Tables 3.3-3.5): marker on the robot's back, "
      "a camera above, 10 runs of each duration 0.1..1.0 s for turn, arc and straight");
  sub->add_option("--backend", args->backend, "Robot backend")->capture_default_str();
  sub->add_option("--config", args->config, "The backend's config (sim: a scenario file)")
      ->capture_default_str();
  sub->add_option("--out", args->out, "Write turn.csv, arc.csv and straight.csv here");
  sub->add_option("--runs", args->runs, "Runs per duration")
      ->capture_default_str()
      ->check(CLI::Range(2, 1000));
  sub->add_flag("--ground-truth", args->ground_truth,
                "Simulator only: read the true poses instead of detecting the marker");
  sub->callback([&context, args] {
    context.action = [&context, args] { return Characterize(*args, context); };
  });
}

}  // namespace otslam::cli
