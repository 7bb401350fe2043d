// The fault scenarios (scenarios/faults/, sim/faults.h) through the real `otslam run`: the real
// simulator injects one fault behind the HAL, the real exploration, detector, map and
// optimisers meet it, and the run must do what its scenario expects: complete with its map
// within the bars, or stop safely (no collision, the motors stopped, a loadable map) and say
// why. One short run each (about 30 s of robot time, 25 s of CPU in a debug build).
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "core/map/map_file.h"
#include "core/markers/marker_model.h"
#include "core/mission/scenario.h"
#include "sim/robot_model.h"
#include "sim/sim_config.h"
#include "tests/run_otslam.h"

namespace {

namespace fs = std::filesystem;

// Rows of the run's detections.tsv (a header, then one row per detection) with this ID.
int DetectionsOfId(const fs::path& tsv, int id) {
  std::ifstream in(tsv);
  std::string line;
  std::getline(in, line);
  int count = 0;
  while (std::getline(in, line)) {
    std::istringstream fields(line);
    std::string field;
    for (int column = 0; column < 5; ++column) std::getline(fields, field, '\t');  // the fifth: id
    if (field == std::to_string(id)) ++count;
  }
  return count;
}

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
  // Its own folder: other worktrees and ctest runs on the machine run the same tests.
  const fs::path out =
      otslam::cli_testing::MakeUniqueTempDir("otslam_fault_" + std::string(GetParam()) + "_");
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
  // A jittering servo is kept off its end stops, and every evasion's look is taken again with
  // fresh servo errors (explore_options.h: pan_end_margin_rad, evasion_look_repeats).
  const otslam::sim::SimConfig sim = otslam::sim::LoadSimConfig(scenario);
  if (sim.faults.servo.jitter_sd_rad > 0.0 && r["completed"].get<bool>()) {
    const otslam::explore::ExploreOptions explore = otslam::mission::LoadScenario(scenario).explore;
    const double pan_max = otslam::sim::LoadRobotModel(sim.robot).camera.pan_max_rad;
    const double look =
        std::min(explore.evasion_look_pan_rad, pan_max - explore.pan_end_margin_rad);
    int looks = 0;
    const otslam::map::MarkerMap map = otslam::map::LoadMap(out / "map.json");
    for (const otslam::map::PhotoRecord& photo : map.Photos()) {
      EXPECT_LE(std::abs(photo.pan_rad), pan_max - explore.pan_end_margin_rad + 1e-9)
          << "photo " << photo.number;
      if (std::abs(photo.pan_rad - look) < 1e-9) ++looks;
    }
    EXPECT_GE(looks, explore.loop_evasions * (1 + explore.evasion_look_repeats));
  }
  // Posters were in view (a foreign print reads as ID 5), and none was mapped: the report's
  // expectations count a map marker far from every true one of its ID as spurious.
  if (!sim.faults.posters.empty()) {
    EXPECT_GT(DetectionsOfId(out / "detections.tsv", otslam::markers::kUnknownMarkerId), 0);
    for (const char* map : {"mapped", "joint"}) {
      EXPECT_EQ(r[map]["markers_spurious"].get<int>(), 0) << map;
    }
  }
  if (!HasFailure()) fs::remove_all(out);  // kept to look at when the test fails
}

// Every fault scenario, at its own seed. Each also meets its expectations on seeds 1-3
// (docs/reliability.md has each scenario's seeds; servo-jitter fails on one of seeds 6-10).
INSTANTIATE_TEST_SUITE_P(Faults, FaultScenario,
                         ::testing::Values("missed-echoes", "spurious-echoes", "black-photos",
                                           "dropped-photos", "battery-sag", "dead-camera", "glare",
                                           "shadow", "false-posters", "motion-blur", "origin-glare",
                                           "origin-shadow", "wheel-scrape", "wheel-scrape-hard",
                                           "slow-left-side", "servo-jitter"),
                         TestName);

}  // namespace
