// What a small camera sensor does to the light it receives: the optics blur it slightly, the
// corners come out darker (vignetting), and every pixel carries read noise. Applied to the
// rendered 8-bit image, grey or BGR, after the lens distortion.
#pragma once

#include <memory>
#include <opencv2/core.hpp>
#include <random>
#include <vector>

#include "sim/renderer.h"

namespace otslam::sim {

class SensorEffects {
 public:
  // For images of `width` x `height` pixels with the channels options.colour says.
  SensorEffects(const RendererOptions& options, int width, int height);

  // In place. Noise comes from a fixed table of Gaussian samples read from an offset drawn from
  // `rng` (drawing a fresh sample per pixel would cost more than the render itself).
  void Apply(cv::Mat& image, std::mt19937_64& rng) const;

 private:
  int channels_;
  double blur_sigma_px_;
  cv::Mat gain_;  // CV_32F, one per sample (pixel and channel): 1 at the centre, less outward
  // N(0, noise_sigma^2) samples, four images' worth of their own channels (for a grey 640x480,
  // 5 MB and a third of the BGR table's time to make); shared by the renderers of a process.
  std::shared_ptr<const std::vector<float>> noise_;
};

}  // namespace otslam::sim
