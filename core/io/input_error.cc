#include "core/io/input_error.h"

namespace otslam::io {
namespace {

std::string Describe(const std::filesystem::path& file, int line, const std::string& field,
                     const std::string& problem) {
  std::string text = file.string();
  if (line > 0) text += ":" + std::to_string(line);
  text += ": ";
  if (!field.empty()) text += "field '" + field + "': ";
  return text + problem;
}

}  // namespace

InputError::InputError(std::filesystem::path file, int line, std::string field, std::string problem)
    : std::runtime_error(Describe(file, line, field, problem)),
      file_(std::move(file)),
      line_(line),
      field_(std::move(field)) {}

}  // namespace otslam::io
