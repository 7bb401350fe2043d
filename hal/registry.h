// Backends by name. The program registers the backends it was built with (sim, pi, remote) and
// opens the one the user names; the core only ever sees the resulting hal::Robot.
#pragma once

#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "hal/robot.h"

namespace otslam::hal {

struct BackendOptions {
  std::filesystem::path config;  // the backend's config file (sim: a scenario; pi: pins)
  std::map<std::string, std::string> settings;  // backend-specific overrides ("seed", "host")
};

using BackendFactory = std::function<Result<std::unique_ptr<Robot>>(const BackendOptions&)>;

class BackendRegistry {
 public:
  // Registering a name twice is a programmer error.
  void Register(const std::string& name, std::string description, BackendFactory factory);
  // kUnavailable naming the known backends when `name` is not registered.
  Result<std::unique_ptr<Robot>> Open(const std::string& name, const BackendOptions& options) const;
  std::vector<std::string> Names() const;
  const std::string& Description(const std::string& name) const;

 private:
  struct Entry {
    std::string description;
    BackendFactory factory;
  };
  std::map<std::string, Entry> entries_;
};

}  // namespace otslam::hal
