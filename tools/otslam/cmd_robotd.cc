// `otslam robotd`: the robot's servers (thesis §3.5) in front of any backend: control on port
// 2001, vision on 2002, in the line protocol of docs/robot-protocol.md. On the Pi it runs with
// `--backend pi`; with `--backend sim` a laptop can rehearse against the simulator through the
// `remote` backend, and the run is the same as in-process.
#include <signal.h>
#include <unistd.h>

#include <cstdio>

#include "core/util/log.h"
#include "hal/remote/robot_server.h"
#include "tools/otslam/commands.h"

namespace otslam::cli {
namespace {

struct RobotdArgs {
  std::string backend = "sim";
  std::string config;
  std::string bind = "127.0.0.1";
  int control_port = remote::kControlPort;
  int vision_port = remote::kVisionPort;
  double max_rate = 1000.0;
  std::string seed;
  std::string camera;  // calibration for the vision server's detector
  double marker_side_m = markers::DefaultDetectorOptions().marker_side_m;
};

// SIGINT/SIGTERM end serving; the handler the backend installed (the Pi's motor stop) still
// runs first.
std::atomic<int> g_shutdown_fd{-1};
struct sigaction g_backend_int;
struct sigaction g_backend_term;

void OnSignal(int signal) {
  const struct sigaction& chained = signal == SIGINT ? g_backend_int : g_backend_term;
  if (chained.sa_handler != SIG_DFL && chained.sa_handler != SIG_IGN) chained.sa_handler(signal);
  const char byte = 'q';
  if (g_shutdown_fd >= 0) [[maybe_unused]]
    const ssize_t n = write(g_shutdown_fd, &byte, 1);
}

int RunRobotd(const RobotdArgs& args, Context& context) {
  if (args.backend == "remote") {
    std::fprintf(stderr,
                 "otslam robotd: --backend remote would serve a robot that is itself "
                 "remote; run robotd where the robot is\n");
    return kExitBadInput;
  }
  hal::BackendOptions options;
  options.config = args.config;
  if (!args.seed.empty()) options.settings["seed"] = args.seed;
  auto robot = context.backends.Open(args.backend, options);
  if (!robot.ok()) {
    std::fprintf(stderr, "otslam robotd: %s\n", robot.status().ToString().c_str());
    return robot.status().code() == hal::StatusCode::kInvalidArgument ? kExitBadInput : kExitFailed;
  }
  remote::ServerOptions server_options;
  server_options.bind = args.bind;
  server_options.control_port = args.control_port;
  server_options.vision_port = args.vision_port;
  server_options.max_lines_per_s = args.max_rate;
  const camera::CameraModel camera =
      args.camera.empty() ? camera::ThesisCamera() : camera::LoadCameraModel(args.camera);
  markers::DetectorOptions detector = markers::DefaultDetectorOptions();
  detector.marker_side_m = args.marker_side_m;
  auto server = remote::RobotServer::Listen(**robot, remote::MarkerDetector(camera, detector),
                                            server_options);
  if (!server.ok()) {
    std::fprintf(stderr, "otslam robotd: %s\n", server.status().ToString().c_str());
    return kExitFailed;
  }
  g_shutdown_fd = (*server)->shutdown_fd();
  struct sigaction action {};
  action.sa_handler = OnSignal;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, &g_backend_int);
  sigaction(SIGTERM, &action, &g_backend_term);
  std::printf("robotd: %s robot on %s, control port %d, vision port %d (Ctrl-C ends)\n",
              (*robot)->BackendName().c_str(), args.bind.c_str(), (*server)->control_port(),
              (*server)->vision_port());
  std::fflush(stdout);
  const long long served = (*server)->Serve();
  sigaction(SIGINT, &g_backend_int, nullptr);
  sigaction(SIGTERM, &g_backend_term, nullptr);
  g_shutdown_fd = -1;
  std::printf("robotd: stopped after %lld requests; motors stopped\n", served);
  return kExitOk;
}

}  // namespace

void AddRobotdCommand(CLI::App& app, Context& context) {
  auto args = std::make_shared<RobotdArgs>();
  CLI::App* sub = app.add_subcommand(
      "robotd", "Serve a robot over TCP: control (2001) and vision (2002), docs/robot-protocol.md");
  sub->add_option("--backend", args->backend, "The robot to serve: sim or pi")
      ->capture_default_str();
  sub->add_option("--config", args->config,
                  "The backend's file (sim: a scenario; pi: the pin config, default the K0073's)");
  sub->add_option("--bind", args->bind,
                  "Address to listen on (0.0.0.0 for every interface: anyone on the network can "
                  "then drive the robot)")
      ->capture_default_str();
  sub->add_option("--control-port", args->control_port, "Control port")
      ->check(CLI::Range(0, 65535))
      ->capture_default_str();
  sub->add_option("--vision-port", args->vision_port, "Vision port")
      ->check(CLI::Range(0, 65535))
      ->capture_default_str();
  sub->add_option("--max-rate", args->max_rate,
                  "Lines per second a client may send before it is slowed (0: no limit)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  sub->add_option("--seed", args->seed, "sim: override the scenario's seed");
  sub->add_option("--camera", args->camera,
                  "Camera calibration (OpenCV YAML) for `detect`; default the thesis's camera");
  sub->add_option("--marker-side", args->marker_side_m, "Black square side for `detect`, metres")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  sub->callback([&context, args] {
    context.action = [&context, args] { return RunRobotd(*args, context); };
  });
}

}  // namespace otslam::cli
