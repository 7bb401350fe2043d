// The robot protocol's commands on the real Pi backend over its fake GPIO: what each line does
// to the motor board, servo and sensor lines, and that bad lines do nothing at all.
#include "hal/remote/robot_session.h"

#include <gtest/gtest.h>

#include <random>

#include "hal/pi/testing/fake_pi.h"
#include "hal/remote/protocol.h"
#include "tests/support/marker_scene.h"

namespace otslam::remote {
namespace {

using namespace std::chrono_literals;
using pi::testing::FakePi;

struct Session {
  FakePi pi;
  RobotSession session{*pi.robot, nullptr};
  std::string operator()(std::string_view line, Channel channel = Channel::kControl) {
    bool quit = false;
    return session.Handle(channel, line, &quit);
  }
};

TEST(RobotSession, GreetingNamesProtocolChannelAndBackend) {
  Session s;
  EXPECT_EQ(s.session.Greeting(Channel::kControl),
            "otslam-robot 1 control backend=pi (help lists the commands)\n");
}

TEST(RobotSession, ThesisMotionCodesRunTheirPrimitive) {
  const std::vector<std::pair<const char*, uint8_t>> codes = {
      {"0", 0x95}, {"1", 0x39}, {"2", 0x6A}, {"3", 0xC6}, {"20", 0x11}, {"21", 0x28}};
  for (const auto& [code, byte] : codes) {
    Session s;
    const hal::Timestamp start = s.pi.clock->Now();
    const std::string reply = s(std::string(code) + " 0.25");
    const Reply parsed = ParseReply(reply.substr(0, reply.size() - 1));
    ASSERT_TRUE(parsed.status.ok()) << reply;
    EXPECT_EQ(s.pi.Latched(), (std::vector<uint8_t>{byte, 0x00})) << code;
    EXPECT_EQ(ParseSeconds(*parsed.Field("time")), start + 250ms + 52us) << "shift, run, shift";
  }
}

TEST(RobotSession, StopPanRangeDutyAndClock) {
  Session s;
  EXPECT_EQ(s("5").substr(0, 8), "ok time=");
  EXPECT_EQ(s.pi.Latched(), std::vector<uint8_t>{0x00});

  s.pi.gpio->ClearWrites();
  const std::string pan = s("22 45");
  EXPECT_NE(pan.find(" angle=0.7853981633974483 angle_deg=45\n"), std::string::npos) << pan;
  const auto pulses = s.pi.gpio->WritesTo({4});
  ASSERT_EQ(pulses.size(), 6u);
  EXPECT_EQ(pulses[1].t - pulses[0].t, 1915us);
  EXPECT_EQ(s("22 91").substr(0, 23), "error invalid-argument ");

  const std::string range = s("d");  // nothing answers the trigger: no echo
  EXPECT_NE(range.find(" m=none cm=none\n"), std::string::npos) << range;

  s.pi.gpio->ClearWrites();
  ASSERT_EQ(s("duty 1 -1").substr(0, 2), "ok");
  EXPECT_EQ(s.pi.Latched(), std::vector<uint8_t>{0x6A});
  ASSERT_EQ(s("5").substr(0, 2), "ok");

  const hal::Timestamp before = s.pi.clock->Now();
  const Reply waited = ParseReply(s("wait 1.5"));
  EXPECT_EQ(ParseSeconds(*waited.Field("time")), before + 1500ms);
  const Reply until = ParseReply(s("wait_until 100"));
  EXPECT_EQ(ParseSeconds(*until.Field("time")), 100s);
  EXPECT_EQ(ParseReply(s("time")).Field("time").value(), "100.000000000");

  const Reply info = ParseReply(s("info"));
  EXPECT_EQ(*info.Field("backend"), "pi");
  EXPECT_EQ(*info.Field("pan"), "0.7853981633974483");
  EXPECT_EQ(*info.Field("pan_min"), "-1.5707963267948966");
}

TEST(RobotSession, RangeReportsCentimetresAndMetres) {
  Session s;
  s.pi.gpio->OnWrite([&](const pi::testing::LineWrite& w) {
    if (w.line != 26 || w.value) return;
    s.pi.gpio->PushEdge(23, {true, w.t + 300us});
    s.pi.gpio->PushEdge(23, {false, w.t + 300us + 1000us});
  });
  const std::string reply = s("d");
  EXPECT_NE(reply.find(" m=0.17 cm=17\n"), std::string::npos) << reply;
}

TEST(RobotSession, RobotRefusalIsReportedAndStopsTheMotors) {
  Session s;
  const std::string reply = s("1 10.5");
  EXPECT_EQ(reply.substr(0, 23), "error invalid-argument ") << reply;
  EXPECT_EQ(s.pi.Latched(), std::vector<uint8_t>{0x00});
}

TEST(RobotSession, MalformedLinesChangeNothing) {
  Session s;
  for (const char* bad : {"",
                          "   ",
                          "1",
                          "1 -0.5",
                          "1 0.5 2",
                          "1 abc",
                          "1 1e1",
                          "22",
                          "22 left",
                          "22 nan",
                          "d 3",
                          "4 1",
                          "6",
                          "7",
                          "duty 1",
                          "duty 1 x",
                          "wait",
                          "wait -1",
                          "pan 1 2",
                          "help me",
                          "quit now",
                          "photo",
                          "{\"version\":2}",
                          "1 0.5\x01",
                          "\xff\xfe",
                          "5 x"}) {
    const std::string reply = s(bad);
    EXPECT_EQ(reply.substr(0, 18), "error bad-request ") << "'" << bad << "' -> " << reply;
    EXPECT_EQ(reply.back(), '\n');
  }
  EXPECT_TRUE(s.pi.gpio->Writes().empty());
  EXPECT_EQ(s.pi.clock->Now(), hal::Timestamp::zero() + 750ms + 26us) << "as Start() left it";
}

TEST(RobotSession, VisionPhotoSendsExactPixels) {
  Session s;
  const std::string reply = s("photo", Channel::kVision);
  const size_t newline = reply.find('\n');
  const Reply header = ParseReply(reply.substr(0, newline));
  ASSERT_TRUE(header.status.ok()) << reply.substr(0, newline);
  EXPECT_EQ(*header.Field("photo"), "1");
  EXPECT_EQ(*header.Field("type"), "grey");
  EXPECT_EQ(*header.Field("bytes"), "307200");
  ASSERT_EQ(reply.size(), newline + 1 + 307200);
  EXPECT_EQ(static_cast<uint8_t>(reply[newline + 1 + 640 * 2 + 5]), (2 * 3 + 5 * 7 + 11) % 256);
  EXPECT_EQ(s("1 0.5", Channel::kVision).substr(0, 18), "error bad-request ");
  EXPECT_EQ(s("detect", Channel::kVision).substr(0, 18), "error unavailable ");
}

// The vision server runs the real detector on the robot's photo and sends the thesis's tuples:
// the same as detecting the same photo in-process, marker for marker.
TEST(RobotSession, DetectSendsTheDetectorsTuples) {
  const camera::CameraModel camera = camera::ThesisCamera();
  std::vector<test_support::PlacedMarker> placed;
  for (int id : {1, 3}) {
    test_support::PlacedMarker m;
    m.id = id;
    m.art = std::make_shared<test_support::MarkerArt>(test_support::OrderTypeArt(id));
    m.T_camera_marker = test_support::MarkerPoseOnRay(camera, {id == 1 ? 200.0 : 440.0, 240.0}, 0.6,
                                                      0.3 * id, 0.2, 0.0);
    placed.push_back(m);
  }
  const test_support::Scene scene = test_support::RenderScene(camera, placed, {});
  FakePi pi(pi::testing::FullSpeedConfig(), false, std::make_unique<pi::testing::FakeClock>(),
            scene.image);
  const Detector detector = MarkerDetector(camera, markers::DefaultDetectorOptions());
  RobotSession session(*pi.robot, detector);
  bool quit = false;
  const std::string reply = session.Handle(Channel::kVision, "p", &quit);

  const auto expected = detector(scene.image);
  ASSERT_EQ(expected.size(), 2u) << "the detector finds both markers in-process";
  std::string tuples;
  for (const auto& d : expected) tuples += FormatDetection(1, d);
  const size_t header_end = reply.find('\n') + 1;
  const Reply header = ParseReply(reply.substr(0, header_end));
  ASSERT_TRUE(header.status.ok()) << reply;
  EXPECT_EQ(*header.Field("photo"), "1");
  EXPECT_EQ(*header.Field("found"), "1");
  EXPECT_EQ(*header.Field("markers"), "2");
  EXPECT_EQ(reply.substr(header_end), tuples);
  EXPECT_NE(tuples.find(" id=1 "), std::string::npos);
  EXPECT_NE(tuples.find(" id=3 "), std::string::npos);
}

TEST(RobotSession, DetectionTupleFormat) {
  markers::MarkerDetection d;
  d.id = 2;
  d.index_in_photo = 1;
  for (int i = 0; i < 6; ++i) d.points[i] = {100.0 + i, 200.5 - i};
  d.centroid = {102.5, 198.0};
  d.T_camera_marker.translation() = Eigen::Vector3d(0.1, -0.02, 0.85);
  d.rms_px = 0.25;
  d.ambiguity = 0.5;
  EXPECT_EQ(FormatDetection(7, d),
            "marker photo=7 id=2 index=1 "
            "points=100,200.5,101,199.5,102,198.5,103,197.5,104,196.5,105,195.5 "
            "centroid=102.5,198 R=1,0,0,0,1,0,0,0,1 t=0.1,-0.02,0.85 rms_px=0.25 ambiguity=0.5\n");
}

// Random lines, half of them built from the protocol's own words with random arguments: every
// one gets exactly one reply line that is ok or error, and after each the motors are stopped
// (except after an accepted raw duty, which holds by design until the next command).
TEST(RobotSession, FuzzedLinesNeverLeaveTheMotorsRunning) {
  Session s;
  std::mt19937 random(2022);
  const std::vector<std::string> words = {
      "0",          "1",    "2",    "3",    "5",     "d", "20",   "21", "22", "pan", "duty", "wait",
      "wait_until", "time", "info", "help", "photo", "p", "quit", "9",  "-1", "0.5", "1e9",  "nan"};
  auto number = [&] {
    switch (random() % 5) {
      case 0:
        return std::to_string(random() % 20);
      case 1:
        return FormatReal(std::uniform_real_distribution<double>(-3, 3)(random));
      case 2:
        return FormatSeconds(hal::Duration(random() % 3000000000ll));
      case 3:
        return std::string("-") + std::to_string(random() % 5);
      default:
        return std::string(1 + random() % 3, static_cast<char>(random() % 256));
    }
  };
  uint8_t motors = 0x00;  // the direction byte on the motor board
  for (int i = 0; i < 3000; ++i) {
    std::string line;
    if (random() % 2 == 0) {
      line = words[random() % words.size()];
      for (unsigned n = random() % 4; n > 0; --n) line += " " + number();
    } else {
      for (unsigned n = random() % 40; n > 0; --n) line += static_cast<char>(random() % 256);
    }
    s.pi.gpio->ClearWrites();
    const Channel channel = random() % 4 == 0 ? Channel::kVision : Channel::kControl;
    const std::string reply = s(line, channel);
    ASSERT_TRUE(reply.rfind("ok", 0) == 0 || reply.rfind("error ", 0) == 0) << line;
    ASSERT_NE(reply.find('\n'), std::string::npos);  // photo bytes follow their header line
    const std::vector<uint8_t> bytes = s.pi.Latched();
    if (!bytes.empty()) motors = bytes.back();
    const bool duty = line.rfind("duty", 0) == 0 && reply.rfind("ok", 0) == 0;
    if (!duty) {
      ASSERT_EQ(motors, 0x00) << "after '" << line << "'";
    } else {
      ASSERT_EQ(s("5").substr(0, 2), "ok");
      motors = 0x00;
    }
  }
  EXPECT_EQ(s("time").substr(0, 8), "ok time=");
}

}  // namespace
}  // namespace otslam::remote
