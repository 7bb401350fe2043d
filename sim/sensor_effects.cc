#include "sim/sensor_effects.h"

#include <cmath>
#include <map>
#include <mutex>
#include <numbers>
#include <opencv2/imgproc.hpp>
#include <utility>

namespace otslam::sim {
namespace {

// Box-Muller from a generator with a fixed seed, so the table does not depend on the standard
// library's normal_distribution.
std::vector<float> GaussianTable(size_t n, double sigma) {
  std::mt19937_64 table_rng(0x5eed0f7ab1e5ull);
  std::vector<float> table(n);
  for (size_t i = 0; i + 1 < n; i += 2) {
    const double u1 = (static_cast<double>(table_rng() >> 11) + 1.0) * 0x1.0p-53;
    const double u2 = static_cast<double>(table_rng() >> 11) * 0x1.0p-53;
    const double r = sigma * std::sqrt(-2.0 * std::log(u1));
    table[i] = static_cast<float>(r * std::cos(2.0 * std::numbers::pi * u2));
    table[i + 1] = static_cast<float>(r * std::sin(2.0 * std::numbers::pi * u2));
  }
  return table;
}

std::shared_ptr<const std::vector<float>> SharedGaussianTable(size_t n, double sigma) {
  static std::mutex mutex;
  static std::map<std::pair<size_t, double>, std::shared_ptr<const std::vector<float>>> tables;
  const std::lock_guard<std::mutex> lock(mutex);
  auto& table = tables[{n, sigma}];
  if (!table) table = std::make_shared<const std::vector<float>>(GaussianTable(n, sigma));
  return table;
}

}  // namespace

SensorEffects::SensorEffects(const RendererOptions& options, int width, int height)
    : channels_(options.colour ? 3 : 1), blur_sigma_px_(options.blur_sigma_px) {
  // Vignetting falls as the square of the distance from the centre, to (1 - vignetting) at the
  // corners.
  gain_.create(height, width * channels_, CV_32F);
  const double cx = (width - 1) / 2.0, cy = (height - 1) / 2.0;
  const double corner2 = cx * cx + cy * cy;
  for (int v = 0; v < height; ++v) {
    for (int u = 0; u < width; ++u) {
      const double r2 = ((u - cx) * (u - cx) + (v - cy) * (v - cy)) / corner2;
      for (int c = 0; c < channels_; ++c) {
        gain_.at<float>(v, u * channels_ + c) = static_cast<float>(1.0 - options.vignetting * r2);
      }
    }
  }
  if (options.noise_sigma > 0.0) {
    noise_ = SharedGaussianTable(static_cast<size_t>(4) * width * height * channels_,
                                 options.noise_sigma);
  }
}

void SensorEffects::Apply(cv::Mat& image, std::mt19937_64& rng) const {
  CV_Assert(image.depth() == CV_8U && image.channels() == channels_ && image.rows == gain_.rows &&
            image.cols * channels_ == gain_.cols);
  if (blur_sigma_px_ > 0.0) cv::GaussianBlur(image, image, cv::Size(), blur_sigma_px_);
  // Gain, noise, rounding and clamping by OpenCV's vectorised passes over the whole image, in
  // float as a per-pixel loop would do them.
  const cv::Mat samples = image.reshape(1);
  cv::Mat value;
  samples.convertTo(value, CV_32F);
  cv::multiply(value, gain_, value);
  if (noise_) {
    const size_t span = gain_.total();
    const size_t offset = static_cast<size_t>(rng() % (noise_->size() - span));
    cv::add(value, cv::Mat(gain_.size(), CV_32F, const_cast<float*>(noise_->data() + offset)),
            value);
  }
  value.convertTo(samples, CV_8U);  // rounds and saturates, into the image's own pixels
}

}  // namespace otslam::sim
