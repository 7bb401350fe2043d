// The fault scenarios (scenarios/faults/, sim/faults.h) through the real `otslam run`: the real
// simulator injects one fault behind the HAL, the real exploration, detector, map and
// optimisers meet it, and the run must do what its scenario expects: complete with its map
// within the bars, or stop safely (no collision, the motors stopped, a loadable map) and say
// why. One short run each (about 30 s of robot time, 25 s of CPU in a debug build).
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "core/map/map_file.h"
#include "core/mission/scenario.h"
#include "tests/run_otslam.h"

namespace {

namespace fs = std::filesystem;

class FaultScenario : public ::testing::TestWithParam<const char*> {};

// "missed-echoes" -> "missed_echoes" (test names take no '-').
std::string TestName(const ::testing::TestParamInfo<const char*>& info) {
  std::string name = info.param;
  std::replace(name.begin(), name.end(), '-', '_');
  return name;
}

TEST_P(FaultScenario, DoesWhatItExpects) {
  const fs::path scenario =
      fs::path(OTSLAM_SOURCE_DIR) / "scenarios/faults" / (std::string(GetParam()) + ".yaml");
  const otslam::mission::Expectations expect = otslam::mission::LoadScenario(scenario).expect;
  // Per process: other worktrees on the machine run the same tests.
  const fs::path out =
      fs::temp_directory_path() / ("otslam_fault_" + std::to_string(getpid()) + "_" + GetParam());
  fs::remove_all(out);
  const otslam::cli_testing::Outcome run = otslam::cli_testing::RunOtslam(
      "run " + scenario.string() + " --out " + out.string() + " --no-progress");
  std::ifstream in(out / "report.json");
  ASSERT_TRUE(in) << run.output;
  const nlohmann::json r = nlohmann::json::parse(in);
  EXPECT_TRUE(r["expectations_met"].get<bool>()) << r["failures"].dump(1);
  EXPECT_EQ(run.exit_code, 0) << run.output;
  EXPECT_EQ(r["collisions"].get<int>(), 0);
  if (expect.stops_because) {
    EXPECT_FALSE(r["completed"].get<bool>());
    EXPECT_THAT(r["end_reason"].get<std::string>(), ::testing::HasSubstr(*expect.stops_because));
  } else {
    EXPECT_TRUE(r["completed"].get<bool>()) << r["end_reason"];
  }
  // Stopped or not, the map the run saved loads.
  EXPECT_NO_THROW(otslam::map::LoadMap(out / "map.json"));
  if (!HasFailure()) fs::remove_all(out);  // kept to look at when the test fails
}

// Faults the exploration copes with today: its own seed meets the scenario's expectations, and
// so do most of seeds 1-3 (the maps' bars are met on about 6 seeds in 10 without any fault;
// docs/reliability.md has each scenario's seeds).
INSTANTIATE_TEST_SUITE_P(Faults, FaultScenario,
                         ::testing::Values("missed-echoes", "spurious-echoes", "black-photos",
                                           "battery-sag", "dead-camera"),
                         TestName);

// Disabled: faults the exploration does not cope with yet, kept so that
// `--gtest_also_run_disabled_tests` shows what happens, enabled when it copes
// (docs/reliability.md; seeds 1-3, all complete with no collision):
// dropped-photos: retaken; on main of 13 Dec evening the release build meets it on seeds 1-3,
//   but the ASan build takes another course on seed 1 and misses it (before the detector's
//   area edges: outside the bars on seeds 1 and 3);
// slow-left-side: met on seed 3 only (seed 1: 10.9 cm RMS, extent 8.9 % off; seed 2: extent
//   4.4 % off);
// servo-jitter: the joint BA estimates each pan; met on seeds 1 and 3, seed 2 3.3 cm RMS and
//   extent 4.5 % off.
INSTANTIATE_TEST_SUITE_P(DISABLED_NotCopedWithYet, FaultScenario,
                         ::testing::Values("dropped-photos", "slow-left-side", "servo-jitter"),
                         TestName);

}  // namespace
