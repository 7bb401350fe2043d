// `otslam backends`: which robot backends this build can open with --backend.
#include <cstdio>

#include "tools/otslam/commands.h"

namespace otslam::cli {

void AddBackendsCommand(CLI::App& app, Context& context) {
  CLI::App* sub = app.add_subcommand("backends", "List the robot backends this build has");
  sub->callback([&context] {
    context.action = [&context] {
      const auto names = context.backends.Names();
      if (names.empty()) std::printf("this build has no robot backends\n");
      for (const auto& name : names) {
        std::printf("%-8s %s\n", name.c_str(), context.backends.Description(name).c_str());
      }
      return kExitOk;
    };
  });
}

}  // namespace otslam::cli
