// otslam: the one program users run. Parses the command line, sets the log level, runs the
// chosen subcommand and maps every outcome to the documented exit codes.
#include <malloc.h>

#include <cstdio>
#include <exception>

#include "core/io/input_error.h"
#include "core/util/log.h"
#include "tools/otslam/commands.h"
#include "tools/otslam/version.h"

namespace otslam::cli {
namespace {

int Main(int argc, char** argv) {
  CLI::App app{"otslam: SLAM with order-type markers for a camera robot, simulated or real"};
  app.set_version_flag("--version", std::string("otslam ") + kVersion);
  app.require_subcommand(1);
  app.fallthrough();
  int verbosity = 0;
  int quietness = 0;
  app.add_flag("-v,--verbose", verbosity, "More log output (-vv for debug)");
  app.add_flag("-q,--quiet", quietness, "Errors only");

  Context context;
  RegisterBackends(context.backends);
  AddBackendsCommand(app, context);
  // Markers: detection.
  AddDetectCommand(app, context);

  // Markers: printing and camera calibration.
  AddMarkersCommand(app, context);
  AddCalibrateCommand(app, context);

  // Simulator: rendering.
#ifdef OTSLAM_HAVE_SIM
  AddRenderCommand(app, context);
#endif

  // Simulator: motion characterisation and fitting.
#ifdef OTSLAM_HAVE_SIM
  AddFitMotionCommand(app, context);
#endif
  AddCharacterizeCommand(app, context);  // also on a real robot with a USB camera

  // Mission: scenario runs.
  AddRunCommand(app, context);

  // Robot servers.
  AddRobotdCommand(app, context);

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "otslam: %s\nRun 'otslam --help' for usage.\n", e.what());
    return kExitBadInput;
  }

  log::SetLevel(quietness > 0    ? log::Level::kError
                : verbosity >= 2 ? log::Level::kDebug
                : verbosity == 1 ? log::Level::kInfo
                                 : log::Level::kWarning);
  try {
    return context.action ? context.action() : kExitBadInput;
  } catch (const io::InputError& e) {
    std::fprintf(stderr, "otslam: %s\n", e.what());
    return kExitBadInput;
  }
}

}  // namespace
}  // namespace otslam::cli

int main(int argc, char** argv) {
  // Freed memory stays with the process for the next allocation: a simulated run allocates and
  // frees photo-sized buffers (hundreds of kilobytes to megabytes) at every photo, which glibc
  // otherwise maps and unmaps afresh, and the page faults of touching them again were a tenth of
  // a thesis-test1 run's CPU time. The run's peak memory is the same.
  mallopt(M_MMAP_THRESHOLD, 64 << 20);
  mallopt(M_TRIM_THRESHOLD, 256 << 20);
  return otslam::cli::Main(argc, argv);
}
