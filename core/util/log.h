// Leveled logging to stderr, set once by the CLI (-v, -q). Kept tiny on purpose: the core logs
// through these macros and never writes to stdout, which belongs to the program's output.
#pragma once

#include <sstream>
#include <string>

namespace otslam::log {

enum class Level { kError = 0, kWarning = 1, kInfo = 2, kDebug = 3 };

void SetLevel(Level level);
Level GetLevel();
inline bool Enabled(Level level) { return static_cast<int>(level) <= static_cast<int>(GetLevel()); }
void Write(Level level, const std::string& message);

}  // namespace otslam::log

#define OTSLAM_LOG(level, expr)                                                    \
  do {                                                                             \
    if (::otslam::log::Enabled(::otslam::log::Level::level)) {                     \
      std::ostringstream otslam_log_stream_;                                       \
      otslam_log_stream_ << expr;                                                  \
      ::otslam::log::Write(::otslam::log::Level::level, otslam_log_stream_.str()); \
    }                                                                              \
  } while (false)

#define LOG_ERROR(expr) OTSLAM_LOG(kError, expr)
#define LOG_WARNING(expr) OTSLAM_LOG(kWarning, expr)
#define LOG_INFO(expr) OTSLAM_LOG(kInfo, expr)
#define LOG_DEBUG(expr) OTSLAM_LOG(kDebug, expr)
