#include "sim/sensor_effects.h"

#include <cmath>
#include <numbers>
#include <opencv2/imgproc.hpp>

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

}  // namespace

SensorEffects::SensorEffects(const RendererOptions& options, int width, int height)
    : blur_sigma_px_(options.blur_sigma_px) {
  // Vignetting falls as the square of the distance from the centre, to (1 - vignetting) at the
  // corners.
  gain_.create(height, width, CV_32F);
  const double cx = (width - 1) / 2.0, cy = (height - 1) / 2.0;
  const double corner2 = cx * cx + cy * cy;
  for (int v = 0; v < height; ++v) {
    for (int u = 0; u < width; ++u) {
      const double r2 = ((u - cx) * (u - cx) + (v - cy) * (v - cy)) / corner2;
      gain_.at<float>(v, u) = static_cast<float>(1.0 - options.vignetting * r2);
    }
  }
  if (options.noise_sigma > 0.0) {
    // Four frames' worth (of BGR), read from a random offset each time.
    noise_ = GaussianTable(static_cast<size_t>(4) * width * height * 3, options.noise_sigma);
  }
}

void SensorEffects::Apply(cv::Mat& image, std::mt19937_64& rng) const {
  CV_Assert(image.depth() == CV_8U && image.rows == gain_.rows && image.cols == gain_.cols);
  if (blur_sigma_px_ > 0.0) cv::GaussianBlur(image, image, cv::Size(), blur_sigma_px_);
  const int channels = image.channels();
  const size_t samples = static_cast<size_t>(image.cols) * channels;
  const size_t span = samples * image.rows;
  const size_t offset = noise_.empty() ? 0 : static_cast<size_t>(rng() % (noise_.size() - span));
  for (int v = 0; v < image.rows; ++v) {
    std::uint8_t* row = image.ptr<std::uint8_t>(v);
    const float* gain = gain_.ptr<float>(v);
    const float* noise = noise_.empty() ? nullptr : noise_.data() + offset + v * samples;
    for (size_t i = 0; i < samples; ++i) {
      float value = row[i] * gain[i / channels];
      if (noise) value += noise[i];
      row[i] = cv::saturate_cast<std::uint8_t>(value);
    }
  }
}

}  // namespace otslam::sim
