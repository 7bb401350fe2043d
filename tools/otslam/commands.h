// The otslam program's subcommands. Each lives in its own file and adds itself to the CLI11 app;
// when the user picks it, its action runs and returns the exit code.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>

#include "hal/registry.h"

namespace otslam::cli {

// Exit codes, the same for every subcommand.
enum ExitCode : int {
  kExitOk = 0,        // done, and the run met its expectations
  kExitFailed = 1,    // done, but the run failed its expectations
  kExitBadInput = 2,  // bad usage or bad input (message names the file, line and field)
};

using Action = std::function<int()>;

// What every subcommand may use.
struct Context {
  hal::BackendRegistry backends;  // the backends this build has
  Action action;                  // set by the selected subcommand
};

void AddBackendsCommand(CLI::App& app, Context& context);
// Markers: detection.
void AddDetectCommand(CLI::App& app, Context& context);

// Markers: printing and camera calibration.
void AddMarkersCommand(CLI::App& app, Context& context);
void AddCalibrateCommand(CLI::App& app, Context& context);

// Simulator: rendering.
void AddRenderCommand(CLI::App& app, Context& context);

// Simulator: motion characterisation and fitting.
void AddFitMotionCommand(CLI::App& app, Context& context);
void AddCharacterizeCommand(CLI::App& app, Context& context);

// Mission: scenario runs.
void AddRunCommand(CLI::App& app, Context& context);

// Robot servers.
void AddRobotdCommand(CLI::App& app, Context& context);

// Registers every backend this build was compiled with.
void RegisterBackends(hal::BackendRegistry& registry);

}  // namespace otslam::cli
