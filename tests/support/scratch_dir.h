// One folder for the files a test program writes: named by the process, so that two runs at once
// do not share it, and removed when the program exits, so that runs do not pile up in /tmp.
#pragma once

#include <unistd.h>

#include <filesystem>
#include <string>
#include <system_error>

namespace otslam::testing {

// `prefix`_PID in the system's temporary folder, created; the first call's prefix names it.
inline const std::filesystem::path& ProcessScratchDir(const std::string& prefix) {
  struct RemovedAtExit {
    std::filesystem::path path;
    ~RemovedAtExit() {
      std::error_code ignored;
      std::filesystem::remove_all(path, ignored);
    }
  };
  static const RemovedAtExit dir{std::filesystem::temp_directory_path() /
                                 (prefix + "_" + std::to_string(getpid()))};
  std::filesystem::create_directories(dir.path);
  return dir.path;
}

}  // namespace otslam::testing
