#include "core/io/image_file.h"

#include "core/io/image_codecs_api.h"
#include "core/util/plugin.h"

namespace otslam::io {
namespace {

const ImageCodecsApi& Codecs() {
  return *static_cast<const ImageCodecsApi*>(util::PluginApi("image_codecs"));
}

}  // namespace

cv::Mat ReadImage(const std::filesystem::path& file, int imread_flags) {
  return Codecs().read(file.string(), imread_flags);
}

bool WriteImage(const std::filesystem::path& file, const cv::Mat& image) {
  return Codecs().write(file.string(), image);
}

}  // namespace otslam::io
