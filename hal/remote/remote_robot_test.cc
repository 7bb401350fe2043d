// robotd's servers and the remote backend against each other over loopback: the server thread
// runs the real Pi backend on its fake GPIO, the test drives it through RemoteRobot (or raw
// lines, as a person with nc would) and reads what reached the motor board.
#include "hal/remote/remote_robot.h"

#include <gtest/gtest.h>

#include <numbers>
#include <opencv2/core.hpp>
#include <random>
#include <thread>

#include "hal/pi/testing/fake_pi.h"
#include "hal/remote/robot_server.h"

namespace otslam::remote {
namespace {

using namespace std::chrono_literals;
using pi::testing::FakePi;

template <typename Done>
bool Eventually(Done done) {  // real time, generous: the machine may be busy
  for (int i = 0; i < 1000; ++i) {
    if (done()) return true;
    std::this_thread::sleep_for(5ms);
  }
  return false;
}

// robotd in a thread: Pi backend on fakes, both servers on free loopback ports.
struct Robotd {
  explicit Robotd(ServerOptions options = Loopback()) {
    auto listening = RobotServer::Listen(*pi.robot, nullptr, options);
    EXPECT_TRUE(listening.ok()) << listening.status().ToString();
    server = std::move(*listening);
    thread = std::thread([this] { served = server->Serve(); });
  }
  ~Robotd() {
    server->Shutdown();
    thread.join();
  }
  static ServerOptions Loopback() {
    ServerOptions options;
    options.control_port = 0;
    options.vision_port = 0;
    return options;
  }
  RemoteOptions Client() const {
    RemoteOptions options;
    options.control_port = server->control_port();
    options.vision_port = server->vision_port();
    return options;
  }
  Connection Raw(int port) const {
    auto c = Connection::Connect("127.0.0.1", port, 5s);
    EXPECT_TRUE(c.ok()) << c.status().ToString();
    return std::move(*c);
  }
  std::string Line(Connection& c) const {
    auto line = c.ReadLine(5s, 100000);
    return line.ok() ? *line : "(" + line.status().ToString() + ")";
  }

  FakePi pi;
  std::unique_ptr<RobotServer> server;
  std::thread thread;
  long long served = 0;
};

TEST(RemoteRobot, EveryHalCallReachesTheRobot) {
  Robotd robotd;
  auto connected = RemoteRobot::Connect(robotd.Client());
  ASSERT_TRUE(connected.ok()) << connected.status().ToString();
  hal::Robot& remote = **connected;
  EXPECT_EQ(remote.BackendName(), "remote:pi");

  EXPECT_EQ(remote.clock().Now(), robotd.pi.clock->Now());
  ASSERT_TRUE(remote.drive().Run(hal::Motion::kArcRight, 400ms).ok());
  EXPECT_EQ(robotd.pi.Latched(), (std::vector<uint8_t>{0x28, 0x00}));
  EXPECT_EQ(remote.clock().Now(), robotd.pi.clock->Now());

  const hal::Timestamp before = remote.clock().Now();
  ASSERT_TRUE(remote.clock().WaitFor(2s).ok());
  EXPECT_EQ(remote.clock().Now(), before + 2s);

  const hal::PanRange range = remote.pan().Range();
  EXPECT_EQ(range.min_rad, -std::numbers::pi / 2);
  EXPECT_EQ(range.max_rad, std::numbers::pi / 2);
  ASSERT_TRUE(remote.pan().SetAngle(0.3).ok());
  EXPECT_EQ(remote.pan().Angle(), 0.3);
  EXPECT_EQ(robotd.pi.robot->pan().Angle(), 0.3);
  EXPECT_EQ(remote.pan().SetAngle(2.0).code(), hal::StatusCode::kInvalidArgument);

  auto reading = remote.range().Measure();
  ASSERT_TRUE(reading.ok()) << reading.status().ToString();
  EXPECT_FALSE(reading->distance_m.has_value());

  ASSERT_TRUE(remote.drive().SetWheelDuty(-1.0, 1.0).ok());
  EXPECT_EQ(robotd.pi.Latched().back(), 0x95);
  ASSERT_TRUE(remote.drive().Stop().ok());
  EXPECT_EQ(robotd.pi.Latched().back(), 0x00);

  const hal::Status refused = remote.drive().Run(hal::Motion::kForward, 11s);
  EXPECT_EQ(refused.code(), hal::StatusCode::kInvalidArgument);
  EXPECT_NE(refused.message().find("within 0..10.000 s"), std::string::npos) << refused.message();
}

TEST(RemoteRobot, ALostRobotsClockStandsStillAndTheNextCallFails) {
  auto robotd = std::make_unique<Robotd>();
  auto connected = RemoteRobot::Connect(robotd->Client());
  ASSERT_TRUE(connected.ok()) << connected.status().ToString();
  hal::Robot& remote = **connected;
  ASSERT_TRUE(remote.clock().WaitFor(2s).ok());
  const hal::Timestamp last = remote.clock().Now();
  EXPECT_GE(last, hal::Timestamp(2s));
  robotd.reset();                         // robotd gone
  EXPECT_EQ(remote.clock().Now(), last);  // not back to zero
  EXPECT_FALSE(remote.drive().Run(hal::Motion::kForward, 100ms).ok());
}

TEST(RemoteRobot, PhotosArriveBitForBit) {
  Robotd robotd;
  auto remote = RemoteRobot::Connect(robotd.Client());
  ASSERT_TRUE(remote.ok()) << remote.status().ToString();
  pi::testing::FakeClock clock;
  pi::testing::FakeCamera same_camera(clock);  // what the robot's camera gives, in-process
  for (int i = 0; i < 2; ++i) {
    auto photo = (*remote)->camera().Capture();
    ASSERT_TRUE(photo.ok()) << photo.status().ToString();
    auto expected = same_camera.Capture();
    EXPECT_EQ(photo->number, expected->number);
    EXPECT_EQ(photo->image.type(), CV_8UC1);
    EXPECT_EQ(cv::norm(photo->image, expected->image, cv::NORM_INF), 0.0);
  }
}

TEST(RobotServer, OneControllingClientAtATime) {
  Robotd robotd;
  auto first = RemoteRobot::Connect(robotd.Client());
  ASSERT_TRUE(first.ok());
  auto second = RemoteRobot::Connect(robotd.Client());
  ASSERT_FALSE(second.ok());
  EXPECT_NE(second.status().message().find("busy"), std::string::npos) << second.status().message();
  ASSERT_TRUE((*first)->drive().Run(hal::Motion::kForward, 100ms).ok());  // still in control
}

TEST(RobotServer, LostClientStopsTheMotors) {
  Robotd robotd;
  {
    auto remote = RemoteRobot::Connect(robotd.Client());
    ASSERT_TRUE(remote.ok());
    ASSERT_TRUE((*remote)->drive().SetWheelDuty(1.0, 1.0).ok());
    EXPECT_EQ(robotd.pi.Latched().back(), 0x39);
  }  // the laptop goes away
  ASSERT_TRUE(Eventually([&] { return robotd.pi.Latched().back() == 0x00; }));
  // And the next client may take over.
  auto next = RemoteRobot::Connect(robotd.Client());
  ASSERT_TRUE(next.ok()) << next.status().ToString();
}

TEST(RobotServer, PersonWithNetcat) {
  Robotd robotd;
  Connection nc = robotd.Raw(robotd.server->control_port());
  EXPECT_EQ(robotd.Line(nc), "otslam-robot 1 control backend=pi (help lists the commands)");
  ASSERT_TRUE(nc.Send("1 0.5\r\n").ok());  // telnet-style line end
  EXPECT_EQ(robotd.Line(nc).substr(0, 8), "ok time=");
  ASSERT_TRUE(nc.Send(std::string(5000, 'x') + "\ntime\n").ok());
  EXPECT_EQ(robotd.Line(nc), "error bad-request line longer than 200 bytes: ignored");
  EXPECT_EQ(robotd.Line(nc).substr(0, 8), "ok time=");
  ASSERT_TRUE(nc.Send("fly 3\nquit\n").ok());
  EXPECT_EQ(robotd.Line(nc).substr(0, 42), "error bad-request unknown command 'fly' on");
  EXPECT_EQ(robotd.Line(nc), "ok bye=1");
  EXPECT_EQ(nc.ReadLine(2s, 100).status().code(), hal::StatusCode::kUnavailable);  // closed
}

TEST(RobotServer, FastClientIsSlowedToTheRate) {
  ServerOptions options = Robotd::Loopback();
  options.max_lines_per_s = 100;
  options.burst_lines = 5;
  Robotd robotd(options);
  Connection nc = robotd.Raw(robotd.server->control_port());
  robotd.Line(nc);
  std::string lines;
  for (int i = 0; i < 35; ++i) lines += "time\n";
  const auto start = std::chrono::steady_clock::now();
  ASSERT_TRUE(nc.Send(lines).ok());
  for (int i = 0; i < 35; ++i) ASSERT_EQ(robotd.Line(nc).substr(0, 8), "ok time=") << i;
  EXPECT_GE(std::chrono::steady_clock::now() - start, 280ms) << "30 lines beyond the burst";
}

// Clients sending random bytes, random protocol words and overlong lines, hanging up at random:
// robotd never crashes, every hang-up leaves the motors stopped, and it still answers.
TEST(RobotServer, FuzzedClientsLeaveTheMotorsStoppedAndTheServerAnswering) {
  Robotd robotd;
  std::mt19937 random(7);
  const std::vector<std::string> words = {"1 0.01",   "duty 1 1", "duty -0.5 0.2", "22 30", "d",
                                          "wait 0.1", "20 0.02",  "photo",         "5",     "quit"};
  for (int client = 0; client < 40; ++client) {
    Connection nc = robotd.Raw(random() % 3 == 0 ? robotd.server->vision_port()
                                                 : robotd.server->control_port());
    std::string bytes;
    for (int n = random() % 30; n > 0; --n) {
      switch (random() % 4) {
        case 0:
          bytes += words[random() % words.size()] + "\n";
          break;
        case 1:
          for (int k = random() % 50; k > 0; --k) bytes += static_cast<char>(random() % 256);
          break;
        case 2:
          bytes += std::string(random() % 600, 'a' + random() % 26);
          break;
        default:
          bytes += "\n";
      }
    }
    (void)nc.Send(bytes);
    if (random() % 2 == 0) std::this_thread::sleep_for(1ms);
  }  // each client hangs up when its Connection goes out of scope
  // The last hang-ups may still be in flight: the port is busy until robotd has seen them.
  hal::Result<std::unique_ptr<RemoteRobot>> remote =
      hal::Status(hal::StatusCode::kUnavailable, "not tried");
  ASSERT_TRUE(Eventually([&] { return (remote = RemoteRobot::Connect(robotd.Client())).ok(); }))
      << remote.status().ToString();
  const hal::Status waited = (*remote)->clock().WaitFor(1ms);
  EXPECT_TRUE(waited.ok()) << waited.ToString();
  EXPECT_EQ(robotd.pi.Latched().back(), 0x00);
}

}  // namespace
}  // namespace otslam::remote
