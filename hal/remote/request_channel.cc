#include "hal/remote/request_channel.h"

namespace otslam::remote {
namespace {

// The count a late reply's field announces, or an error.
hal::Result<long long> Count(const Reply& reply, const std::string& key, long long max) {
  auto text = reply.Field(key);
  if (!text.ok()) return 0ll;
  const auto n = ParseInteger(*text);
  if (!n || *n < 0 || *n > max) {
    return hal::Status(hal::StatusCode::kDeviceError, "robot reply: " + key + "=" + *text);
  }
  return *n;
}

}  // namespace

hal::Result<std::string> RequestChannel::Greeting(hal::Duration timeout) {
  return connection_.ReadLine(timeout, kMaxReplyLine);
}

hal::Result<Reply> RequestChannel::Request(const std::string& line, hal::Duration timeout) {
  if (hal::Status s = DropLateReplies(timeout); !s.ok()) return s;
  if (hal::Status s = connection_.Send(line + "\n"); !s.ok()) return s;
  auto text = connection_.ReadLine(timeout, kMaxReplyLine);
  if (!text.ok()) {
    if (text.status().code() == hal::StatusCode::kTimeout) ++late_replies_;
    return text.status();
  }
  Reply reply = ParseReply(*text);
  if (!reply.status.ok()) return reply.status;
  return reply;
}

hal::Result<std::string> RequestChannel::Payload(size_t n, hal::Duration timeout) {
  auto bytes = connection_.ReadBytes(n, timeout);
  if (!bytes.ok() && bytes.status().code() == hal::StatusCode::kTimeout) late_bytes_ += n;
  return bytes;
}

hal::Status RequestChannel::DropLateReplies(hal::Duration timeout) {
  if (!out_of_step_.ok()) return out_of_step_;
  while (late_bytes_ > 0 || late_replies_ > 0) {
    if (late_bytes_ > 0) {
      auto dropped = connection_.ReadBytes(late_bytes_, timeout);
      if (!dropped.ok()) return dropped.status();
      late_bytes_ = 0;
      continue;
    }
    auto text = connection_.ReadLine(timeout, kMaxReplyLine);
    if (!text.ok()) return text.status();
    --late_replies_;
    // What follows a reply line (docs/robot-protocol.md): a photo's bytes, a detection's
    // marker lines.
    const Reply late = ParseReply(*text);
    if (!late.status.ok()) continue;
    auto bytes = Count(late, "bytes", kMaxPayloadBytes);
    auto markers = Count(late, "markers", 1 << 20);
    if (!bytes.ok() || !markers.ok()) {
      // What follows cannot be told from the next reply: nothing on this port can be trusted.
      out_of_step_ = !bytes.ok() ? bytes.status() : markers.status();
      return out_of_step_;
    }
    late_bytes_ = static_cast<size_t>(*bytes);
    late_replies_ += static_cast<int>(*markers);
  }
  return {};
}

}  // namespace otslam::remote
