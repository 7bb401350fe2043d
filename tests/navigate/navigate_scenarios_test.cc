// The navigation scenarios end to end (issue 7), as a user runs them: `otslam run` with the real
// simulator, renderer, detector and the saved map of thesis-test1, each at its own seed (the
// 20-seed comparison of the advance modes is bench/navigate_sweep, see the README). Each test
// reads the report the run wrote and checks the expectations.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "tests/run_otslam.h"

namespace {

namespace fs = std::filesystem;
using otslam::cli_testing::RunOtslam;
using ::testing::HasSubstr;

const fs::path kSource = OTSLAM_SOURCE_DIR;

// Runs a scenario into a fresh folder (one per process: other checkouts may run the same test)
// and returns its report; the folder is removed when the test passed, kept for a look if not.
class ScenarioRun {
 public:
  explicit ScenarioRun(const std::string& name)
      : out_(fs::temp_directory_path() /
             ("otslam_navigate_test_" + name + "_" + std::to_string(getpid()))) {
    fs::remove_all(out_);
    const otslam::cli_testing::Outcome run = RunOtslam(
        "run " + (kSource / "scenarios" / (name + ".yaml")).string() + " --out " + out_.string());
    output_ = run.output;
    exit_code_ = run.exit_code;
    std::ifstream in(out_ / "report.json");
    if (in) report_ = nlohmann::json::parse(in);
  }
  ~ScenarioRun() {
    if (!::testing::Test::HasFailure()) fs::remove_all(out_);
  }
  int exit_code() const { return exit_code_; }
  const std::string& output() const { return output_; }
  const nlohmann::json& report() const { return report_; }
  const fs::path& out() const { return out_; }

 private:
  fs::path out_;
  std::string output_;
  int exit_code_ = -1;
  nlohmann::json report_;
};

// A navigate report's run: reached the goal (truly, within 10 cm), no collision, its picture
// written.
void ExpectTheRunReachesTheGoal(const ScenarioRun& run, const nlohmann::json& r) {
  SCOPED_TRACE(r["advance"].get<std::string>());
  EXPECT_TRUE(r["reached"].get<bool>()) << r["why"];
  EXPECT_LE(r["final_error_m"].get<double>(), 0.10);
  EXPECT_EQ(r["collisions"].get<int>(), 0);
  EXPECT_TRUE(fs::exists(run.out() / r["picture"].get<std::string>()));
}

TEST(NavigateScenarios, ThesisArenaInThesisTest1sMapBothAdvancesReachEveryWaypoint) {
  const ScenarioRun run("navigate-thesis");
  ASSERT_TRUE(run.report().contains("runs")) << run.output();
  ASSERT_EQ(run.report()["runs"].size(), 2u);
  const nlohmann::json& variable = run.report()["runs"][0];
  const nlohmann::json& constant = run.report()["runs"][1];
  for (const nlohmann::json& r : {variable, constant}) {
    ExpectTheRunReachesTheGoal(run, r);
    // Issue 7: each waypoint truly within 10 cm where the robot believed itself there.
    EXPECT_LE(r["worst_waypoint_error_m"].get<double>(), 0.10);
    // Nothing moved since the mapping: a change reported here is a false one.
    EXPECT_TRUE(r["changes"].empty()) << r["changes"];
  }
  // Fig. 4.1's direction (the 20-seed comparison: bench/navigate_sweep).
  EXPECT_LT(variable["motions"].get<int>(), constant["motions"].get<int>());
}

TEST(NavigateScenarios, AMovedBoxIsReportedAndDrivenAround) {
  const ScenarioRun run("navigate-box-moved");
  ASSERT_TRUE(run.report().contains("runs")) << run.output();
  const nlohmann::json& r = run.report()["runs"][0];
  ExpectTheRunReachesTheGoal(run, r);
  EXPECT_EQ(run.exit_code(), 0) << run.output();
  // The moved box's marker. A map made without the west box's marker 3 (the saved one has it)
  // may also report it as new.
  bool moved = false;
  for (const nlohmann::json& change : r["changes"]) {
    const std::string text = change.get<std::string>();
    if (text.find("(ID 2) moved from") != std::string::npos) {
      moved = true;
    } else {
      EXPECT_THAT(text, HasSubstr("(ID 3) at")) << r["changes"];
    }
  }
  EXPECT_TRUE(moved) << r["changes"];
  EXPECT_GE(r["replans"].get<int>(), 1);
  EXPECT_TRUE(fs::exists(run.out() / "map-variable-v1.json"));  // the new version of the map
}

TEST(RelocaliseScenarios, TenRandomPosesInTheThesisArena) {
  const ScenarioRun run("relocalise-thesis");
  ASSERT_TRUE(run.report().contains("correct")) << run.output();
  EXPECT_GE(run.report()["correct"].get<int>(), 9);  // issue 7: at least 9 of 10
  EXPECT_EQ(run.report()["wrong"].get<int>(), 0);    // and never a confident wrong answer
  EXPECT_EQ(run.report()["collisions"].get<int>(), 0);
  EXPECT_EQ(run.exit_code(), 0) << run.output();
}

}  // namespace
