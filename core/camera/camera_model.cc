#include "core/camera/camera_model.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <vector>

#include "core/io/atomic_file.h"
#include "core/io/input_error.h"
#include "core/io/yaml_fields.h"

namespace otslam::camera {

cv::Mat CameraModel::DistortionCoefficients() const {
  cv::Mat d(1, 5, CV_64F);
  for (int i = 0; i < 5; ++i) d.at<double>(0, i) = distortion[i];
  return d;
}

namespace {

// OpenCV's distortion model applied to a normalised point.
Eigen::Vector2d Distort(const std::array<double, 5>& d, const Eigen::Vector2d& xy) {
  const double x = xy.x(), y = xy.y();
  const double r2 = x * x + y * y;
  const double radial = 1.0 + d[0] * r2 + d[1] * r2 * r2 + d[4] * r2 * r2 * r2;
  return {x * radial + 2.0 * d[2] * x * y + d[3] * (r2 + 2.0 * x * x),
          y * radial + d[2] * (r2 + 2.0 * y * y) + 2.0 * d[3] * x * y};
}

// Undistort of N pixels, their iterations interleaved: each pixel's is a chain of dependent
// steps, and N chains side by side keep the core's pipelines full. Each pixel takes the steps it
// would take alone (the same values).
template <int N>
void UndistortLanes(const CameraModel& c, const Eigen::Vector2d* pixels, Eigen::Vector2d* rays) {
  Eigen::Vector2d target[N];
  bool done[N];
  for (int k = 0; k < N; ++k) {
    target[k] = {(pixels[k].x() - c.cx) / c.fx, (pixels[k].y() - c.cy) / c.fy};
    rays[k] = target[k];
    done[k] = false;
  }
  // Fixed-point iteration as in cv::undistortPoints, refined by a few Newton-like corrections.
  for (int i = 0; i < 30; ++i) {
    bool all_done = true;
    for (int k = 0; k < N; ++k) {
      if (done[k]) continue;
      const Eigen::Vector2d error = Distort(c.distortion, rays[k]) - target[k];
      rays[k] -= error;
      done[k] = error.squaredNorm() < 1e-24;
      all_done = all_done && done[k];
    }
    if (all_done) break;
  }
}

}  // namespace

Eigen::Vector2d CameraModel::Project(const Eigen::Vector3d& p) const {
  assert(p.z() > 0.0);
  const Eigen::Vector2d xy = Distort(distortion, {p.x() / p.z(), p.y() / p.z()});
  return {fx * xy.x() + cx, fy * xy.y() + cy};
}

Eigen::Vector2d CameraModel::Undistort(const Eigen::Vector2d& pixel) const {
  Eigen::Vector2d xy;
  UndistortLanes<1>(*this, &pixel, &xy);
  return xy;
}

void CameraModel::Undistort(std::span<const Eigen::Vector2d> pixels,
                            std::span<Eigen::Vector2d> rays) const {
  assert(rays.size() == pixels.size());
  size_t i = 0;
  for (; i + 2 <= pixels.size(); i += 2) UndistortLanes<2>(*this, &pixels[i], &rays[i]);
  for (; i < pixels.size(); ++i) UndistortLanes<1>(*this, &pixels[i], &rays[i]);
}

CameraModel CameraModel::ScaledTo(int new_width, int new_height) const {
  CameraModel scaled = *this;
  const double sx = static_cast<double>(new_width) / width;
  const double sy = static_cast<double>(new_height) / height;
  scaled.width = new_width;
  scaled.height = new_height;
  scaled.fx = fx * sx;
  scaled.fy = fy * sy;
  // Pixel centres sit at integers, so the image edge is at -0.5.
  scaled.cx = (cx + 0.5) * sx - 0.5;
  scaled.cy = (cy + 0.5) * sy - 0.5;
  return scaled;
}

bool CameraModel::IsValid(std::string* error) const {
  auto fail = [&](const std::string& why) {
    if (error) *error = why;
    return false;
  };
  if (width <= 0 || height <= 0) return fail("image size must be positive");
  for (double v : {fx, fy, cx, cy}) {
    if (!std::isfinite(v)) return fail("camera matrix has a non-finite value");
  }
  for (double v : distortion) {
    if (!std::isfinite(v)) return fail("distortion has a non-finite value");
  }
  if (fx <= 0.0 || fy <= 0.0) return fail("focal lengths must be positive");
  if (cx < 0.0 || cx > width || cy < 0.0 || cy > height) {
    return fail("principal point lies outside the image");
  }
  return true;
}

CameraModel ThesisCamera() {
  CameraModel model;
  model.width = 640;
  model.height = 480;
  model.fx = 595.03;
  model.fy = 599.44;
  model.cx = 311.20;
  model.cy = 237.44;
  model.distortion = {0.03866, 0.2162, -0.00378, -0.00045, -1.03014};
  return model;
}

namespace {

// An OpenCV matrix as its FileStorage YAML writes it: !!opencv-matrix {rows, cols, dt, data}
// with a single-channel element type. Only the element count is returned; the shape is
// checked by the caller, which knows what it expects.
std::vector<double> ReadOpenCvMatrix(const io::YamlField& field, int* rows, int* cols) {
  if (!field.IsMap()) field.Fail("expected an OpenCV matrix (rows, cols, dt, data)");
  field.ExpectOnlyKeys({"rows", "cols", "dt", "data"});
  *rows = field.Required("rows").Integer(1, 16);
  *cols = field.Required("cols").Integer(1, 16);
  // One letter per element type (u8, s8, u16, s16, s32, f32, f64); "3d" and the like are
  // multi-channel matrices, which no calibration has.
  field.Required("dt").Choice({"u", "c", "w", "s", "i", "f", "d"});
  const io::YamlField data = field.Required("data");
  const std::vector<io::YamlField> elements = data.Elements();
  if (elements.size() != static_cast<size_t>(*rows * *cols)) {
    data.Fail("expected rows x cols = " + std::to_string(*rows * *cols) + " numbers, got " +
              std::to_string(elements.size()));
  }
  std::vector<double> values;
  for (const io::YamlField& element : elements) values.push_back(element.Number());
  return values;
}

}  // namespace

// Read with yaml-cpp, not cv::FileStorage: OpenCV 4.6's YAML reader never returns on some
// broken files (tests/fuzz_findings_test.cc), and yaml-cpp gives the line of every mistake.
// OpenCV's "%YAML:1.0" first line is an unknown directive to yaml-cpp, which it skips.
CameraModel LoadCameraModel(const std::filesystem::path& file) {
  const io::YamlField root = io::YamlField::LoadFile(file);
  if (!root.IsMap()) {
    root.Fail(
        "expected a map with image_width, image_height, camera_matrix and "
        "distortion_coefficients");
  }
  CameraModel model;
  model.width = root.Required("image_width").Integer(1, 1 << 16);
  model.height = root.Required("image_height").Integer(1, 1 << 16);
  int rows = 0, cols = 0;
  const io::YamlField k_field = root.Required("camera_matrix");
  const std::vector<double> k = ReadOpenCvMatrix(k_field, &rows, &cols);
  if (rows != 3 || cols != 3) k_field.Fail("expected a 3x3 matrix");
  if (k[1] != 0.0 || k[3] != 0.0 || k[6] != 0.0 || k[7] != 0.0 || k[8] != 1.0) {
    k_field.Fail("expected a pinhole camera matrix [fx 0 cx, 0 fy cy, 0 0 1]");
  }
  const io::YamlField d_field = root.Required("distortion_coefficients");
  const std::vector<double> d = ReadOpenCvMatrix(d_field, &rows, &cols);
  if ((rows != 1 && cols != 1) || (d.size() != 4 && d.size() != 5)) {
    d_field.Fail("expected 4 or 5 coefficients (k1 k2 p1 p2 [k3])");
  }
  model.fx = k[0];
  model.fy = k[4];
  model.cx = k[2];
  model.cy = k[5];
  model.distortion = {};
  std::copy(d.begin(), d.end(), model.distortion.begin());
  std::string why;
  if (!model.IsValid(&why)) k_field.Fail(why);
  return model;
}

void SaveCameraModel(const std::filesystem::path& file, const CameraModel& model) {
  cv::FileStorage fs(".yaml", cv::FileStorage::WRITE | cv::FileStorage::MEMORY);
  fs << "image_width" << model.width;
  fs << "image_height" << model.height;
  fs << "camera_matrix" << cv::Mat(model.K());
  fs << "distortion_coefficients" << model.DistortionCoefficients();
  io::WriteFileAtomically(file, fs.releaseAndGetString());
}

}  // namespace otslam::camera
