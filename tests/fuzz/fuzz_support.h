// What every fuzz target shares: the input as text, and a scratch file for the parsers that
// read a path (the scenario, the sim config, OpenCV's FileStorage). A target calls the parser
// and catches io::InputError only: any other exception, a sanitizer report or a broken
// invariant (FUZZ_CHECK) is a finding, and libFuzzer stops with the input that caused it.
#pragma once

#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

namespace otslam::fuzzing {

inline std::string AsText(const uint8_t* data, size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

// A file of this process's own (in TMPDIR, default /tmp) rewritten for every input, so that
// relative paths inside the input resolve against an empty folder.
class ScratchFile {
 public:
  explicit ScratchFile(const std::string& name) {
    const char* tmp = std::getenv("TMPDIR");
    folder_ =
        std::filesystem::path(tmp ? tmp : "/tmp") / ("otslam-fuzz-" + std::to_string(getpid()));
    std::filesystem::create_directories(folder_);
    path_ = folder_ / name;
  }
  ~ScratchFile() {
    std::error_code ignored;
    std::filesystem::remove_all(folder_, ignored);
  }
  const std::filesystem::path& Write(const uint8_t* data, size_t size) const {
    std::ofstream(path_, std::ios::binary | std::ios::trunc)
        .write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
    return path_;
  }

 private:
  std::filesystem::path folder_, path_;
};

}  // namespace otslam::fuzzing

// An invariant of what a parser accepted; a violation aborts, which libFuzzer reports.
#define FUZZ_CHECK(condition)                                                                 \
  do {                                                                                        \
    if (!(condition)) {                                                                       \
      std::fprintf(stderr, "%s:%d: FUZZ_CHECK failed: %s\n", __FILE__, __LINE__, #condition); \
      std::abort();                                                                           \
    }                                                                                         \
  } while (false)
