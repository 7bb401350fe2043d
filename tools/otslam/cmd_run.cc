// `otslam run SCENARIO.yaml`: the mission end to end (tools/otslam/scenario_run.h).
#include "tools/otslam/commands.h"
#include "tools/otslam/scenario_run.h"

namespace otslam::cli {

void AddRunCommand(CLI::App& app, Context& context) {
  CLI::App* sub = app.add_subcommand(
      "run",
      "Run a scenario: explore, map, optimise, evaluate, write the report (exit 0 when "
      "its expectations hold, 1 when not)");
  auto request = std::make_shared<RunRequest>();
  sub->add_option("scenario", request->scenario, "Scenario file (scenarios/*.yaml)")
      ->required()
      ->check(CLI::ExistingFile);
  sub->add_option("--out", request->out, "Folder for the run's files (default out/<name>)");
  sub->add_option("--seed", request->seed, "Override the scenario's seed");
  sub->add_option("--backend", request->backend, "Robot backend (see 'otslam backends')")
      ->capture_default_str();
  sub->add_option("--robot", request->robot_host, "remote: the host robotd runs on (127.0.0.1)");
  sub->add_option("--control-port", request->control_port, "remote: robotd's control port (2001)")
      ->check(CLI::Range(1, 65535));
  sub->add_option("--vision-port", request->vision_port, "remote: robotd's vision port (2002)")
      ->check(CLI::Range(1, 65535));
  sub->add_option("--reply-timeout", request->reply_timeout_s,
                  "remote: seconds a robot may take to answer, beyond the robot time the request "
                  "takes (20)")
      ->check(CLI::Range(0.1, 3600.0));
  sub->add_flag("--resume", request->resume,
                "Go on from the folder's map.json (the robot starts again from its start pose)");
  sub->add_flag("!--no-progress", request->progress, "No progress bar");
  sub->callback([&context, request] {
    context.action = [&context, request] { return RunScenario(*request, context.backends); };
  });
}

}  // namespace otslam::cli
