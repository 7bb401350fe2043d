// Issue 6's end to end over loopback: `otslam robotd --backend sim` in one process, `otslam run
// --backend remote` in another, a whole thesis-test1 exploration. The map must be the one the
// in-process simulator builds with the same seed: the clock crosses the wire exactly and
// advances only in the waits the client asks for, so nothing may differ but wall-clock times and
// the covariance's last bits (Ceres orders its covariance blocks by address).
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "tests/run_otslam.h"

namespace {

namespace fs = std::filesystem;
using otslam::cli_testing::RunOtslam;

const fs::path kSource = OTSLAM_SOURCE_DIR;
const fs::path kScenario = kSource / "scenarios/thesis-test1.yaml";

// robotd on free ports (0: the kernel picks), as a child process; its first line names them.
// Its log, with every line it served in order (-vv), goes to `log`.
class Robotd {
 public:
  explicit Robotd(const fs::path& log) {
    int out[2];
    if (pipe(out) != 0) return;
    pid_ = fork();
    if (pid_ == 0) {
      dup2(out[1], STDOUT_FILENO);
      close(out[0]);
      close(out[1]);
      if (std::FILE* trace = std::fopen(log.c_str(), "w")) dup2(fileno(trace), STDERR_FILENO);
      execl(OTSLAM_BINARY, OTSLAM_BINARY, "-vv", "robotd", "--backend", "sim", "--config",
            kScenario.c_str(), "--control-port", "0", "--vision-port", "0", "--max-rate", "0",
            static_cast<char*>(nullptr));
      _exit(127);
    }
    close(out[1]);
    FILE* lines = fdopen(out[0], "r");
    char line[256] = {};
    if (lines && std::fgets(line, sizeof line, lines)) {
      std::sscanf(line, "robotd: sim robot on %*s control port %d, vision port %d", &control_,
                  &vision_);
    }
    stdout_ = lines;
  }
  ~Robotd() {
    if (pid_ > 0) {
      kill(pid_, SIGTERM);
      waitpid(pid_, nullptr, 0);
    }
    if (stdout_) std::fclose(stdout_);
  }
  int control_port() const { return control_; }
  int vision_port() const { return vision_; }

 private:
  pid_t pid_ = -1;
  FILE* stdout_ = nullptr;
  int control_ = 0, vision_ = 0;
};

nlohmann::json Json(const fs::path& file) {
  std::ifstream in(file);
  return nlohmann::json::parse(in);
}

// The map without what may differ: the solver's time. The marker sigmas must be the same bits
// (Ceres orders the covariance's blocks by address: the joint BA keeps them in one buffer).
nlohmann::json Comparable(nlohmann::json j) {
  if (j.is_object()) {
    j.erase("seconds");
    for (auto& [key, value] : j.items()) value = Comparable(value);
  } else if (j.is_array()) {
    for (auto& value : j) value = Comparable(value);
  }
  return j;
}

TEST(RemoteExploration, TheWholeRunGivesTheInProcessMap) {
  const fs::path scratch =
      fs::temp_directory_path() / ("otslam_remote_exploration_" + std::to_string(getpid()));
  fs::remove_all(scratch);
  fs::create_directories(scratch);
  // Kept with the outputs when the test fails: what each side did, in order.
  auto keep_log = [&](const char* name, const std::string& text) {
    std::ofstream(scratch / name) << text;
  };
  {
    Robotd robotd(scratch / "robotd.log");
    ASSERT_GT(robotd.control_port(), 0) << "robotd did not say its ports";
    const auto remote =
        RunOtslam("-v run " + kScenario.string() + " --backend remote --robot " +
                  "127.0.0.1 --control-port " + std::to_string(robotd.control_port()) +
                  " --vision-port " + std::to_string(robotd.vision_port()) +
                  // What is compared is the run, not robotd's speed: on a loaded machine its
                  // first photo (the renderer's set-up) took over the 20 s default, and the
                  // retaken photo made another run.
                  " --reply-timeout 600 --no-progress --out " + (scratch / "remote").string());
    keep_log("remote.log", remote.output);
    ASSERT_TRUE(fs::exists(scratch / "remote/map.json")) << remote.output;
  }
  const auto local = RunOtslam("-v run " + kScenario.string() + " --no-progress --out " +
                               (scratch / "local").string());
  keep_log("local.log", local.output);
  ASSERT_TRUE(fs::exists(scratch / "local/map.json")) << local.output;

  std::ifstream remote_tsv(scratch / "remote/detections.tsv"),
      local_tsv(scratch / "local/detections.tsv");
  const std::string remote_detections((std::istreambuf_iterator<char>(remote_tsv)), {});
  const std::string local_detections((std::istreambuf_iterator<char>(local_tsv)), {});
  EXPECT_EQ(remote_detections, local_detections);
  EXPECT_GT(std::count(local_detections.begin(), local_detections.end(), '\n'), 40);
  EXPECT_EQ(Json(scratch / "remote/map.json"), Json(scratch / "local/map.json"));
  for (const char* file : {"map_thesis.json", "map_joint.json"}) {
    EXPECT_EQ(Comparable(Json(scratch / "remote" / file)),
              Comparable(Json(scratch / "local" / file)))
        << file;
  }
  if (!::testing::Test::HasFailure()) fs::remove_all(scratch);
}

}  // namespace
