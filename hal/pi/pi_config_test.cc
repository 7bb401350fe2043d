#include "hal/pi/pi_config.h"

#include <gtest/gtest.h>

#include "core/io/input_error.h"

namespace otslam::pi {
namespace {

// The error a broken file gives, as the user sees it.
io::InputError ErrorOf(const std::string& yaml) {
  try {
    ParsePiConfig(yaml, "broken.yaml");
  } catch (const io::InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no error for:\n" << yaml;
  return io::InputError("", 0, "", "");
}

TEST(PiConfig, ShippedFileSpellsOutTheDefaults) {
  const PiConfig loaded = LoadPiConfig(OTSLAM_ROBOTS_DIR "/k0073-pi.yaml");
  EXPECT_TRUE(loaded == PiConfig{});
  std::string error;
  EXPECT_TRUE(loaded.IsValid(&error)) << error;
}

TEST(PiConfig, DefaultsAreTheK0073s) {
  const PiConfig c;
  EXPECT_EQ(c.chip, "gpiochip0");
  EXPECT_EQ(c.drive.latch_line, 21);
  EXPECT_EQ(c.drive.clock_line, 20);
  EXPECT_EQ(c.drive.data_line, 16);
  ASSERT_EQ(c.drive.motors.size(), 4u);
  EXPECT_EQ(c.drive.motors[2].enable_line, 13);
  EXPECT_EQ(c.pan.line, 4);
  EXPECT_EQ(c.tilt.line, 25);
  EXPECT_EQ(c.ultrasonic.trigger_line, 26);
  EXPECT_EQ(c.ultrasonic.echo_line, 23);
  EXPECT_EQ(c.pan.centre_pulse, std::chrono::microseconds(1410));
}

TEST(PiConfig, PartialFileOverridesOnlyWhatItNames) {
  const PiConfig c = ParsePiConfig(
      "drive: {duty: 0.8, max_primitive_s: 4}\npan: {us_per_90deg: -1000}\n"
      "camera: {source: video-capture, device: 2, colour: true}\n",
      "partial.yaml");
  EXPECT_DOUBLE_EQ(c.drive.duty, 0.8);
  EXPECT_EQ(c.drive.max_primitive, std::chrono::seconds(4));
  EXPECT_EQ(c.pan.pulse_per_quarter_turn, std::chrono::microseconds(-1000));
  EXPECT_EQ(c.camera.source, CameraSource::kVideoCapture);
  EXPECT_EQ(c.camera.device, 2);
  EXPECT_TRUE(c.camera.colour);
  EXPECT_EQ(c.drive.latch_line, 21);
  EXPECT_EQ(c.tilt, PiConfig{}.tilt);
}

TEST(PiConfig, UnknownKeyNamesFileLineAndField) {
  const io::InputError e = ErrorOf("gpio:\n  chip: gpiochip0\ndrive:\n  dutty: 0.4\n");
  EXPECT_EQ(e.file(), "broken.yaml");
  EXPECT_EQ(e.line(), 4);
  EXPECT_NE(std::string(e.what()).find("dutty"), std::string::npos) << e.what();
}

TEST(PiConfig, OutOfRangeValueNamesTheField) {
  const io::InputError e = ErrorOf("drive:\n  duty: 1.5\n");
  EXPECT_EQ(e.field(), "drive.duty");
  EXPECT_EQ(e.line(), 2);
}

// A huge duration overflowed the conversion to whole nanoseconds (undefined behaviour, which
// UBSan reports) instead of being rejected.
TEST(PiConfig, HugeDurationsAreRejectedNotOverflowed) {
  const io::InputError e = ErrorOf("drive:\n  shift_edge_us: 1e300\n");
  EXPECT_EQ(e.field(), "drive.shift_edge_us");
  EXPECT_NE(std::string(e.what()).find("expected a number from 0 to 3.6e+09"), std::string::npos)
      << e.what();
  EXPECT_EQ(ErrorOf("camera: {exposure_us: -1}\n").field(), "camera.exposure_us");
  EXPECT_EQ(ParsePiConfig("drive: {watchdog_grace_ms: 3600000}\n", "ok.yaml").drive.watchdog_grace,
            std::chrono::hours(1));
}

TEST(PiConfig, LineUsedTwiceNamesBothUsers) {
  const io::InputError e = ErrorOf("pan: {line: 4}\nultrasonic:\n  trigger: 26\n  echo: 4\n");
  EXPECT_EQ(e.field(), "ultrasonic.echo");
  EXPECT_EQ(e.line(), 4);
  EXPECT_NE(std::string(e.what()).find("already used by pan.line"), std::string::npos) << e.what();
}

TEST(PiConfig, DirectionBitUsedTwiceIsAnError) {
  const io::InputError e = ErrorOf(
      "drive:\n  motors:\n"
      "    - {name: A, side: left, enable: 5, forward_bit: 3, backward_bit: 2}\n"
      "    - {name: B, side: right, enable: 6, forward_bit: 3, backward_bit: 1}\n");
  EXPECT_EQ(e.field(), "drive.motors[1].forward_bit");
  EXPECT_EQ(e.line(), 4);
}

TEST(PiConfig, MotorsOnOneSideOnlyAreAnError) {
  const io::InputError e = ErrorOf(
      "drive:\n  motors:\n"
      "    - {name: A, side: left, enable: 5, forward_bit: 3, backward_bit: 2}\n");
  EXPECT_EQ(e.field(), "drive.motors");
}

TEST(PiConfig, BadChoiceListsTheChoices) {
  const io::InputError e = ErrorOf("camera:\n  source: webcam\n");
  EXPECT_EQ(e.field(), "camera.source");
  EXPECT_NE(std::string(e.what()).find("video-capture"), std::string::npos) << e.what();
}

TEST(PiConfig, ServoCalibrationMustBeOrdered) {
  const io::InputError e = ErrorOf("tilt:\n  min_us: 1500\n");
  EXPECT_EQ(e.field(), "tilt.centre_us");
  EXPECT_EQ(e.line(), 2);  // where the nearest field present in the file (tilt) begins
}

TEST(PiConfig, EvenReadingCountIsRefused) {
  EXPECT_EQ(ErrorOf("ultrasonic: {readings: 2}\n").field(), "ultrasonic.readings");
}

TEST(PiConfig, NotAMapAndMissingMotorKeys) {
  EXPECT_NE(std::string(ErrorOf("- 1\n- 2\n").what()).find("map"), std::string::npos);
  const io::InputError e = ErrorOf("drive:\n  motors:\n    - {name: A, side: left}\n");
  EXPECT_EQ(e.field(), "drive.motors[0].enable");
  EXPECT_EQ(e.line(), 3);
}

TEST(PiConfig, IsValidExplainsProgrammaticMistakes) {
  PiConfig c;
  c.drive.motors[3].enable_line = 5;
  std::string error;
  EXPECT_FALSE(c.IsValid(&error));
  EXPECT_EQ(error, "drive.motors[3].enable: line 5 is already used by drive.motors[0].enable");
}

TEST(PiConfig, MissingFileIsAnInputError) {
  EXPECT_THROW(LoadPiConfig("/nonexistent/pins.yaml"), io::InputError);
}

}  // namespace
}  // namespace otslam::pi
