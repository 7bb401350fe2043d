#include "sim/sensor_effects.h"

#include <cmath>
#include <map>
#include <mutex>
#include <numbers>
#include <opencv2/core/hal/intrin.hpp>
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
  // Gain, noise, rounding (to nearest, even at halves) and clamping in one pass over the
  // samples, in float as OpenCV's convertTo, multiply, add and convertTo did them in four passes
  // through a float image: the same bits in 0.40 instead of 0.55 ms of a photo (with the blur),
  // the gain and noise read once.
  const size_t span = gain_.total();
  const float* noise = nullptr;
  if (noise_) noise = noise_->data() + static_cast<size_t>(rng() % (noise_->size() - span));
  CV_Assert(image.isContinuous());
  std::uint8_t* samples = image.data;
  const float* gain = gain_.ptr<float>();
  size_t i = 0;
  const cv::v_float32x4 zero = cv::v_setzero_f32();
  for (; i + 16 <= span; i += 16) {
    cv::v_uint16x8 lo, hi;
    cv::v_expand(cv::v_load(samples + i), lo, hi);
    cv::v_uint32x4 quarter[4];
    cv::v_expand(lo, quarter[0], quarter[1]);
    cv::v_expand(hi, quarter[2], quarter[3]);
    cv::v_int32x4 rounded[4];
    for (int k = 0; k < 4; ++k) {
      cv::v_float32x4 value =
          cv::v_cvt_f32(cv::v_reinterpret_as_s32(quarter[k])) * cv::v_load(gain + i + 4 * k);
      value = value + (noise ? cv::v_load(noise + i + 4 * k) : zero);
      rounded[k] = cv::v_round(value);
    }
    cv::v_store(samples + i, cv::v_pack_u(cv::v_pack(rounded[0], rounded[1]),
                                          cv::v_pack(rounded[2], rounded[3])));
  }
  for (; i < span; ++i) {
    const float value = static_cast<float>(samples[i]) * gain[i] + (noise ? noise[i] : 0.0f);
    samples[i] = cv::saturate_cast<std::uint8_t>(value);
  }
}

}  // namespace otslam::sim
