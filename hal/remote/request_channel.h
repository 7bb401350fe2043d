// One of robotd's ports as the remote backend uses it: every request gets its own reply. robotd
// answers each line in order, but a request that gave up waiting (its timeout passed) leaves its
// reply still to come. Taken for the next request's, that late reply puts every later one a step
// behind: under heavy load a first photo that took over the timeout was retaken, the retake read
// the late photo, and the photo after the pan read the retake's, taken before the pan. So a late
// reply is owed, and owed replies, with the photo bytes or marker lines that follow them, are read
// and dropped before the next request goes out.
#pragma once

#include <string>

#include "hal/remote/protocol.h"
#include "hal/remote/socket.h"

namespace otslam::remote {

constexpr size_t kMaxReplyLine = 16384;  // detection lines are long
constexpr int kMaxImageSide = 8192;
constexpr long long kMaxPayloadBytes = 3ll * kMaxImageSide * kMaxImageSide;  // bgr

class RequestChannel {
 public:
  explicit RequestChannel(Connection connection) : connection_(std::move(connection)) {}

  // The line the port greets with, before any request.
  hal::Result<std::string> Greeting(hal::Duration timeout);
  // Sends `line` and reads its reply line within `timeout`. Late replies to earlier requests are
  // read and dropped first, each within `timeout`; if one does not come, `line` is not sent and
  // the result is kTimeout.
  hal::Result<Reply> Request(const std::string& line, hal::Duration timeout);
  // The `n` bytes that follow the last reply (a photo's pixels). Those that do not come within
  // `timeout` are owed and dropped before the next request.
  hal::Result<std::string> Payload(size_t n, hal::Duration timeout);

  // Replies (and bytes after a reply already read) that have not arrived yet.
  int late_replies() const { return late_replies_; }
  size_t late_bytes() const { return late_bytes_; }

 private:
  hal::Status DropLateReplies(hal::Duration timeout);

  Connection connection_;
  int late_replies_ = 0;
  size_t late_bytes_ = 0;
  hal::Status out_of_step_;  // a late reply whose length could not be read
};

}  // namespace otslam::remote
