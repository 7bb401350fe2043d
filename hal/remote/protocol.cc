#include "hal/remote/protocol.h"

#include <charconv>
#include <cmath>
#include <cstdio>

namespace otslam::remote {

std::string FormatSeconds(hal::Duration d) {
  const long long ns = d.count();
  const unsigned long long magnitude =
      ns < 0 ? 0ull - static_cast<unsigned long long>(ns) : static_cast<unsigned long long>(ns);
  char text[40];
  std::snprintf(text, sizeof text, "%s%llu.%09llu", ns < 0 ? "-" : "", magnitude / 1000000000ull,
                magnitude % 1000000000ull);
  return text;
}

std::optional<hal::Duration> ParseSeconds(std::string_view text, hal::Duration max) {
  const size_t dot = text.find('.');
  const std::string_view whole = text.substr(0, dot);
  const std::string_view fraction =
      dot == std::string_view::npos ? std::string_view() : text.substr(dot + 1);
  auto digits = [](std::string_view s) {
    for (char c : s) {
      if (c < '0' || c > '9') return false;
    }
    return true;
  };
  if (whole.empty() || whole.size() > 9 || !digits(whole)) return std::nullopt;
  if (dot != std::string_view::npos && (fraction.empty() || fraction.size() > 9))
    return std::nullopt;
  if (!digits(fraction)) return std::nullopt;
  long long ns = 0;
  for (char c : whole) ns = ns * 10 + (c - '0');
  for (size_t i = 0; i < 9; ++i) ns = ns * 10 + (i < fraction.size() ? fraction[i] - '0' : 0);
  const hal::Duration d(ns);
  if (d > max) return std::nullopt;
  return d;
}

std::string FormatReal(double value) {
  char text[64];
  const auto result = std::to_chars(text, text + sizeof text, value);
  return std::string(text, result.ptr);
}

std::optional<double> ParseReal(std::string_view text) {
  double value = 0.0;
  const auto result = std::from_chars(text.data(), text.data() + text.size(), value);
  if (result.ec != std::errc() || result.ptr != text.data() + text.size() ||
      !std::isfinite(value)) {
    return std::nullopt;
  }
  return value;
}

std::optional<long long> ParseInteger(std::string_view text) {
  long long value = 0;
  const auto result = std::from_chars(text.data(), text.data() + text.size(), value);
  if (result.ec != std::errc() || result.ptr != text.data() + text.size()) return std::nullopt;
  return value;
}

namespace {

struct CodeToken {
  hal::StatusCode code;
  const char* token;
};
constexpr CodeToken kTokens[] = {
    {hal::StatusCode::kInvalidArgument, "invalid-argument"},
    {hal::StatusCode::kDeviceError, "device-error"},
    {hal::StatusCode::kTimeout, "timeout"},
    {hal::StatusCode::kUnavailable, "unavailable"},
    {hal::StatusCode::kStopped, "stopped"},
};

}  // namespace

std::string StatusToken(hal::StatusCode code) {
  for (const CodeToken& t : kTokens) {
    if (t.code == code) return t.token;
  }
  return "ok";
}

std::optional<hal::StatusCode> StatusFromToken(std::string_view token) {
  for (const CodeToken& t : kTokens) {
    if (token == t.token) return t.code;
  }
  if (token == "bad-request" || token == "busy") return hal::StatusCode::kInvalidArgument;
  return std::nullopt;
}

std::vector<std::string_view> SplitWords(std::string_view line) {
  std::vector<std::string_view> words;
  size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
    const size_t start = i;
    while (i < line.size() && line[i] != ' ' && line[i] != '\t') ++i;
    if (i > start) words.push_back(line.substr(start, i - start));
  }
  return words;
}

std::string OkLine(const std::vector<std::pair<std::string, std::string>>& fields) {
  std::string line = "ok";
  for (const auto& [key, value] : fields) line += " " + key + "=" + value;
  return line + "\n";
}

std::string ErrorLine(const hal::Status& status) {
  std::string message = status.message();
  for (char& c : message) {
    if (c == '\n' || c == '\r') c = ' ';
  }
  return "error " + StatusToken(status.code()) + " " + message + "\n";
}

std::string BadRequestLine(const std::string& message) {
  return "error bad-request " + message + "\n";
}

hal::Result<std::string> Reply::Field(const std::string& key) const {
  auto it = fields.find(key);
  if (it == fields.end()) {
    return hal::Status(hal::StatusCode::kDeviceError, "robot reply without '" + key + "'");
  }
  return it->second;
}

Reply ParseReply(std::string_view line) {
  while (!line.empty() && (line.back() == '\n' || line.back() == '\r')) line.remove_suffix(1);
  Reply reply;
  const std::vector<std::string_view> words = SplitWords(line);
  if (!words.empty() && words[0] == "ok") {
    for (size_t i = 1; i < words.size(); ++i) {
      const size_t eq = words[i].find('=');
      if (eq == std::string_view::npos) continue;
      reply.fields[std::string(words[i].substr(0, eq))] = std::string(words[i].substr(eq + 1));
    }
    return reply;
  }
  if (words.size() >= 2 && words[0] == "error") {
    const size_t start = line.find(words[1]) + words[1].size();
    std::string message(line.substr(std::min(start + 1, line.size())));
    const std::string token(words[1]);
    const hal::StatusCode code = StatusFromToken(token).value_or(hal::StatusCode::kDeviceError);
    // "busy" and "bad-request" have no status code of their own: keep the word.
    reply.status =
        hal::Status(code, "robot: " + (StatusToken(code) == token ? "" : token + ": ") + message);
    return reply;
  }
  reply.status =
      hal::Status(hal::StatusCode::kUnavailable,
                  "not a robot protocol reply: '" + std::string(line.substr(0, 80)) + "'");
  return reply;
}

}  // namespace otslam::remote
