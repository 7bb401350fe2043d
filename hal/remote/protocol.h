// The robot protocol: what robotd's servers and the remote backend say to each other, one text
// line at a time, so that a person can drive the robot with `nc` (docs/robot-protocol.md is
// the reference). Numbers are written so that they read back exactly (durations and times as
// seconds with nine decimals = whole nanoseconds, other reals in their shortest round-trip
// form): the remote backend then sees bit for bit what an in-process backend would, which keeps
// a simulated run deterministic across the wire.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "hal/clock.h"
#include "hal/status.h"

namespace otslam::remote {

constexpr int kProtocolVersion = 1;
constexpr int kControlPort = 2001;  // thesis §3.5: motion, range, pan
constexpr int kVisionPort = 2002;   // thesis §3.5: photos and detections
constexpr size_t kMaxLineBytes = 200;

// "1.250000000": seconds with nanosecond digits (negative durations get a '-').
std::string FormatSeconds(hal::Duration d);
// Exact inverse of FormatSeconds for non-negative values: digits, optionally '.' and up to nine
// more (no exponent, no sign). Empty when the text is not such a number or exceeds `max`.
std::optional<hal::Duration> ParseSeconds(std::string_view text,
                                          hal::Duration max = std::chrono::hours(24 * 365));
// Shortest text that reads back as the same double (std::to_chars).
std::string FormatReal(double value);
// A finite decimal real; the whole text must be the number.
std::optional<double> ParseReal(std::string_view text);
std::optional<long long> ParseInteger(std::string_view text);

// The error token of each status code ("invalid-argument") and back.
std::string StatusToken(hal::StatusCode code);
std::optional<hal::StatusCode> StatusFromToken(std::string_view token);

// Words separated by single or repeated spaces (tabs count as spaces).
std::vector<std::string_view> SplitWords(std::string_view line);

// "ok key=value ..." or "error <code> <message>".
std::string OkLine(const std::vector<std::pair<std::string, std::string>>& fields = {});
std::string ErrorLine(const hal::Status& status);
// For errors of the request itself (not of the robot): "error bad-request <message>".
std::string BadRequestLine(const std::string& message);

struct Reply {
  hal::Status status;                         // ok, or the error the line carried
  std::map<std::string, std::string> fields;  // of an ok line
  // The field `key` or an error naming the missing field.
  hal::Result<std::string> Field(const std::string& key) const;
};
// kUnavailable for a line that is neither "ok ..." nor "error ..."; a trailing newline is
// ignored.
Reply ParseReply(std::string_view line);

}  // namespace otslam::remote
