#include "sim/sim_config.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/io/input_error.h"
#include "tests/support/scratch_dir.h"

namespace otslam::sim {
namespace {

using ::testing::HasSubstr;

// A scenario file in a temporary folder, pointing at the repository's world and robot.
std::filesystem::path WriteScenario(const std::string& name, const std::string& sim_section) {
  const std::filesystem::path& dir = testing::ProcessScratchDir("otslam_sim_config_test");
  const auto file = dir / name;
  std::ofstream(file) << "mission: {whatever: the mission reads this}\nsim:\n" << sim_section;
  return file;
}

const std::string kGood = "  world: " OTSLAM_SOURCE_DIR
                          "/worlds/thesis-arena.yaml\n"
                          "  robot: " OTSLAM_SOURCE_DIR
                          "/robots/k0073.yaml\n"
                          "  start: {x: 0.3, y: 0.3, yaw_deg: 90}\n"
                          "  battery: full\n"
                          "  seed: 42\n";

std::string ErrorOf(const std::filesystem::path& scenario) {
  try {
    OpenSimRobot(LoadSimConfig(scenario));
  } catch (const io::InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(SimConfig, ReadsTheSimSection) {
  const SimConfig config = LoadSimConfig(WriteScenario("good.yaml", kGood));
  EXPECT_EQ(config.world.filename(), "thesis-arena.yaml");
  EXPECT_DOUBLE_EQ(config.start.x, 0.3);
  EXPECT_NEAR(config.start.yaw, M_PI / 2, 1e-12);
  EXPECT_EQ(config.battery, "full");
  EXPECT_EQ(config.seed, 42u);
  auto robot = OpenSimRobot(config);
  EXPECT_EQ(robot->ground_truth().world.name, "thesis-arena");
  EXPECT_DOUBLE_EQ(robot->ground_truth().battery_level, 1.0);
  EXPECT_NEAR(robot->ground_truth().pose.yaw, M_PI / 2, 1e-6);
}

TEST(SimConfig, TheBackendOpensTheScenarioAndTheSeedOverrides) {
  hal::BackendRegistry registry;
  registry.Register("sim", "", OpenSimBackend);
  const auto file = WriteScenario("seeded.yaml", kGood);
  auto run = [&](const std::string& seed) {
    auto opened = registry.Open("sim", {.config = file, .settings = {{"seed", seed}}});
    EXPECT_TRUE(opened.ok()) << opened.status().ToString();
    auto* robot = dynamic_cast<SimRobot*>(opened->get());
    EXPECT_NE(robot, nullptr);
    EXPECT_TRUE(robot->drive().Run(hal::Motion::kForward, hal::Seconds(0.3)).ok());
    return robot->ground_truth().pose.y;
  };
  EXPECT_EQ(run("5"), run("5"));
  EXPECT_NE(run("5"), run("6"));
  auto bad = registry.Open("sim", {.config = file, .settings = {{"seed", "x"}}});
  EXPECT_EQ(bad.status().code(), hal::StatusCode::kInvalidArgument);
  EXPECT_EQ(registry.Open("sim", {}).status().code(), hal::StatusCode::kInvalidArgument);
}

TEST(SimConfig, TheCharacterizationScenarioOpens) {
  auto robot = OpenSimRobot(LoadSimConfig(OTSLAM_SOURCE_DIR "/scenarios/characterize.yaml"));
  EXPECT_EQ(robot->ground_truth().world.name, "open-floor");
  EXPECT_TRUE(robot->ground_truth().world.IsInsideWalls({0.0, 0.0}));
}

TEST(SimConfig, BadScenariosNameTheField) {
  EXPECT_THAT(ErrorOf(WriteScenario("typo.yaml", kGood + "  sede: 3\n")),
              HasSubstr("field 'sim.sede': unknown key"));
  std::string flat = kGood;
  flat.replace(flat.find("full"), 4, "flat");
  EXPECT_THAT(ErrorOf(WriteScenario("flat.yaml", flat)),
              HasSubstr("field 'sim.battery': expected full, nominal, low or a state of charge"));
  std::string outside = kGood;
  outside.replace(outside.find("x: 0.3"), 6, "x: 2.5");
  EXPECT_THAT(ErrorOf(WriteScenario("outside.yaml", outside)),
              HasSubstr("field 'sim.start': the start position lies outside the world's walls"));
  std::string missing = kGood;
  missing.replace(missing.find("k0073.yaml"), 10, "nope.yaml");
  EXPECT_THAT(ErrorOf(WriteScenario("missing.yaml", missing)), HasSubstr("nope.yaml"));
  EXPECT_THAT(ErrorOf(WriteScenario("nostart.yaml", "  world: a.yaml\n  robot: b.yaml\n")),
              HasSubstr("field 'sim.start': missing"));
}

// The faults: section beside sim: reaches the robot behind the HAL.
TEST(SimConfig, TheFaultsSectionReachesTheRobot) {
  const auto file =
      WriteScenario("faulty.yaml", kGood + "faults:\n  ultrasonic: {missed_echo_probability: 1}\n");
  const SimConfig config = LoadSimConfig(file);
  EXPECT_EQ(config.faults.ultrasonic.missed_echo_probability, 1.0);
  auto robot = OpenSimRobot(config);
  // Facing the north wall 0.9 m away: the robot without the fault hears it.
  EXPECT_FALSE(robot->range().Measure()->distance_m);
  EXPECT_TRUE(OpenSimRobot(LoadSimConfig(WriteScenario("good.yaml", kGood)))
                  ->range()
                  .Measure()
                  ->distance_m);
  EXPECT_THAT(ErrorOf(WriteScenario("badfault.yaml",
                                    kGood + "faults:\n  drive: {left_speed_factor: -1}\n")),
              HasSubstr("field 'faults.drive.left_speed_factor': expected a number from 0 to 1.5"));
}

}  // namespace
}  // namespace otslam::sim
