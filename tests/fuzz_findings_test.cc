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

// A calibration file whose top level is a string, not a map: OpenCV asserted (isMap) inside
// FileStorage::operator[] and its exception ended the program.
TEST(FuzzFindings, CameraFileWhoseTopLevelIsNotAMap) {
  const auto file = kFindings / "camera_file/finding-top-level-not-a-map.yaml";
  EXPECT_THAT(ErrorOf([&] { camera::LoadCameraModel(file); }),
              HasSubstr("finding-top-level-not-a-map.yaml: expected a map with image_width, "
                        "image_height, camera_matrix and distortion_coefficients"));
}

// A broken flow map in a calibration file: OpenCV's YAML reader threw std::length_error
// (not a cv::Exception), which nothing caught.
TEST(FuzzFindings, CameraFileThatOpenCvsReaderCannotSize) {
  const auto file = kFindings / "camera_file/finding-length-error.yaml";
  EXPECT_THAT(ErrorOf([&] { camera::LoadCameraModel(file); }),
              HasSubstr("finding-length-error.yaml: not an OpenCV FileStorage file (OpenCV's "
                        "reader failed: basic_string::_M_create)"));
}

}  // namespace
}  // namespace otslam
