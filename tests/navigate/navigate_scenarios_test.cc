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
using ::testing::HasSubstr;
using otslam::cli_testing::RunOtslam;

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

// Every run of a navigate report: reached the goal (truly, within 10 cm), no collision, and its
// picture written.
void ExpectEveryRunReachesTheGoal(const ScenarioRun& run) {
  ASSERT_TRUE(run.report().contains("runs")) << run.output();
  for (const nlohmann::json& r : run.report()["runs"]) {
    SCOPED_TRACE(r["advance"].get<std::string>());
    EXPECT_TRUE(r["reached"].get<bool>()) << r["why"];
    EXPECT_LE(r["final_error_m"].get<double>(), 0.10);
    EXPECT_EQ(r["collisions"].get<int>(), 0);
    EXPECT_TRUE(fs::exists(run.out() / r["picture"].get<std::string>()));
  }
  EXPECT_EQ(run.exit_code(), 0) << run.output();
}

TEST(NavigateScenarios, ThesisArenaInThesisTest1sMapReachesTheGoalInBothModes) {
  const ScenarioRun run("navigate-thesis");
  ExpectEveryRunReachesTheGoal(run);
  ASSERT_EQ(run.report()["runs"].size(), 2u);
  // Nothing moved since the mapping: a change reported here is a false one.
  for (const nlohmann::json& r : run.report()["runs"]) EXPECT_TRUE(r["changes"].empty()) << r;
  // Fig. 4.1: the variable advance takes fewer motions.
  EXPECT_LT(run.report()["runs"][0]["motions"].get<int>(),
            run.report()["runs"][1]["motions"].get<int>());
}

TEST(NavigateScenarios, AMovedBoxIsReportedAndDrivenAround) {
  const ScenarioRun run("navigate-box-moved");
  ExpectEveryRunReachesTheGoal(run);
  const nlohmann::json& r = run.report()["runs"][0];
  ASSERT_EQ(r["changes"].size(), 1u) << r["changes"];
  EXPECT_THAT(r["changes"][0].get<std::string>(), HasSubstr("(ID 2) moved from"));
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
