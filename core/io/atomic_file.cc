#include "core/io/atomic_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <system_error>

namespace otslam::io {
namespace {

[[noreturn]] void Throw(const std::string& what, const std::filesystem::path& file) {
  throw std::system_error(errno, std::generic_category(), what + " " + file.string());
}

}  // namespace

void WriteFileAtomically(const std::filesystem::path& file, std::string_view contents,
                         Durability durability) {
  const std::filesystem::path temp = file.string() + ".tmp." + std::to_string(::getpid());
  const int fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) Throw("cannot create", temp);
  size_t written = 0;
  while (written < contents.size()) {
    const ssize_t n = ::write(fd, contents.data() + written, contents.size() - written);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      ::close(fd);
      ::unlink(temp.c_str());
      Throw("cannot write", temp);
    }
    written += static_cast<size_t>(n);
  }
  if ((durability == Durability::kPowerCut && ::fsync(fd) != 0) || ::close(fd) != 0) {
    ::unlink(temp.c_str());
    Throw("cannot flush", temp);
  }
  if (::rename(temp.c_str(), file.c_str()) != 0) {
    ::unlink(temp.c_str());
    Throw("cannot rename onto", file);
  }
}

}  // namespace otslam::io
