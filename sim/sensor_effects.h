// What a small camera sensor does to the light it receives: the optics blur it slightly, the
// corners come out darker (vignetting), and every pixel carries read noise. Applied to the
// rendered 8-bit image, grey or BGR, after the lens distortion.
#pragma once

#include <opencv2/core.hpp>
#include <random>
#include <vector>

#include "sim/renderer.h"

namespace otslam::sim {

class SensorEffects {
 public:
  SensorEffects(const RendererOptions& options, int width, int height);

  // In place. Noise comes from a fixed table of Gaussian samples read from an offset drawn from
  // `rng` (drawing a fresh sample per pixel would cost more than the render itself).
  void Apply(cv::Mat& image, std::mt19937_64& rng) const;

 private:
  double blur_sigma_px_;
  cv::Mat gain_;              // CV_32F: 1 at the centre, less toward the corners
  std::vector<float> noise_;  // N(0, noise_sigma^2) samples
};

}  // namespace otslam::sim
