// What the fuzzers found (tools/fuzz.sh, docs/reliability.md), kept as plain tests: each feeds
// the input that crashed a parser, as the fuzzer saved it in tests/data/fuzz/<target>/finding-*,
// to the same parser, which must now reject it with an io::InputError saying what is wrong.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/camera/camera_model.h"
#include "core/io/input_error.h"
#include "core/map/map_file.h"

namespace otslam {
namespace {

using ::testing::HasSubstr;

const std::filesystem::path kFindings =
    std::filesystem::path(OTSLAM_SOURCE_DIR) / "tests/data/fuzz";

std::string Read(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  EXPECT_TRUE(in) << file;
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

template <typename Parse>
std::string ErrorOf(Parse parse) {
  try {
    parse();
  } catch (const io::InputError& e) {
    return e.what();
  }
  return "no error";
}

// "1e3080": nlohmann's out_of_range for a number beyond a double escaped the map reader, which
// caught only parse errors, and ended the program.
TEST(FuzzFindings, MapNumberTooLargeForADouble) {
  const std::string text = Read(kFindings / "map/finding-number-overflow.json");
  EXPECT_THAT(ErrorOf([&] { map::MapFromJson(text, "map.json"); }),
              HasSubstr("map.json: not a valid map: [json.exception.out_of_range.406] number "
                        "overflow parsing '1e3080'"));
}

// Calibration files were read with OpenCV's cv::FileStorage until it hung on one; they are now
// read with yaml-cpp (core/camera/camera_model.cc). The three inputs that broke OpenCV's reader:

// The top level was a string to OpenCV, which asserted (isMap) inside FileStorage::operator[];
// its exception ended the program. yaml-cpp reads a map with one odd key.
TEST(FuzzFindings, CameraFileWhoseTopLevelIsNotAMap) {
  const auto file = kFindings / "camera_file/finding-top-level-not-a-map.yaml";
  EXPECT_THAT(ErrorOf([&] { camera::LoadCameraModel(file); }),
              HasSubstr("finding-top-level-not-a-map.yaml:2: field 'image_width': missing"));
}

// A broken flow map: OpenCV's YAML reader threw std::length_error (not a cv::Exception),
// which nothing caught.
TEST(FuzzFindings, CameraFileThatOpenCvsReaderCannotSize) {
  const auto file = kFindings / "camera_file/finding-length-error.yaml";
  EXPECT_THAT(ErrorOf([&] { camera::LoadCameraModel(file); }),
              HasSubstr("finding-length-error.yaml:2: not valid YAML: end of map flow not found"));
}

// 32 bytes on which OpenCV 4.6's cv::FileStorage::open never returns (ctest's TIMEOUT for this
// suite fails the test if it hangs again). "---th: 320" starts the top-level map in column 3;
// the less indented next line "ima-" ends it, and OpenCV's parser then skips three characters
// it takes for a "..." or "---" document marker. The fourth, '-', is neither a new document
// ("---") nor anything its directive loop consumes or rejects after the first document, so the
// loop spins on it (persistence_yml.cpp, YAMLParser::parse). "%YAML:1.0\n---\na: 1\n...\n-x"
// hangs it the same way.
TEST(FuzzFindings, CameraFileOnWhichOpenCvsReaderNeverReturns) {
  const auto file = kFindings / "camera_file/finding-hang.yaml";
  EXPECT_THAT(ErrorOf([&] { camera::LoadCameraModel(file); }),
              HasSubstr("finding-hang.yaml:2: field 'image_width': missing"));
}

}  // namespace
}  // namespace otslam
