#include "core/io/atomic_file.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>
#include <sstream>
#include <string>

namespace otslam::io {
namespace {

std::string Read(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(WriteFileAtomically, ReplacesContentsAndLeavesNoTemporary) {
  // Its own folder: other checkouts on the machine may run this test at once.
  const auto dir =
      std::filesystem::temp_directory_path() / ("otslam_atomic_test_" + std::to_string(getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  WriteFileAtomically(dir / "map.json", "first");
  WriteFileAtomically(dir / "map.json", "second");
  EXPECT_EQ(Read(dir / "map.json"), "second");
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir), {}), 1);
  // Without the fsync (a simulated run's saves) the file is replaced just the same.
  WriteFileAtomically(dir / "map.json", "third", Durability::kProcessCrash);
  EXPECT_EQ(Read(dir / "map.json"), "third");
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir), {}), 1);
  std::filesystem::remove_all(dir);
}

TEST(WriteFileAtomically, UnwritableDirectoryThrowsWithPath) {
  try {
    WriteFileAtomically("/nonexistent-dir/map.json", "x");
    FAIL() << "expected an error";
  } catch (const std::system_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent-dir/map.json"), std::string::npos);
  }
}

}  // namespace
}  // namespace otslam::io
