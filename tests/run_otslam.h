// Runs the otslam program built by this tree (OTSLAM_BINARY, set by tests/CMakeLists.txt) the
// way a user's shell would, for the suites that test the command line end to end.
#pragma once

#include <stdlib.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <string>

namespace otslam::cli_testing {

struct Outcome {
  int exit_code;
  std::string output;  // stdout and stderr together
};

inline Outcome RunOtslam(const std::string& args) {
  const std::string command = std::string(OTSLAM_BINARY) + " " + args + " 2>&1";
  FILE* pipe = popen(command.c_str(), "r");
  std::string output;
  std::array<char, 4096> buffer;
  while (size_t n = fread(buffer.data(), 1, buffer.size(), pipe)) output.append(buffer.data(), n);
  const int status = pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, output};
}

// A new, empty folder `<temp>/<prefix>XXXXXX` of this process alone (mkdtemp), so that
// concurrent runs of the same test (two ctest runs, two worktrees) never share files.
inline std::filesystem::path MakeUniqueTempDir(const std::string& prefix) {
  std::string pattern = (std::filesystem::temp_directory_path() / (prefix + "XXXXXX")).string();
  if (!mkdtemp(pattern.data())) throw std::runtime_error("mkdtemp failed for " + pattern);
  return pattern;
}

}  // namespace otslam::cli_testing
