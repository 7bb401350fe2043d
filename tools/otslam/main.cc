// otslam: the one program users run. Parses the command line, sets the log level, runs the
// chosen subcommand and maps every outcome to the documented exit codes.
#include <malloc.h>
#include <sys/mman.h>
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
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

namespace otslam::cli {

// The heap grows into 2 MB pages where the kernel has them: touching fresh memory costs a page
// fault per 4 kB page otherwise (21 600 of them in a thesis-test1 run, a tenth of its CPU time on
// this machine's virtualised page faults). The kernel gives huge pages to memory advised so
// (transparent_hugepage "madvise", the usual setting), as glibc's tunable glibc.malloc.hugetlb=1
// does for every heap extension; the heap is grown once here by more than a run's peak, and
// that range advised, instead. Only address space is taken: a page is backed when first touched.
void HeapInHugePages() {
  constexpr size_t kHugePage = 2 << 20, kReserve = 192 << 20;
  const auto begin = reinterpret_cast<std::uintptr_t>(sbrk(0));
  mallopt(M_TOP_PAD, kReserve);
  // Larger than the heap's free top, smaller than the mmap threshold: the heap grows by it and
  // the pad, and keeps both when it is freed (224 MB, under the trim threshold). Written to, or
  // the compiler drops the unused pair.
  void* grow = std::malloc(32 << 20);
  if (grow) static_cast<volatile char*>(grow)[0] = 0;
  std::free(grow);
  mallopt(M_TOP_PAD, 128 << 10);  // glibc's default again
  const auto end = reinterpret_cast<std::uintptr_t>(sbrk(0));
  const std::uintptr_t first = (begin + kHugePage - 1) / kHugePage * kHugePage;
  if (end > first) madvise(reinterpret_cast<void*>(first), end - first, MADV_HUGEPAGE);
}

}  // namespace otslam::cli

int main(int argc, char** argv) {
  // Freed memory stays with the process for the next allocation: a simulated run allocates and
  // frees photo-sized buffers (hundreds of kilobytes to megabytes) at every photo, which glibc
  // otherwise maps and unmaps afresh, and the page faults of touching them again were a tenth of
  // a thesis-test1 run's CPU time. The run's peak memory is the same.
  mallopt(M_MMAP_THRESHOLD, 64 << 20);
  mallopt(M_TRIM_THRESHOLD, 256 << 20);
  otslam::cli::HeapInHugePages();
  return otslam::cli::Main(argc, argv);
}
