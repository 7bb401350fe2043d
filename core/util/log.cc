#include "core/util/log.h"

#include <atomic>
#include <cstdio>

namespace otslam::log {
namespace {

std::atomic<Level> g_level{Level::kWarning};

const char* Prefix(Level level) {
  switch (level) {
    case Level::kError:
      return "error: ";
    case Level::kWarning:
      return "warning: ";
    case Level::kInfo:
      return "";
    case Level::kDebug:
      return "debug: ";
  }
  return "";
}

}  // namespace

void SetLevel(Level level) { g_level = level; }
Level GetLevel() { return g_level; }

void Write(Level level, const std::string& message) {
  std::fprintf(stderr, "%s%s\n", Prefix(level), message.c_str());
}

}  // namespace otslam::log
