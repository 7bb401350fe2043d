#include "hal/registry.h"

#include <cassert>

namespace otslam::hal {

void BackendRegistry::Register(const std::string& name, std::string description,
                               BackendFactory factory) {
  [[maybe_unused]] bool inserted =
      entries_.emplace(name, Entry{std::move(description), std::move(factory)}).second;
  assert(inserted && "backend registered twice");
}

Result<std::unique_ptr<Robot>> BackendRegistry::Open(const std::string& name,
                                                     const BackendOptions& options) const {
  auto it = entries_.find(name);
  if (it == entries_.end()) {
    std::string known;
    for (const auto& [n, entry] : entries_) known += (known.empty() ? "" : ", ") + n;
    return Status(StatusCode::kUnavailable, "no backend named '" + name + "' (this build has: " +
                                                (known.empty() ? "none" : known) + ")");
  }
  return it->second.factory(options);
}

std::vector<std::string> BackendRegistry::Names() const {
  std::vector<std::string> names;
  for (const auto& [name, entry] : entries_) names.push_back(name);
  return names;
}

const std::string& BackendRegistry::Description(const std::string& name) const {
  return entries_.at(name).description;
}

}  // namespace otslam::hal
