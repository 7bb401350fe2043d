#include "core/io/yaml_fields.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace otslam::io {
namespace {

using ::testing::HasSubstr;

std::string ErrorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

const char* kWorld = R"(name: arena
size: [2.0, 1.2]
markers:
  - id: 1
    side: 0.1
  - id: 7
    side: -0.1
)";

TEST(YamlField, ReadsValidFields) {
  auto root = YamlField::LoadString(kWorld, "w.yaml");
  EXPECT_EQ(root.Required("name").String(), "arena");
  EXPECT_EQ(root.Required("size").Numbers(2), (std::vector<double>{2.0, 1.2}));
  auto markers = root.Required("markers").Elements();
  ASSERT_EQ(markers.size(), 2u);
  EXPECT_EQ(markers[0].Required("id").Integer(1, 4), 1);
  EXPECT_DOUBLE_EQ(markers[0].Required("side").PositiveNumber(), 0.1);
  EXPECT_DOUBLE_EQ(root.NumberOr("height", 0.3), 0.3);
}

TEST(YamlField, ErrorsNameFileLineFieldAndExpectation) {
  auto root = YamlField::LoadString(kWorld, "w.yaml");
  auto markers = root.Required("markers").Elements();
  EXPECT_EQ(ErrorOf([&] { markers[1].Required("id").Integer(1, 4); }),
            "w.yaml:6: field 'markers[1].id': expected an integer from 1 to 4, got 7");
  EXPECT_EQ(ErrorOf([&] { markers[1].Required("side").PositiveNumber(); }),
            "w.yaml:7: field 'markers[1].side': expected a positive number, got -0.1");
  EXPECT_THAT(ErrorOf([&] { root.Required("walls"); }),
              HasSubstr("field 'walls': missing (it is required)"));
  EXPECT_THAT(ErrorOf([&] { root.Required("name").Number(); }),
              HasSubstr("w.yaml:1: field 'name': expected a number, got 'arena'"));
  EXPECT_THAT(ErrorOf([&] { root.Required("size").Numbers(3); }),
              HasSubstr("expected a list of 3 numbers"));
}

TEST(YamlField, RejectsNaNAndUnknownKeys) {
  auto root = YamlField::LoadString("a: .nan\nsise: 3\nb: nan\nc: -.inf\n", "c.yaml");
  for (const char* key : {"a", "b", "c"}) {
    EXPECT_THAT(ErrorOf([&] { root.Required(key).Number(); }),
                HasSubstr("expected a finite number"));
  }
  EXPECT_EQ(ErrorOf([&] {
              root.ExpectOnlyKeys({"a", "b", "c", "size"});
            }),
            "c.yaml:2: field 'sise': unknown key (expected one of: a, b, c, size)");
}

// A list or a map as a key threw yaml-cpp's own exception past every loader, and the program
// died instead of exiting 2.
TEST(YamlField, KeysThatAreNotNamesAreInputErrors) {
  auto root = YamlField::LoadString("a: 1\n? [x, y]\n: 2\n", "k.yaml");
  EXPECT_EQ(ErrorOf([&] { root.ExpectOnlyKeys({"a"}); }),
            "k.yaml:2: expected a plain name as a key, got a list or a map");
  EXPECT_EQ(ErrorOf([&] { root.Keys(); }),
            "k.yaml:2: expected a plain name as a key, got a list or a map");
  auto inner = YamlField::LoadString("walls:\n  : 3\n", "e.yaml").Required("walls");
  EXPECT_THAT(ErrorOf([&] { inner.ExpectOnlyKeys({"outline"}); }),
              HasSubstr("e.yaml:2: field 'walls': a value without a key"));
}

TEST(YamlField, SyntaxErrorsAndMissingFiles) {
  EXPECT_THAT(ErrorOf([] { YamlField::LoadString("a: [1, 2\n", "bad.yaml"); }),
              HasSubstr("bad.yaml:2: not valid YAML"));
  EXPECT_THAT(ErrorOf([] { YamlField::LoadString("", "empty.yaml"); }),
              HasSubstr("empty.yaml: the file is empty"));
  EXPECT_THAT(ErrorOf([] { YamlField::LoadFile("/nonexistent/x.yaml"); }),
              HasSubstr("/nonexistent/x.yaml: cannot open the file"));
}

TEST(YamlField, PathsAreRelativeToTheirFile) {
  auto root = YamlField::LoadString("world: ../worlds/a.yaml\n", "scenarios/s.yaml");
  EXPECT_EQ(root.Required("world").Path(), "worlds/a.yaml");
}

}  // namespace
}  // namespace otslam::io
