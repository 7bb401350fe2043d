// The remote backend against robotd serving the simulator, beside the same simulator in
// process: the same commands must give the same robot, bit for bit (clock, range readings,
// pan, photos, and the true pose the physics ends in), because the clock crosses the wire
// exactly and advances only in the waits the client asks for.
#include <gtest/gtest.h>

#include <opencv2/core.hpp>
#include <thread>

#include "hal/remote/remote_robot.h"
#include "hal/remote/robot_server.h"
#include "sim/sim_config.h"

namespace otslam::remote {
namespace {

using namespace std::chrono_literals;
using hal::Motion;

const char* kScenario = OTSLAM_SOURCE_DIR "/scenarios/thesis-test1.yaml";

std::unique_ptr<sim::SimRobot> OpenSim() {
  return sim::OpenSimRobot(sim::LoadSimConfig(kScenario));
}

// One step of a scripted run, applied to any hal::Robot; returns what the robot reported.
std::string Step(hal::Robot& robot, int i) {
  std::string seen;
  // Errors by their code: the remote one says it came from the robot.
  auto note = [&](const hal::Status& s) {
    seen += std::string(hal::StatusCodeName(s.code())) + ";";
  };
  switch (i % 7) {
    case 0:
      note(robot.drive().Run(Motion::kForward, 700ms));
      break;
    case 1: {
      auto r = robot.range().Measure();
      seen += r.ok() ? std::to_string(r->distance_m.value_or(-1.0)) + "@" +
                           std::to_string(r->stamp.count())
                     : hal::StatusCodeName(r.status().code());
      break;
    }
    case 2:
      note(robot.pan().SetAngle(0.4 - 0.1 * (i % 5)));
      break;
    case 3: {
      auto photo = robot.camera().Capture();
      if (photo.ok()) {
        seen += std::to_string(photo->number) + "@" + std::to_string(photo->stamp.count()) + ":" +
                std::to_string(cv::sum(photo->image)[0]) + "/" +
                std::to_string(cv::norm(photo->image, cv::NORM_L2SQR));
      } else {
        seen += hal::StatusCodeName(photo.status().code());
      }
      break;
    }
    case 4:
      note(robot.drive().Run(i % 2 ? Motion::kTurnLeft : Motion::kArcRight, 450ms));
      break;
    case 5:
      note(robot.clock().WaitFor(123456789ns));
      break;
    default:
      note(robot.drive().Run(Motion::kForward, 3s));  // over the sim's maximum: refused
  }
  return seen + " t=" + std::to_string(robot.clock().Now().count());
}

TEST(RemoteSim, SameRunAsInProcess) {
  std::unique_ptr<sim::SimRobot> served = OpenSim();
  ServerOptions options;
  options.control_port = 0;
  options.vision_port = 0;
  options.max_lines_per_s = 0;
  auto server = RobotServer::Listen(*served, nullptr, options);
  ASSERT_TRUE(server.ok()) << server.status().ToString();
  struct Serving {  // robotd's thread, stopped however the test ends
    RobotServer& server;
    std::thread thread{[this] { server.Serve(); }};
    ~Serving() {
      server.Shutdown();
      thread.join();
    }
  };
  auto robotd = std::make_unique<Serving>(**server);

  RemoteOptions client;
  client.control_port = (*server)->control_port();
  client.vision_port = (*server)->vision_port();
  auto remote = RemoteRobot::Connect(client);
  ASSERT_TRUE(remote.ok()) << remote.status().ToString();
  std::unique_ptr<sim::SimRobot> local = OpenSim();

  for (int i = 0; i < 28; ++i) {
    ASSERT_EQ(Step(**remote, i), Step(*local, i)) << "step " << i;
  }
  EXPECT_EQ((*remote)->pan().Angle(), local->pan().Angle());
  EXPECT_EQ((*remote)->pan().Range().max_rad, local->pan().Range().max_rad);
  robotd.reset();  // the served robot is ours alone again

  const geometry::Pose2 there = served->ground_truth().pose;
  const geometry::Pose2 here = local->ground_truth().pose;
  EXPECT_EQ(there.x, here.x);
  EXPECT_EQ(there.y, here.y);
  EXPECT_EQ(there.yaw, here.yaw);
  EXPECT_EQ(served->steps(), local->steps());
  EXPECT_GT(served->steps(), 1000) << "the robot did move";
}

}  // namespace
}  // namespace otslam::remote
