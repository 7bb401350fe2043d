// Bad input files are the user's mistake, not the program's: they raise InputError, which the
// CLI turns into exit code 2 and one line naming the file, the line, the field and what was
// expected. Nothing else in otslam throws for bad input.
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>

namespace otslam::io {

class InputError : public std::runtime_error {
 public:
  // line 0: the file as a whole (it could not be read or parsed at all).
  InputError(std::filesystem::path file, int line, std::string field, std::string problem);

  const std::filesystem::path& file() const { return file_; }
  int line() const { return line_; }
  const std::string& field() const { return field_; }

 private:
  std::filesystem::path file_;
  int line_;
  std::string field_;
};

}  // namespace otslam::io
