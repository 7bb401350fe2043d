// The remote backend's ports keep each reply with its request when a reply comes after its
// request gave up: the test plays robotd by hand on a loopback socket, answering late.
#include "hal/remote/request_channel.h"

#include <gtest/gtest.h>
#include <sys/socket.h>
#include <unistd.h>

#include <optional>

namespace otslam::remote {
namespace {

using namespace std::chrono_literals;

constexpr auto kShort = 50ms;  // what the client waits before it gives a reply up
constexpr auto kLong = 5s;     // what either side waits for what is surely coming

// A client channel and the robotd end of the same loopback connection.
struct Loopback {
  Loopback() {
    auto listening = ListenTcp("127.0.0.1", 0);
    EXPECT_TRUE(listening.ok());
    auto client = Connection::Connect("127.0.0.1", LocalPort(*listening), kLong);
    EXPECT_TRUE(client.ok());
    channel.emplace(std::move(*client));
    robotd = Connection(accept(*listening, nullptr, nullptr));
    close(*listening);
  }
  std::string Received() {  // the next line robotd got, or "(nothing)"
    auto line = robotd.ReadLine(kShort, 1000);
    return line.ok() ? *line : "(nothing)";
  }

  std::optional<RequestChannel> channel;
  Connection robotd{-1};
};

TEST(RequestChannel, ALateReplyAndItsPhotoAreNotTakenForTheNextRequests) {
  Loopback link;
  auto first = link.channel->Request("photo raw", kShort);
  ASSERT_FALSE(first.ok());
  EXPECT_EQ(first.status().code(), hal::StatusCode::kTimeout);
  EXPECT_EQ(link.channel->late_replies(), 1);
  EXPECT_EQ(link.Received(), "photo raw");
  // robotd answers the first photo at last, then the second.
  ASSERT_TRUE(link.robotd.Send("ok photo=1 bytes=4\nAAAAok photo=2 bytes=4\nBBBB").ok());

  auto second = link.channel->Request("photo raw", kLong);
  ASSERT_TRUE(second.ok()) << second.status().ToString();
  EXPECT_EQ(*second->Field("photo"), "2");
  EXPECT_EQ(*link.channel->Payload(4, kLong), "BBBB");
  EXPECT_EQ(link.channel->late_replies(), 0);
  EXPECT_EQ(link.Received(), "photo raw");
}

TEST(RequestChannel, ALateDetectionsMarkerLinesAreDroppedWithIt) {
  Loopback link;
  ASSERT_FALSE(link.channel->Request("detect", kShort).ok());
  ASSERT_TRUE(link.robotd
                  .Send("ok photo=1 found=1 markers=2\nmarker photo=1 id=1\nmarker photo=1 id=3\n"
                        "ok time=1.000000000\n")
                  .ok());
  auto time = link.channel->Request("time", kLong);
  ASSERT_TRUE(time.ok()) << time.status().ToString();
  EXPECT_EQ(*time->Field("time"), "1.000000000");
}

TEST(RequestChannel, PixelsThatComeLateAreDroppedBeforeTheNextReply) {
  Loopback link;
  ASSERT_TRUE(link.robotd.Send("ok photo=1 bytes=6\nAA").ok());
  auto reply = link.channel->Request("photo raw", kLong);
  ASSERT_TRUE(reply.ok());
  EXPECT_FALSE(link.channel->Payload(6, kShort).ok());
  EXPECT_EQ(link.channel->late_bytes(), 6u);
  ASSERT_TRUE(link.robotd.Send("AAAAok angle=0.5\n").ok());
  auto pan = link.channel->Request("pan 0.5", kLong);
  ASSERT_TRUE(pan.ok()) << pan.status().ToString();
  EXPECT_EQ(*pan->Field("angle"), "0.5");
}

TEST(RequestChannel, WhileALateReplyIsMissingNoRequestIsSent) {
  Loopback link;
  ASSERT_FALSE(link.channel->Request("1 0.5", kShort).ok());
  EXPECT_EQ(link.Received(), "1 0.5");
  auto next = link.channel->Request("d", kShort);
  ASSERT_FALSE(next.ok());
  EXPECT_EQ(next.status().code(), hal::StatusCode::kTimeout);
  EXPECT_EQ(link.Received(), "(nothing)");  // "d" was not sent: the motion may still be going
  EXPECT_EQ(link.channel->late_replies(), 1);
}

TEST(RequestChannel, ALateReplyOfUnreadableLengthPutsThePortOutOfUse) {
  Loopback link;
  ASSERT_FALSE(link.channel->Request("photo raw", kShort).ok());
  ASSERT_TRUE(link.robotd.Send("ok photo=1 bytes=lots\nXXXXok time=1.000000000\n").ok());
  for (int i = 0; i < 2; ++i) {
    auto time = link.channel->Request("time", kLong);
    ASSERT_FALSE(time.ok());
    EXPECT_EQ(time.status().code(), hal::StatusCode::kDeviceError);
    EXPECT_NE(time.status().ToString().find("bytes=lots"), std::string::npos)
        << time.status().ToString();
  }
}

}  // namespace
}  // namespace otslam::remote
