// `otslam characterize` on a real robot, on a machine without one: the command's own code
// (tools/otslam/cmd_characterize.cc) with the real `pi` backend behind a counter, so a test can
// tell that a rig which cannot measure (no camera at /dev/videoN, a bad calibration, a bad
// option) stops with exit code 2 and a message naming what is wrong before the robot is ever
// opened: nothing moves. The rig's measuring itself is tested on the simulator
// (sim/overhead_rig_test.cc).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "core/io/input_error.h"
#include "hal/pi/pi_robot.h"
#include "tools/otslam/commands.h"
#if OTSLAM_HAVE_SIM
#include "sim/sim_config.h"
#endif

namespace otslam::cli {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

struct Outcome {
  int exit_code = -1;
  std::string output;  // what the command wrote to stdout
  std::string errors;  // and to stderr
  int robots_opened = 0;
};

// A device number no machine running the tests has.
constexpr int kNoSuchCamera = 97;

Outcome Characterize(const std::vector<std::string>& args) {
  Outcome outcome;
  Context context;
  context.backends.Register("pi", "the real pi backend, counted",
                            [&outcome](const hal::BackendOptions& options) {
                              ++outcome.robots_opened;
                              return pi::OpenPiRobot(options);
                            });
#if OTSLAM_HAVE_SIM
  context.backends.Register("sim", "the simulator", sim::OpenSimBackend);
#endif
  CLI::App app;
  AddCharacterizeCommand(app, context);
  std::vector<std::string> argv = {"characterize"};
  argv.insert(argv.end(), args.begin(), args.end());
  std::reverse(argv.begin(), argv.end());  // CLI11 takes them last first
  ::testing::internal::CaptureStdout();
  ::testing::internal::CaptureStderr();
  try {
    app.parse(argv);
    outcome.exit_code = context.action();
  } catch (const CLI::ParseError& e) {
    outcome.exit_code = kExitBadInput;
    std::fprintf(stderr, "%s\n", e.what());
  } catch (const io::InputError& e) {  // as main() maps it
    outcome.exit_code = kExitBadInput;
    std::fprintf(stderr, "otslam: %s\n", e.what());
  }
  outcome.errors = ::testing::internal::GetCapturedStderr();
  outcome.output = ::testing::internal::GetCapturedStdout();
  return outcome;
}

TEST(CharacterizeOnARealRobot, NoCameraAtTheDeviceStopsBeforeTheRobotIsOpened) {
  const std::string device = "/dev/video" + std::to_string(kNoSuchCamera);
  ASSERT_FALSE(std::filesystem::exists(device));
  const Outcome out =
      Characterize({"--backend", "pi", "--overhead-camera", std::to_string(kNoSuchCamera)});
  EXPECT_EQ(out.exit_code, kExitBadInput);
  EXPECT_THAT(out.errors, HasSubstr("otslam: characterize: overhead camera: unavailable: no video "
                                    "capture device " +
                                    device + " (nothing was moved)"));
  // Without a calibration file it says which one it uses and why that matters.
  EXPECT_THAT(out.errors, HasSubstr("no --overhead-calibration: using the thesis's camera"));
  // OpenCV's own warning about the device is not shown.
  EXPECT_THAT(out.errors, Not(HasSubstr("VIDEOIO")));
  EXPECT_EQ(out.robots_opened, 0);
}

TEST(CharacterizeOnARealRobot, WithoutAnOverheadCameraSaysWhatItNeeds) {
  const Outcome out = Characterize({"--backend", "pi"});
  EXPECT_EQ(out.exit_code, kExitBadInput);
  EXPECT_THAT(out.errors, HasSubstr("--backend pi needs --overhead-camera N: the USB camera "
                                    "(/dev/videoN) fixed above the floor"));
  EXPECT_EQ(out.robots_opened, 0);
}

TEST(CharacterizeOnARealRobot, ABadCalibrationFileIsNamed) {
  const std::string file = OTSLAM_SOURCE_DIR "/README.md";  // not a calibration
  const Outcome out = Characterize({"--backend", "pi", "--overhead-camera",
                                    std::to_string(kNoSuchCamera), "--overhead-calibration", file});
  EXPECT_EQ(out.exit_code, kExitBadInput);
  EXPECT_THAT(out.errors, HasSubstr("otslam: " + file + ":"));
  EXPECT_THAT(out.errors, Not(HasSubstr("/dev/video")));  // stopped at the file, before the camera
  EXPECT_EQ(out.robots_opened, 0);
}

TEST(CharacterizeOnARealRobot, OptionsThatCannotWorkAreRefused) {
  const std::string camera = std::to_string(kNoSuchCamera);
  struct Case {
    std::vector<std::string> args;
    std::string message;
  };
  const Case cases[] = {
    {{"--backend", "pi", "--overhead-camera", camera, "--ground-truth"},
     "--ground-truth is the simulator's only"},
    {{"--backend", "pi", "--overhead-camera", camera, "--floor-marker", "1"},
     "the floor marker must not be marker 1, the robot's back marker"},
    {{"--backend", "pi", "--overhead-camera", camera, "--floor-marker", "9"},
     "floor marker ID 9: the printable markers are 1 to 4"},
    {{"--backend", "pi", "--overhead-camera", "-1"}, "--overhead-camera"},
    {{"--backend", "pi", "--overhead-camera", camera, "--floor-marker-size", "0"},
     "--floor-marker-size"},
    {{"--backend", "lego", "--overhead-camera", camera}, "no backend 'lego' in this build"},
    {{"--backend", "pi", "--overhead-camera", camera, "--seed", "3"},
     "--seed is the simulator's only"},
    {{"--backend", "pi", "--overhead-camera", camera, "--tables", "/no/such/dir"},
     "/no/such/dir/turn.csv: cannot be read"},
#if OTSLAM_HAVE_SIM
    {{"--backend", "sim", "--overhead-camera", camera},
     "--overhead-camera and --overhead-calibration are for a real robot"},
#endif
  };
  for (const Case& c : cases) {
    const Outcome out = Characterize(c.args);
    EXPECT_EQ(out.exit_code, kExitBadInput) << c.message;
    EXPECT_THAT(out.errors, HasSubstr(c.message));
    EXPECT_EQ(out.robots_opened, 0) << c.message;
  }
}

#if OTSLAM_HAVE_SIM
// The rig check through the simulator's overhead camera: the floor from worlds/open-floor.yaml's
// floor marker at (0, -0.30), the back marker 3 cm behind the robot's centre at the origin, so
// 3 cm behind and 30 cm to the left of the floor marker, heading along its top.
TEST(CharacterizeCheckRig, PrintsWhereTheCameraSeesTheBackMarker) {
  const Outcome out = Characterize({"--backend", "sim", "--check-rig", "--config",
                                    OTSLAM_SOURCE_DIR "/scenarios/characterize.yaml"});
  EXPECT_EQ(out.exit_code, kExitOk) << out.errors;
  EXPECT_THAT(out.output, HasSubstr("overhead camera (simulated): 1.10"));
  const auto at = out.output.find("back marker 1 at x ");
  ASSERT_NE(at, std::string::npos) << out.output;
  double x_cm = 0, y_cm = 0, heading_deg = 0;
  ASSERT_EQ(std::sscanf(out.output.c_str() + at, "back marker 1 at x %lf cm, y %lf cm, heading %lf",
                        &x_cm, &y_cm, &heading_deg),
            3);
  EXPECT_NEAR(x_cm, -3.0, 0.3);
  EXPECT_NEAR(y_cm, 30.0, 0.3);
  EXPECT_NEAR(heading_deg, 0.0, 0.5);
  EXPECT_THAT(out.output, Not(HasSubstr("Table 3.3")));  // no run
}

// --seed picks the runs' chance: the same seed repeats the tables, another one changes them.
TEST(CharacterizeGroundTruth, TheSeedPicksTheRuns) {
  auto tables = [](const std::string& seed) {
    const Outcome out =
        Characterize({"--backend", "sim", "--ground-truth", "--runs", "2", "--seed", seed,
                      "--config", OTSLAM_SOURCE_DIR "/scenarios/characterize.yaml"});
    EXPECT_EQ(out.exit_code, kExitOk) << out.errors;
    EXPECT_THAT(out.output, HasSubstr("Table 3.5"));
    return out.output;
  };
  const std::string five = tables("5");
  EXPECT_EQ(tables("5"), five);
  EXPECT_NE(tables("6"), five);
}

// The tables --out writes, held with --tables against the very same runs (same seed), meet the
// bar on every row; other runs (another seed) are held against them row by row, not against the
// thesis's.
TEST(CharacterizeGroundTruth, HoldsTheTablesAgainstTheOnesItWrote) {
  const std::string dir = ::testing::TempDir() + "/own_tables";
  auto run = [&](const std::string& seed, const std::string& option) {
    const Outcome out =
        Characterize({"--backend", "sim", "--ground-truth", "--runs", "5", "--seed", seed,
                      "--config", OTSLAM_SOURCE_DIR "/scenarios/characterize.yaml", option, dir});
    EXPECT_EQ(out.exit_code, kExitOk) << out.errors;
    return out.output;
  };
  EXPECT_THAT(run("5", "--out"), HasSubstr("|| thesis deg"));
  const std::string same = run("5", "--tables");
  EXPECT_THAT(same, HasSubstr("|| yours  deg"));
  EXPECT_THAT(same, HasSubstr("bar: 30 of 30 rows meet it"));
  EXPECT_THAT(run("6", "--tables"), Not(HasSubstr("bar: 30 of 30")));
}
#endif

}  // namespace
}  // namespace otslam::cli
