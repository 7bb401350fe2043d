#include "core/mission/scenario.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>

#include "tests/support/scratch_dir.h"

namespace otslam::mission {
namespace {

using ::testing::HasSubstr;

std::filesystem::path Write(const std::string& name, const std::string& text) {
  const std::filesystem::path& dir = testing::ProcessScratchDir("otslam_scenario");
  std::ofstream(dir / name) << text;
  return dir / name;
}

std::string ErrorOf(const std::string& text) {
  try {
    LoadScenario(Write("bad.yaml", text));
  } catch (const io::InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(Scenario, ReadsMissionConfigAndExpectations) {
  Write("explore.yaml", "evasion: {distance_m: 0.4}\n");
  const Scenario s = LoadScenario(Write("s.yaml",
                                        "name: demo\n"
                                        "sim: {world: w.yaml}\n"
                                        "mission: {type: explore, config: explore.yaml}\n"
                                        "expect: {min_markers: 8, max_marker_error_m: 0.05}\n"));
  EXPECT_EQ(s.name, "demo");
  EXPECT_EQ(s.mission, "explore");
  EXPECT_EQ(s.explore.evasion_distance_m, 0.4);
  EXPECT_EQ(s.expect.min_markers, 8);
  EXPECT_EQ(s.expect.max_marker_error_m, 0.05);
  EXPECT_TRUE(s.expect.completed);
  EXPECT_FALSE(s.expect.max_extent_error.has_value());
}

TEST(Scenario, BadFilesNameTheField) {
  EXPECT_THAT(ErrorOf("mission: {type: explore}\n"), HasSubstr("sim"));
  EXPECT_THAT(ErrorOf("sim: {}\nmission: {type: dance}\n"), HasSubstr("mission.type"));
  EXPECT_THAT(ErrorOf("sim: {a: 1}\nmission: {type: explore}\nexpect: {min_marker: 3}\n"),
              HasSubstr("min_marker"));
  EXPECT_THAT(ErrorOf("sim: {a: 1}\nmission: {type: explore, explore: {end: {max_photos: 0}}}\n"),
              HasSubstr("mission.explore.end.max_photos"));
  EXPECT_THAT(ErrorOf("sim: {a: 1}\nmission: {type: explore, config: nowhere.yaml}\n"),
              HasSubstr("nowhere.yaml"));
  EXPECT_THAT(ErrorOf("sim: {a: 1}\nmission: {type: explore}\n"
                      "expect: {completed: true, stops_because: camera}\n"),
              HasSubstr("field 'expect.stops_because': a run cannot both complete and stop"));
}

TEST(Scenario, AStopExpectationImpliesNotCompleted) {
  const Scenario s = LoadScenario(Write("stop.yaml",
                                        "sim: {world: w.yaml}\n"
                                        "faults: {camera: {dropped_photo_probability: 0.1}}\n"
                                        "mission: {type: explore}\n"
                                        "expect: {stops_because: camera}\n"));
  EXPECT_FALSE(s.expect.completed);
  EXPECT_EQ(s.expect.stops_because, "camera");
}

}  // namespace
}  // namespace otslam::mission
