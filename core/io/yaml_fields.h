// Reading YAML input with errors a person can act on. A YamlField is a yaml-cpp node that
// remembers its file and its path ("markers[3].size"), so every accessor that rejects a value
// throws io::InputError naming the file, the line and the field, and saying what was expected.
// World, scenario, robot model and config loaders all read through this.
#pragma once

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/io/input_error.h"

namespace otslam::io {

class YamlField {
 public:
  // Parses the whole file; a missing file or a syntax error is an InputError.
  static YamlField LoadFile(const std::filesystem::path& file);
  // For YAML held in memory (tests, embedded defaults); `origin` names it in errors.
  static YamlField LoadString(const std::string& text, const std::filesystem::path& origin);

  const std::string& path() const { return path_; }
  int line() const;  // 1-based; 0 when unknown
  bool IsMap() const { return node_.IsMap(); }
  bool IsSequence() const { return node_.IsSequence(); }

  // Map access.
  bool Has(const std::string& key) const;
  YamlField Required(const std::string& key) const;
  std::optional<YamlField> Optional(const std::string& key) const;
  // Rejects keys other than `allowed` (catches typos such as "sise: 0.1").
  void ExpectOnlyKeys(const std::vector<std::string>& allowed) const;
  std::vector<std::string> Keys() const;

  // Sequence access.
  std::vector<YamlField> Elements() const;
  // A sequence of exactly `n` finite numbers ("[0.5, 0.3, 1.57]").
  std::vector<double> Numbers(size_t n) const;

  // Scalars. Numbers are checked to be finite.
  double Number() const;
  double Number(double min, double max) const;  // inclusive range
  double PositiveNumber() const;
  double NonNegativeNumber() const;
  int Integer() const;
  int Integer(int min, int max) const;
  bool Bool() const;
  std::string String() const;
  // One of `choices`; the error lists them.
  std::string Choice(const std::vector<std::string>& choices) const;
  // A path relative to the file it appears in.
  std::filesystem::path Path() const;

  // Convenience: Required(key).Number() etc. with a default when the key is absent.
  double NumberOr(const std::string& key, double fallback) const;
  double PositiveNumberOr(const std::string& key, double fallback) const;
  double NonNegativeNumberOr(const std::string& key, double fallback) const;
  int IntegerOr(const std::string& key, int fallback) const;
  bool BoolOr(const std::string& key, bool fallback) const;
  std::string StringOr(const std::string& key, const std::string& fallback) const;

  [[noreturn]] void Fail(const std::string& problem) const;
  const std::filesystem::path& file() const { return file_; }
  const YAML::Node& node() const { return node_; }

 private:
  YamlField(YAML::Node node, std::filesystem::path file, std::string path, int parent_line);
  YamlField Child(const YAML::Node& node, std::string path) const;
  std::string KeyName(const YAML::Node& key) const;  // InputError for a non-scalar key
  std::string Scalar(const char* expected) const;

  YAML::Node node_;
  std::filesystem::path file_;
  std::string path_;
  int parent_line_;  // for errors about a missing key
};

}  // namespace otslam::io
