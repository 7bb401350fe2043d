#include "sim/robot_model.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <sstream>

#include "core/io/input_error.h"

namespace otslam::sim {
namespace {

using ::testing::HasSubstr;

const char* kDefaultFile = OTSLAM_SOURCE_DIR "/robots/k0073.yaml";

std::string DefaultText() {
  std::ifstream in(kDefaultFile);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// The error message for the default file with `from` replaced by `to` (once).
std::string ErrorWith(const std::string& from, const std::string& to) {
  std::string text = DefaultText();
  const size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at == std::string::npos) return "";
  text.replace(at, from.size(), to);
  try {
    ParseRobotModel(text, "broken.yaml");
  } catch (const io::InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(RobotModel, DefaultFileLoadsAndIsValid) {
  const RobotModel model = LoadRobotModel(kDefaultFile);
  std::string error;
  EXPECT_TRUE(model.IsValid(&error)) << error;
  EXPECT_EQ(model.name, "UCTRONICS K0073");
  EXPECT_GT(model.wheels[kFrontLeft].y(), 0.0);
  EXPECT_LE(model.physics_step_s, 0.001);
}

TEST(RobotModel, WritesWhatItReads) {
  const RobotModel model = LoadRobotModel(kDefaultFile);
  const std::string yaml = RobotModelToYaml(model, "round trip\nsecond line");
  EXPECT_EQ(yaml.rfind("# round trip\n# second line\n", 0), 0u);
  const RobotModel again = ParseRobotModel(yaml, "again.yaml");
  EXPECT_EQ(RobotModelToYaml(again, ""), RobotModelToYaml(model, ""));
  EXPECT_NEAR(again.camera.pan_max_rad, model.camera.pan_max_rad, 1e-6);
}

// Each broken file is named with its line and field, and says what was expected.
TEST(RobotModel, BrokenFilesNameTheFieldAndLine) {
  const std::string text = DefaultText();
  const int mass_line = 1 + std::count(text.begin(), text.begin() + text.find("mass_kg:"), '\n');
  EXPECT_THAT(ErrorWith("mass_kg: 1.1", "mass_kg: -1"),
              HasSubstr("broken.yaml:" + std::to_string(mass_line) +
                        ": field 'chassis.mass_kg': expected a positive number"));
  EXPECT_THAT(ErrorWith("mass_kg: 1.1", "mass_kg: .nan"),
              HasSubstr("field 'chassis.mass_kg': expected a finite number"));
  EXPECT_THAT(ErrorWith("  lateral:", "  latteral:"),
              HasSubstr("field 'friction.latteral': unknown key"));
  EXPECT_THAT(ErrorWith("  rear_right: [", "  rear_right: [1, "),
              HasSubstr("field 'wheels.rear_right': expected a list of 2 numbers"));
  EXPECT_THAT(ErrorWith("  pan_min_deg: -90", "  pan_min_deg: 10"),
              HasSubstr("field 'camera.pan_min_deg': expected a number from -180 to 0"));
  EXPECT_THAT(ErrorWith("  rays: 7", "  rays: seven"),
              HasSubstr("field 'ultrasonic.rays': expected an integer, got 'seven'"));
  EXPECT_THAT(ErrorWith("  missed_echo_probability: ", "  missed_echo_probability: 2 #"),
              HasSubstr("expected a number from 0 to 1"));
  EXPECT_THAT(ErrorWith("physics_step_s: 0.001", "physics_step_s: 0.01"),
              HasSubstr("field 'physics_step_s': expected a number from 1e-05 to 0.001"));
  EXPECT_THAT(ErrorWith("variation:\n", "variations:\n"), HasSubstr("unknown key"));
  EXPECT_THAT(ErrorWith("    duration_sd_s: ", "    duration_sd: "),
              HasSubstr("field 'variation.turn.duration_sd': unknown key"));
}

TEST(RobotModel, InconsistentPartsAreRejected) {
  EXPECT_THAT(ErrorWith("front_left: [", "front_left: [0.5, 0.0] #"),
              HasSubstr("wheel front_left lies outside the chassis footprint"));
  EXPECT_THAT(ErrorWith("front_left: [", "front_left: [-0.06, 0.07] #"),
              HasSubstr("wheel front_left is not where its name says"));
  EXPECT_THAT(ErrorWith("  low_level: ", "  low_level: 0.9 #"),
              HasSubstr("need 0 <= low_level < nominal_level"));
}

TEST(RobotModel, MissingFileAndMissingFieldsAreNamed) {
  try {
    LoadRobotModel("/nonexistent/robot.yaml");
    FAIL();
  } catch (const io::InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("/nonexistent/robot.yaml"));
    EXPECT_THAT(e.what(), HasSubstr("cannot open"));
  }
  std::string text = DefaultText();
  const size_t line = text.find("  stall_force_n: ");
  ASSERT_NE(line, std::string::npos);
  text.erase(line, text.find('\n', line) + 1 - line);
  try {
    ParseRobotModel(text, "short.yaml");
    FAIL();
  } catch (const io::InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("field 'motor.stall_force_n': missing"));
  }
}

}  // namespace
}  // namespace otslam::sim
