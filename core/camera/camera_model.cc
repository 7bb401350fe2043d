#include "core/camera/camera_model.h"

#include <cassert>
#include <charconv>
#include <cmath>
#include <sstream>

#include "core/io/atomic_file.h"
#include "core/io/input_error.h"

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

}  // namespace

Eigen::Vector2d CameraModel::Project(const Eigen::Vector3d& p) const {
  assert(p.z() > 0.0);
  const Eigen::Vector2d xy = Distort(distortion, {p.x() / p.z(), p.y() / p.z()});
  return {fx * xy.x() + cx, fy * xy.y() + cy};
}

Eigen::Vector2d CameraModel::Undistort(const Eigen::Vector2d& pixel) const {
  const Eigen::Vector2d target((pixel.x() - cx) / fx, (pixel.y() - cy) / fy);
  // Fixed-point iteration as in cv::undistortPoints, refined by a few Newton-like corrections.
  Eigen::Vector2d xy = target;
  for (int i = 0; i < 30; ++i) {
    const Eigen::Vector2d error = Distort(distortion, xy) - target;
    xy -= error;
    if (error.squaredNorm() < 1e-24) break;
  }
  return xy;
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

// What OpenCV said about a file it could not read, as one line: a parse error carries
// "FILE(LINE): what" where the exception's function name belongs (persistence.cpp), another
// cv::Exception its description. OpenCV's parser also lets standard exceptions through
// (std::length_error for some broken files).
io::InputError FileStorageError(const std::filesystem::path& file, const std::string& field,
                                const std::string& expected, const std::exception& error) {
  const auto* e = dynamic_cast<const cv::Exception*>(&error);
  if (!e) {
    return io::InputError(file, 0, field,
                          expected + " (OpenCV's reader failed: " + error.what() + ")");
  }
  const std::string prefix = file.string() + "(";
  const size_t end = e->func.find("): ", prefix.size());
  if (e->code == cv::Error::StsParseError && e->func.rfind(prefix, 0) == 0 &&
      end != std::string::npos) {
    int line = 0;
    std::from_chars(e->func.data() + prefix.size(), e->func.data() + end, line);
    return io::InputError(file, line, field, expected + ": " + e->func.substr(end + 3));
  }
  return io::InputError(file, 0, field, expected + " (OpenCV: " + e->err + ")");
}

}  // namespace

CameraModel LoadCameraModel(const std::filesystem::path& file) {
  cv::FileStorage fs;
  try {
    if (!fs.open(file.string(), cv::FileStorage::READ)) {
      throw io::InputError(file, 0, "", "cannot open the file");
    }
  } catch (const io::InputError&) {
    throw;
  } catch (const std::exception& e) {
    throw FileStorageError(file, "", "not an OpenCV FileStorage file", e);
  }
  const cv::FileNode root = fs.root();
  if (!root.isMap()) {
    throw io::InputError(file, 0, "",
                         "expected a map with image_width, image_height, camera_matrix and "
                         "distortion_coefficients");
  }
  auto read_int = [&](const char* key) {
    const cv::FileNode node = root[key];
    if (node.empty() || !node.isInt()) throw io::InputError(file, 0, key, "expected an integer");
    return static_cast<int>(node);
  };
  CameraModel model;
  model.width = read_int("image_width");
  model.height = read_int("image_height");
  cv::Mat k, d;
  for (auto [key, matrix] : {std::pair{"camera_matrix", &k}, {"distortion_coefficients", &d}}) {
    try {
      root[key] >> *matrix;
    } catch (const std::exception& e) {
      throw FileStorageError(file, key, "expected an OpenCV matrix", e);
    }
  }
  if (k.rows != 3 || k.cols != 3 || k.channels() != 1) {
    throw io::InputError(file, 0, "camera_matrix", "expected a 3x3 matrix");
  }
  if ((d.total() != 4 && d.total() != 5) || d.channels() != 1) {
    throw io::InputError(file, 0, "distortion_coefficients",
                         "expected 4 or 5 coefficients (k1 k2 p1 p2 [k3])");
  }
  k.convertTo(k, CV_64F);
  d.convertTo(d, CV_64F);
  model.fx = k.at<double>(0, 0);
  model.fy = k.at<double>(1, 1);
  model.cx = k.at<double>(0, 2);
  model.cy = k.at<double>(1, 2);
  model.distortion = {};
  for (size_t i = 0; i < d.total(); ++i) model.distortion[i] = d.at<double>(static_cast<int>(i));
  std::string why;
  if (!model.IsValid(&why)) throw io::InputError(file, 0, "camera_matrix", why);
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
