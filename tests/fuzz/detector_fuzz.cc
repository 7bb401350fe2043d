// The marker detector (core/markers/detector) on arbitrary photos: random sizes from 16x16 to
// 640x480, grey or BGR, built from the input in one of four ways (its first bytes choose):
//   raw      the bytes are the pixels, row by row (repeated to fill the photo)
//   constant one grey level everywhere
//   noise    uniform noise from a seed
//   shapes   filled polygons (triangles and quadrilaterals) of given grey levels on a
//            background, scaled to the photo: squares with triangles inside reach every stage.
// The detector must return well-formed detections (IDs 1..5, finite points and poses inside
// the photo) and never crash.
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <random>

#include "core/markers/detector.h"
#include "tests/fuzz/fuzz_support.h"

namespace {

constexpr size_t kHeader = 6;  // width (2 bytes), height (2), mode, background grey

cv::Mat Shapes(int width, int height, uint8_t background, const uint8_t* data, size_t size) {
  cv::Mat image(height, width, CV_8UC1, cv::Scalar(background));
  // Each shape: corner count (3 or 4 by the low bit), grey, then x, y of each corner (0..255
  // across the photo).
  size_t i = 0;
  while (i + 2 <= size) {
    const int corners = 3 + (data[i] & 1);
    const uint8_t grey = data[i + 1];
    i += 2;
    if (i + 2 * static_cast<size_t>(corners) > size) break;
    std::vector<cv::Point> polygon;
    for (int k = 0; k < corners; ++k, i += 2) {
      // Sub-pixel vertices (4 fractional bits) so that edges fall between pixels.
      polygon.emplace_back(data[i] * (width - 1) * 16 / 255, data[i + 1] * (height - 1) * 16 / 255);
    }
    cv::fillPoly(image, std::vector<std::vector<cv::Point>>{polygon}, cv::Scalar(grey), cv::LINE_AA,
                 4);
  }
  return image;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace otslam;
  if (size < kHeader) return 0;
  const int width = 16 + (data[0] | data[1] << 8) % 625;   // 16..640
  const int height = 16 + (data[2] | data[3] << 8) % 465;  // 16..480
  const int mode = data[4] % 8;                            // bit 2: BGR
  const uint8_t background = data[5];
  const uint8_t* rest = data + kHeader;
  const size_t rest_size = size - kHeader;

  cv::Mat grey;
  switch (mode % 4) {
    case 0: {
      grey.create(height, width, CV_8UC1);
      for (int r = 0; r < height; ++r) {
        for (int c = 0; c < width; ++c) {
          const size_t k = static_cast<size_t>(r) * width + c;
          grey.at<uint8_t>(r, c) = rest_size ? rest[k % rest_size] : background;
        }
      }
      break;
    }
    case 1:
      grey = cv::Mat(height, width, CV_8UC1, cv::Scalar(background));
      break;
    case 2: {
      std::mt19937 random(background | (rest_size ? rest[0] << 8 : 0));
      grey.create(height, width, CV_8UC1);
      for (int r = 0; r < height; ++r) {
        for (int c = 0; c < width; ++c) grey.at<uint8_t>(r, c) = random() & 0xFF;
      }
      break;
    }
    default:
      grey = Shapes(width, height, background, rest, rest_size);
  }
  cv::Mat image = grey;
  if (mode & 4) cv::cvtColor(grey, image, cv::COLOR_GRAY2BGR);

  const camera::CameraModel camera = camera::ThesisCamera().ScaledTo(width, height);
  const auto found = markers::DetectMarkers(image, camera, markers::DefaultDetectorOptions());
  for (const markers::MarkerDetection& d : found) {
    FUZZ_CHECK(d.id >= 1 && d.id <= markers::kUnknownMarkerId);
    for (const Eigen::Vector2d& p : d.points) {
      FUZZ_CHECK(p.allFinite());
      FUZZ_CHECK(p.x() > -1 && p.x() < width && p.y() > -1 && p.y() < height);
    }
    FUZZ_CHECK(d.T_camera_marker.matrix().allFinite());
    FUZZ_CHECK(std::isfinite(d.rms_px) && std::isfinite(d.ambiguity));
  }
  return 0;
}
