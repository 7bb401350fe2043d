// From a camera's mapped frame buffer to the owned 8-bit image the HAL hands out. Kept apart
// from the libcamera code so the byte-order and stride handling is tested without a camera
// (libcamera's BGR888 is laid out R, G, B in memory, its RGB888 B, G, R).
#pragma once

#include <cstddef>
#include <cstdint>
#include <opencv2/core/mat.hpp>

namespace otslam::pi {

enum class ByteOrder { kBgr, kRgb };  // the order of a pixel's three bytes in memory

// A copy of the `width` x `height` frame at `data` (rows `stride` bytes apart): BGR when
// `colour`, else grey.
cv::Mat ConvertFrame(const uint8_t* data, int width, int height, size_t stride, ByteOrder order,
                     bool colour);

}  // namespace otslam::pi
