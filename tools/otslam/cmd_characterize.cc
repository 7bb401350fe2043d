// `otslam characterize`: the thesis's motion characterisation (section 3.6). It photographs
// the robot's back marker from above before and after each timed primitive and reads the
// motion from the detections, as the thesis did: in the simulator through a simulated overhead
// camera, on a real robot (--backend pi or remote) through a USB camera on a stand
// (--overhead-camera N), both by core/motion/overhead_rig.h. With --ground-truth (simulator
// only) it reads the simulator's true poses instead. Prints the three tables beside the
// thesis's (or with --tables beside a robot's own) and, with --out, writes turn.csv, arc.csv
// and straight.csv.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <iostream>
#include <limits>
#include <numbers>
#include <string>

#include "core/camera/camera_model.h"
#include "core/io/atomic_file.h"
#include "core/motion/overhead_rig.h"
#include "hal/pi/cameras.h"
#include "hal/pi/monotonic_clock.h"
#include "tools/otslam/commands.h"
// Simulator.
#ifdef OTSLAM_HAVE_SIM
#include "sim/motion_experiment.h"
#include "sim/overhead_rig.h"
#include "sim/sim_config.h"
#endif

namespace otslam::cli {
namespace {

struct CharacterizeArgs {
#ifdef OTSLAM_HAVE_SIM
  std::string backend = "sim";
#else
  std::string backend = "pi";  // the robot's own build has no simulator
#endif
  std::string config;  // empty: the backend's default (see the option's help)
  std::string out;
  int runs = 10;
  bool ground_truth = false;
  int overhead_camera = -1;  // /dev/videoN; < 0: none given
  std::string overhead_calibration;
  std::string robot_host;        // remote: where robotd runs
  double marker_size_cm = 10.0;  // the back marker on a real robot
  motion::FloorMarkerOptions floor;
  double floor_marker_size_cm = 10.0;
  bool check_rig = false;
  std::uint64_t seed = 0;  // simulator: 0 keeps the scenario's
  std::string tables;      // --tables: empty, the thesis's
  // What the tables are held against: the thesis's, or those --tables names.
  std::array<motion::MotionTable, 3> measured = motion::ThesisMotionTables();
};

const char* kYExplanation =
    "Y cm (turn, arc): the back marker's displacement along the robot's start heading. The\n"
    "thesis's Y grows with the angle far faster than a marker on a robot turning about its own\n"
    "centre can move (45.85 cm after 149 degrees would need the marker 25 cm behind the centre,\n"
    "yet 5 cm after 51 degrees puts it 14 cm behind): its real rotation centre wandered, which\n"
    "this symmetric model (equal weight and friction on all four wheels) does not reproduce, so\n"
    "the simulated Y stays small; it is reported beside the thesis's, not fitted.\n";

using Tables = std::array<std::vector<motion::MotionRow>, 3>;

// The measured columns' heading.
const char* MeasuredBy(const CharacterizeArgs& args) {
  return args.tables.empty() ? "thesis" : "yours";
}

// `robot`: what the tables measured ("simulated", "this robot"), for the column heading.
int Report(const Tables& tables, const std::string& robot, const CharacterizeArgs& args) {
  for (const motion::MotionTable& measured : args.measured) {
    std::printf("%s\n",
                motion::FormatComparison(measured.kind, tables[static_cast<int>(measured.kind)],
                                         robot, measured, MeasuredBy(args))
                    .c_str());
  }
  const motion::BarCount bar = motion::CountBar(args.measured, tables);
  std::printf("bar: %d of %d rows meet it (mean within max(sd, 2 deg / 1 cm), sd within x2)\n%s",
              bar.met, bar.compared,
              robot == "simulated" && args.tables.empty() ? kYExplanation : "");
  const std::string& out = args.out;
  if (!out.empty()) {
    std::filesystem::create_directories(out);
    for (motion::MotionKind kind : motion::kMotionKinds) {
      const auto file =
          std::filesystem::path(out) / (std::string(motion::MotionKindName(kind)) + ".csv");
      io::WriteFileAtomically(file, motion::RowsToCsv(tables[static_cast<int>(kind)]));
      std::printf("wrote %s\n", file.string().c_str());
    }
  }
  return kExitOk;
}

// The overhead camera's floor, for the person checking the rig.
void PrintFloor(const std::string& camera, const motion::FloorReference& floor,
                const motion::FloorMarkerOptions& marker) {
  std::printf(
      "overhead camera %s: %.3f m above the floor, tilted %.1f deg from straight down (floor "
      "marker %d seen in %d of %d photos)\n",
      camera.c_str(), floor.camera_height_m, floor.camera_tilt_rad * 180.0 / std::numbers::pi,
      marker.id, floor.photos_seen, marker.photos);
}

// --check-rig: where the camera sees the back marker on the floor, with nothing moving.
int CheckRig(const motion::OverheadCamera& overhead, const motion::FloorReference& floor,
             const motion::CharacterizationOptions& options) {
  auto seen = motion::PhotographMarker(overhead, options.marker_id, options.detector);
  if (!seen.ok()) {
    std::fprintf(stderr, "otslam: characterize: %s\n", seen.status().ToString().c_str());
    return kExitFailed;
  }
  if (!seen->has_value()) {
    std::printf(
        "back marker %d not seen: put the robot at its start under the camera, the marker flat "
        "on its back\n",
        options.marker_id);
    return kExitFailed;
  }
  const geometry::Pose2 at = motion::FloorPoseOfFlatMarker(floor.T_camera_floor, **seen);
  std::printf(
      "back marker %d at x %.1f cm, y %.1f cm, heading %.1f deg in the floor marker's frame (x "
      "along its printed top, y to its left): the rig is ready\n",
      options.marker_id, 100.0 * at.x, 100.0 * at.y, at.yaw * 180.0 / std::numbers::pi);
  return kExitOk;
}

// `measured` (may be empty) hears the result before the tables are printed.
int RunRig(const motion::CharacterizationRig& rig, const motion::CharacterizationOptions& options,
           const motion::FloorReference& floor, const std::string& robot,
           const CharacterizeArgs& args,
           const std::function<void(const motion::CharacterizationResult&)>& measured = {}) {
  auto result = motion::RunCameraCharacterization(
      rig, options, [](motion::MotionKind kind, const motion::MotionRow& row) {
        std::fprintf(stderr, "\r%s %.1f s done   ", motion::MotionKindName(kind), row.t_s);
      });
  std::fprintf(stderr, "\n");
  if (!result.ok()) {
    std::fprintf(stderr, "otslam: characterize: %s\n", result.status().ToString().c_str());
    return kExitFailed;
  }
  std::printf(
      "motion measured by detecting the back marker from a camera %.2f m above the floor, %d "
      "runs per row (%d runs left out: marker not seen)\n\n",
      floor.camera_height_m, options.runs, result->runs_without_marker);
  if (measured) measured(*result);
  return Report(result->tables, robot, args);
}

#ifdef OTSLAM_HAVE_SIM
// The camera's tables against the simulator's truth of the same runs: what the measurement
// itself adds (camera calibration, the floor's plane, the back marker's detection and pose),
// apart from the model's and the runs' chance.
void ReportAgainstTheTruth(const Tables& camera, const Tables& truth,
                           const std::vector<double>& battery_levels,
                           const CharacterizeArgs& args) {
  if (truth[0].empty()) {
    std::printf("(runs were left out: the camera's rows cannot be held against the truth)\n\n");
    return;
  }
  double mean_deg = 0.0, mean_cm = 0.0, sd_deg = 0.0, sd_cm = 0.0;
  for (int k = 0; k < 3; ++k) {
    for (size_t i = 0; i < camera[k].size(); ++i) {
      const motion::MotionRow& c = camera[k][i];
      const motion::MotionRow& t = truth[k][i];
      mean_deg = std::max(mean_deg, std::abs(c.deg_mean - t.deg_mean));
      mean_cm = std::max(mean_cm, std::abs(c.cm_mean - t.cm_mean));
      sd_deg = std::max(sd_deg, std::abs(c.deg_sd - t.deg_sd));
      sd_cm = std::max(sd_cm, std::abs(c.cm_sd - t.cm_sd));
    }
  }
  const motion::BarCount truth_bar = motion::CountBar(args.measured, truth);
  std::printf(
      "the same runs on the simulator's ground truth: %d of %d rows meet the bar (the camera's: "
      "%d); camera minus truth, largest over the rows: mean %.2f deg, %.2f cm; sd %.2f deg, "
      "%.2f cm; battery at %.3f at the first run's start, %.3f at the last's\n\n",
      truth_bar.met, truth_bar.compared, motion::CountBar(args.measured, camera).met, mean_deg,
      mean_cm, sd_deg, sd_cm, battery_levels.front(), battery_levels.back());
}

int CharacterizeSim(const CharacterizeArgs& args, sim::SimRobot& robot, std::uint64_t seed,
                    motion::CharacterizationOptions options) {
  if (args.ground_truth) {
    sim::MotionExperimentOptions experiment;
    experiment.runs = args.runs;
    experiment.seed = seed;
    experiment.battery_level = robot.ground_truth().battery_level;
    std::array<std::vector<motion::MotionRow>, 3> tables;
    for (motion::MotionKind kind : motion::kMotionKinds) {
      tables[static_cast<int>(kind)] = sim::SimulateMotionTable(
          robot.model(), motion::ThesisMotionTables()[static_cast<int>(kind)], experiment);
    }
    std::printf("motion measured on the simulator's ground truth, %d runs per row\n\n", args.runs);
    return Report(tables, "simulated", args);
  }
  options.detector.marker_side_m = robot.model().back_marker.side_m;
  sim::SimOverheadOptions rig_options;
  rig_options.floor = args.floor;
  auto rig = sim::OpenSimOverheadRig(robot, rig_options, options.detector);
  if (!rig.ok()) {
    std::fprintf(stderr, "otslam: characterize: %s\n", rig.status().ToString().c_str());
    return kExitFailed;
  }
  PrintFloor("(simulated)", rig->floor, args.floor);
  if (args.check_rig) return CheckRig(rig->rig.overhead, rig->floor, options);
  return RunRig(rig->rig, options, rig->floor, "simulated", args,
                [&](const motion::CharacterizationResult& result) {
                  ReportAgainstTheTruth(
                      result.tables,
                      sim::TrueTablesOfTheRuns(*rig, robot, options, result.runs_without_marker),
                      rig->truth->battery_levels, args);
                });
}
#endif

// Between runs on a real robot a person puts it back, as in the thesis.
hal::Status AskForTheStart(motion::MotionKind kind) {
  std::fprintf(stderr,
               "\nput the robot back at its start (back marker in view) for the next %s run, "
               "then press Enter (Ctrl-D stops): ",
               motion::MotionKindName(kind));
  std::string line;
  if (!std::getline(std::cin, line)) {
    return hal::Status(hal::StatusCode::kStopped, "standard input closed: stopped between runs");
  }
  return hal::Status::Ok();
}

// A real robot under a USB camera: the camera, its calibration and the floor are checked
// before the robot is opened, so that nothing moves on a rig that cannot measure.
int CharacterizeWithUsbCamera(const CharacterizeArgs& args, const Context& context,
                              motion::CharacterizationOptions options) {
  if (args.ground_truth) {
    std::fprintf(stderr, "otslam: characterize: --ground-truth is the simulator's only\n");
    return kExitBadInput;
  }
  if (args.overhead_camera < 0) {
    std::fprintf(stderr,
                 "otslam: characterize: --backend %s needs --overhead-camera N: the USB camera "
                 "(/dev/videoN) fixed above the floor, looking down on the robot\n",
                 args.backend.c_str());
    return kExitBadInput;
  }
  camera::CameraModel model = camera::ThesisCamera();
  if (args.overhead_calibration.empty()) {
    std::fprintf(stderr,
                 "otslam: characterize: no --overhead-calibration: using the thesis's camera "
                 "(section 3.2); distances are only right for a camera like it (calibrate "
                 "yours with `otslam calibrate`, docs/calibration.md)\n");
  } else {
    model = camera::LoadCameraModel(args.overhead_calibration);
  }
  pi::CameraConfig camera_config;
  camera_config.source = pi::CameraSource::kVideoCapture;
  camera_config.device = args.overhead_camera;
  camera_config.width = model.width;
  camera_config.height = model.height;
  pi::MonotonicClock camera_clock;
  auto camera = pi::OpenVideoCaptureCamera(camera_config, camera_clock);
  if (!camera.ok()) {
    std::fprintf(stderr, "otslam: characterize: overhead camera: %s (nothing was moved)\n",
                 camera.status().ToString().c_str());
    return kExitBadInput;
  }
  options.detector.marker_side_m = args.marker_size_cm / 100.0;
  motion::CharacterizationRig rig;
  rig.overhead = {camera->get(), model};
  auto floor = motion::MeasureFloor(rig.overhead, args.floor, options.detector);
  if (!floor.ok()) {
    std::fprintf(stderr, "otslam: characterize: %s (nothing was moved)\n",
                 floor.status().ToString().c_str());
    return kExitBadInput;
  }
  const std::string device = "/dev/video" + std::to_string(args.overhead_camera);
  PrintFloor(device, *floor, args.floor);
  if (args.check_rig) return CheckRig(rig.overhead, *floor, options);
  rig.T_camera_floor = floor->T_camera_floor;
  hal::BackendOptions backend_options{.config = args.config, .settings = {}};
  if (!args.robot_host.empty()) backend_options.settings["host"] = args.robot_host;
  auto robot = context.backends.Open(args.backend, backend_options);
  if (!robot.ok()) {
    std::fprintf(stderr, "otslam: characterize: %s\n", robot.status().ToString().c_str());
    return kExitBadInput;
  }
  rig.robot = robot->get();
  rig.reposition = AskForTheStart;
  return RunRig(rig, options, *floor, "this robot", args);
}

int Characterize(const CharacterizeArgs& args, const Context& context) {
  std::string error;
  if (!args.floor.IsValid(&error)) {
    std::fprintf(stderr, "otslam: characterize: %s\n", error.c_str());
    return kExitBadInput;
  }
  if (args.check_rig && args.ground_truth) {
    std::fprintf(stderr,
                 "otslam: characterize: --check-rig looks through the camera; "
                 "--ground-truth does not use one\n");
    return kExitBadInput;
  }
  motion::CharacterizationOptions options;
  options.runs = args.runs;
  if (args.floor.id == options.marker_id) {
    std::fprintf(stderr,
                 "otslam: characterize: the floor marker must not be marker %d, the robot's "
                 "back marker\n",
                 options.marker_id);
    return kExitBadInput;
  }
  const std::vector<std::string> backends = context.backends.Names();
  if (std::find(backends.begin(), backends.end(), args.backend) == backends.end()) {
    std::fprintf(stderr,
                 "otslam: characterize: no backend '%s' in this build (`otslam backends`)\n",
                 args.backend.c_str());
    return kExitBadInput;
  }
  if (args.backend != "sim") {
    if (args.seed != 0) {
      std::fprintf(stderr, "otslam: characterize: --seed is the simulator's only\n");
      return kExitBadInput;
    }
    return CharacterizeWithUsbCamera(args, context, options);
  }
#ifdef OTSLAM_HAVE_SIM
  if (args.overhead_camera >= 0 || !args.overhead_calibration.empty()) {
    std::fprintf(stderr,
                 "otslam: characterize: --overhead-camera and --overhead-calibration are for a "
                 "real robot; the simulator brings its own overhead camera\n");
    return kExitBadInput;
  }
  sim::SimConfig config =
      sim::LoadSimConfig(args.config.empty() ? "scenarios/characterize.yaml" : args.config);
  if (args.seed != 0) config.seed = args.seed;
  auto robot = sim::OpenSimRobot(config);
  return CharacterizeSim(args, *robot, config.seed, options);
#else
  std::fprintf(stderr, "otslam: characterize: this build has no simulator\n");
  return kExitBadInput;
#endif
}

}  // namespace

void AddCharacterizeCommand(CLI::App& app, Context& context) {
  auto args = std::make_shared<CharacterizeArgs>();
  CLI::App* sub = app.add_subcommand(
      "characterize",
      "Repeat the thesis's motion characterisation (Tables 3.3-3.5): marker on the robot's back, "
      "a camera above (simulated, or a USB camera with --overhead-camera), 10 runs of each "
      "duration 0.1..1.0 s for turn, arc and straight");
  sub->add_option("--backend", args->backend, "Robot backend")->capture_default_str();
  sub->add_option("--config", args->config,
                  "The backend's config (sim: a scenario file, default "
                  "scenarios/characterize.yaml; pi: the pin file, default the K0073's pins)");
  sub->add_option("--out", args->out, "Write turn.csv, arc.csv and straight.csv here");
  sub->add_option("--tables", args->tables,
                  "Hold the tables against your robot's instead of the thesis's: a directory "
                  "with turn.csv, arc.csv and straight.csv as --out writes them");
  sub->add_option("--runs", args->runs, "Runs per duration")
      ->capture_default_str()
      ->check(CLI::Range(2, 1000));
  sub->add_flag("--ground-truth", args->ground_truth,
                "Simulator only: read the true poses instead of detecting the marker");
  sub->add_option("--overhead-camera", args->overhead_camera,
                  "Real robot: the USB camera above the floor, /dev/videoN")
      ->check(CLI::Range(0, 255));
  sub->add_option("--robot", args->robot_host, "remote: the host robotd runs on (127.0.0.1)");
  sub->add_option("--overhead-calibration", args->overhead_calibration,
                  "Real robot: that camera's calibration (`otslam calibrate`; default: the "
                  "thesis's camera)");
  sub->add_option("--marker-size", args->marker_size_cm,
                  "Real robot: the back marker's printed side, cm (the simulator's is in its "
                  "robot model)")
      ->capture_default_str()
      ->check(CLI::Range(1.0, 100.0));
  sub->add_option("--floor-marker", args->floor.id,
                  "The marker lying flat on the floor in the camera's view, off the robot's path: "
                  "it tells the camera where the floor is")
      ->capture_default_str();
  sub->add_option("--floor-marker-size", args->floor_marker_size_cm,
                  "The floor marker's printed side, cm")
      ->capture_default_str()
      ->check(CLI::Range(1.0, 100.0));
  sub->add_option("--seed", args->seed,
                  "Simulator: the seed of the runs' chance (default: the scenario's; on ground "
                  "truth each row's runs draw apart, from a seed of their own derived from it)")
      ->check(CLI::Range(std::uint64_t{1}, std::numeric_limits<std::uint64_t>::max()));
  sub->add_flag("--check-rig", args->check_rig,
                "Measure the floor, look for the back marker once, print what the camera sees "
                "and stop: nothing moves (a real robot is not even opened)");
  sub->callback([&context, args] {
    args->floor.side_m = args->floor_marker_size_cm / 100.0;
    context.action = [&context, args] {
      if (!args->tables.empty()) {
        args->measured = motion::LoadMotionTables(args->tables);
      }
      return Characterize(*args, context);
    };
  });
}

}  // namespace otslam::cli
