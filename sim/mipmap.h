// A baked texture's mipmap levels made on the CPU, as llvmpipe's glGenerateMipmap makes them
// (each level a bilinear read of the one above at the smaller level's pixel centres, weights in
// 8 bits): asked of llvmpipe, the first upload compiled four LLVM shaders for the blit, about a
// twentieth of a whole simulated run. Even sizes give llvmpipe's texels exactly (the mean of each
// 2x2 block, rounded as it rounds); levels halved from an odd size differ from them by one grey
// level in about one texel in 200, where llvmpipe's interpolated texture coordinate rounds the
// other way (docs/simulator-speed.md, "A whole run").
#pragma once

#include <opencv2/core.hpp>
#include <vector>

namespace otslam::sim {

// The next mipmap level of an 8-bit image of 1 to 4 channels: max(1, size / 2) in each axis.
cv::Mat HalveLevel(const cv::Mat& level);

// Levels 1, 2, ... of `base` down to 1x1 (none when `base` is 1x1).
std::vector<cv::Mat> MipmapLevels(const cv::Mat& base);

}  // namespace otslam::sim
