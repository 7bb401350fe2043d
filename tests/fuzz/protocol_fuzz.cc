// The robot servers' line protocol (hal/remote, docs/robot-protocol.md) from both ends:
//   server  each input line goes to a RobotSession on the real Pi backend over its fake GPIO
//           (the first byte says which lines go to the vision port): every line gets one reply
//           that is "ok ..." or "error ...", and the motors are stopped after every line except
//           an accepted raw duty (held by design until the next command);
//   client  each line is parsed as a reply the remote backend could receive, and every number
//           the protocol's parsers accept reads back the same after formatting.
#include "core/markers/marker_model.h"
#include "hal/pi/testing/fake_pi.h"
#include "hal/remote/protocol.h"
#include "hal/remote/robot_session.h"
#include "tests/fuzz/fuzz_support.h"

namespace {

using namespace otslam;

constexpr size_t kMaxLines = 64;

// What the robot's camera sees: marker 1 on a white wall, small so that `detect` is quick.
cv::Mat Scene() {
  cv::Mat scene(120, 160, CV_8UC1, cv::Scalar(230));
  markers::RenderMarkerBitmap(1, 40, 10).copyTo(scene(cv::Rect(50, 30, 60, 60)));
  return scene;
}

void CheckNumbersReadBack(std::string_view word) {
  if (const auto seconds = remote::ParseSeconds(word)) {
    FUZZ_CHECK(remote::ParseSeconds(remote::FormatSeconds(*seconds)) == seconds);
  }
  if (const auto real = remote::ParseReal(word)) {
    FUZZ_CHECK(remote::ParseReal(remote::FormatReal(*real)) == real);
  }
  if (const auto integer = remote::ParseInteger(word)) {
    FUZZ_CHECK(remote::ParseInteger(std::to_string(*integer)) == integer);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size == 0) return 0;
  const uint8_t vision_lines = data[0];
  const std::string text = fuzzing::AsText(data + 1, size - 1);

  static const cv::Mat scene = Scene();
  pi::testing::FakePi pi(pi::testing::FullSpeedConfig(), false,
                         std::make_unique<pi::testing::FakeClock>(), scene);
  remote::RobotSession session(
      *pi.robot, remote::MarkerDetector(camera::ThesisCamera(), markers::DefaultDetectorOptions()));
  size_t begin = 0;
  for (size_t n = 0; n < kMaxLines && begin <= text.size(); ++n) {
    size_t end = text.find('\n', begin);
    if (end == std::string::npos) end = text.size();
    const std::string_view line = std::string_view(text).substr(begin, end - begin);
    begin = end + 1;

    // Client side: whatever a server might send.
    const remote::Reply parsed = remote::ParseReply(line);
    for (const auto& [key, value] : parsed.fields) CheckNumbersReadBack(value);
    for (std::string_view word : remote::SplitWords(line)) CheckNumbersReadBack(word);

    // Server side.
    if (line.size() > remote::kMaxLineBytes) continue;  // the server skips these unread
    const auto channel =
        (vision_lines >> (n % 8)) & 1 ? remote::Channel::kVision : remote::Channel::kControl;
    bool quit = false;
    pi.gpio->ClearWrites();
    const std::string reply = session.Handle(channel, line, &quit);
    FUZZ_CHECK(reply.rfind("ok", 0) == 0 || reply.rfind("error ", 0) == 0);
    const size_t newline = reply.find('\n');
    FUZZ_CHECK(newline != std::string::npos);
    FUZZ_CHECK(remote::ParseReply(std::string_view(reply).substr(0, newline)).status.ok() ==
               (reply.rfind("ok", 0) == 0));
    const std::vector<uint8_t> latched = pi.Latched();
    const auto words = remote::SplitWords(line);
    const bool duty = !words.empty() && words[0] == "duty" && reply.rfind("ok", 0) == 0;
    if (duty) {
      FUZZ_CHECK(session.Handle(remote::Channel::kControl, "5", &quit).rfind("ok", 0) == 0);
    } else if (!latched.empty()) {
      FUZZ_CHECK(latched.back() == 0x00);  // every motion ends stopped
    }
    if (quit) break;
  }
  return 0;
}
