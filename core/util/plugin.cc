#include "core/util/plugin.h"

#include <dlfcn.h>

#include <filesystem>
#include <map>
#include <mutex>
#include <stdexcept>
#include <vector>

namespace otslam::util {
namespace {

std::vector<std::filesystem::path> PluginDirectories() {
  std::vector<std::filesystem::path> directories;
  std::error_code error;
  const std::filesystem::path program = std::filesystem::read_symlink("/proc/self/exe", error);
  if (!error) directories.push_back(program.parent_path() / ".." / "lib" / "otslam");
#ifdef OTSLAM_PLUGIN_BUILD_DIR
  directories.push_back(OTSLAM_PLUGIN_BUILD_DIR);
#endif
  return directories;
}

const void* Load(const std::string& name) {
  const std::string file = "libotslam_" + name + ".so";
  const std::string entry = "otslam_" + name + "_api";
  std::string tried;
  for (const std::filesystem::path& directory : PluginDirectories()) {
    const std::filesystem::path path = directory / file;
    void* module = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!module) {
      tried += (tried.empty() ? "" : "; ") + std::string(dlerror());
      continue;
    }
    using Api = const void* (*)();
    const auto api = reinterpret_cast<Api>(dlsym(module, entry.c_str()));
    if (!api) throw std::runtime_error(path.string() + " has no " + entry);
    return api();  // the module stays loaded for the process
  }
  throw std::runtime_error("cannot load otslam's module " + file + " (" + tried + ")");
}

}  // namespace

const void* PluginApi(const std::string& name) {
  static std::mutex mutex;
  static std::map<std::string, const void*> loaded;
  const std::lock_guard<std::mutex> lock(mutex);
  const void*& api = loaded[name];
  if (!api) api = Load(name);
  return api;
}

}  // namespace otslam::util
