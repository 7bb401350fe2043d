#include "core/markers/square_interior.h"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <algorithm>
#include <cassert>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "core/markers/marker_model.h"
#include "core/markers/region_borders.h"

namespace otslam::markers {
namespace {

// Bilinear grey value, clamped to the image.
double SampleClamped(const cv::Mat& grey, const Eigen::Vector2d& p) {
  const double x = std::clamp(p.x(), 0.0, grey.cols - 1.001);
  const double y = std::clamp(p.y(), 0.0, grey.rows - 1.001);
  const int x0 = static_cast<int>(x), y0 = static_cast<int>(y);
  const double fx = x - x0, fy = y - y0;
  const uint8_t* r0 = grey.ptr<uint8_t>(y0) + x0;
  const uint8_t* r1 = r0 + grey.step[0];
  return (1.0 - fy) * ((1.0 - fx) * r0[0] + fx * r0[1]) + fy * ((1.0 - fx) * r1[0] + fx * r1[1]);
}

bool InImage(const cv::Mat& grey, const Eigen::Vector2d& p) {
  return p.x() >= 0.0 && p.y() >= 0.0 && p.x() <= grey.cols - 1.0 && p.y() <= grey.rows - 1.0;
}

double Cross(const Eigen::Vector2d& u, const Eigen::Vector2d& v) {
  return u.x() * v.y() - u.y() * v.x();
}

// The outline's vertices are blurred round, most at the sharp tips: a line is fitted to each side's
// middle part (principal component of the outline points nearest it) and the lines are
// intersected. The outline runs through the light pixels' centres, half a sample inside the
// mid-grey boundary, so each line moves out by half a sample. Nullopt (keep the outline's
// vertices) when a side has too few points.
std::optional<std::array<Eigen::Vector2d, 3>> StraightenedTriangle(
    const std::vector<Eigen::Vector2d>& outline, const std::array<Eigen::Vector2d, 3>& v,
    double max_distance) {
  const Eigen::Vector2d inside = (v[0] + v[1] + v[2]) / 3.0;
  thread_local std::vector<Eigen::Vector2d> points_buffer;  // kept between calls
  std::vector<Eigen::Vector2d>& points = points_buffer;
  std::array<Eigen::Vector3d, 3> lines;  // (n, d): n . x = d, n pointing out of the triangle
  for (int k = 0; k < 3; ++k) {
    const Eigen::Vector2d a = v[k], b = v[(k + 1) % 3];
    const Eigen::Vector2d dir = (b - a).normalized();
    const double length = (b - a).norm();
    Eigen::Vector2d mean = Eigen::Vector2d::Zero();
    points.clear();
    for (const Eigen::Vector2d& p : outline) {
      const double t = (p - a).dot(dir) / length;
      if (t < 0.15 || t > 0.85 || std::abs(Cross(dir, p - a)) > max_distance) continue;
      points.push_back(p);
      mean += p;
    }
    if (points.size() < 3) return std::nullopt;
    mean /= static_cast<double>(points.size());
    Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
    for (const auto& p : points) cov += (p - mean) * (p - mean).transpose();
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(cov);
    Eigen::Vector2d normal = eig.eigenvectors().col(0);
    if (normal.dot(mean - inside) < 0.0) normal = -normal;
    lines[k] = {normal.x(), normal.y(), normal.dot(mean) + 0.5};
  }
  const double longest =
      std::max({(v[1] - v[0]).norm(), (v[2] - v[1]).norm(), (v[0] - v[2]).norm()});
  std::array<Eigen::Vector2d, 3> out;
  for (int k = 0; k < 3; ++k) {
    const Eigen::Vector3d& l = lines[(k + 2) % 3];
    const Eigen::Vector3d& m = lines[k];
    const double det = l.x() * m.y() - l.y() * m.x();
    if (std::abs(det) < 1e-6) return std::nullopt;
    out[k] = {(l.z() * m.y() - l.y() * m.z()) / det, (l.x() * m.z() - l.z() * m.x()) / det};
    // A straightened vertex stays near the outline's (a sharp tip loses the most).
    if ((out[k] - v[k]).norm() > 0.5 * longest) return std::nullopt;
  }
  return out;
}

}  // namespace

std::optional<InteriorTriangle> FindInteriorTriangle(const cv::Mat& grey,
                                                     const camera::CameraModel& camera,
                                                     const Eigen::Matrix3d& model_to_xy,
                                                     const SquareInteriorOptions& options) {
  auto pixel_of_model = [&](const Eigen::Vector2d& m) {
    const Eigen::Vector3d ray = model_to_xy * m.homogeneous();
    return camera.Project(ray / ray.z());
  };
  assert(options.samples >= 16);
  const int n = options.samples;
  const double unit = kModelSide / n;  // model units per sample

  // Pixel positions exactly every kStep samples, bilinear in between (the lens is smooth).
  constexpr int kStep = 8;
  const int nodes = (n - 1 + kStep - 1) / kStep + 1;
  // Buffers kept from one square to the next (per thread).
  thread_local std::vector<Eigen::Vector2d> node_buffer, outline_buffer;
  thread_local std::vector<double> paper_buffer;
  thread_local cv::Mat map, patch, binary;
  thread_local RegionBorders borders;
  std::vector<Eigen::Vector2d>& node = node_buffer;
  node.resize(nodes * nodes);
  for (int r = 0; r < nodes; ++r) {
    for (int c = 0; c < nodes; ++c) {
      node[r * nodes + c] = pixel_of_model({(c * kStep + 0.5) * unit, (r * kStep + 0.5) * unit});
    }
  }
  // Along each row of nodes first (the same for every sample row between two node rows), then
  // down between the two rows of nodes.
  thread_local std::vector<Eigen::Vector2d> along_buffer;
  std::vector<Eigen::Vector2d>& along = along_buffer;
  along.resize(static_cast<size_t>(nodes) * n);
  for (int r = 0; r < nodes; ++r) {
    for (int i = 0; i < n; ++i) {
      const int c = std::min(i / kStep, nodes - 2);
      const double fx = (i - c * kStep) / static_cast<double>(kStep);
      const Eigen::Vector2d* n0 = &node[r * nodes + c];
      along[r * n + i] = (1.0 - fx) * n0[0] + fx * n0[1];
    }
  }
  map.create(n, n, CV_32FC2);
  for (int j = 0; j < n; ++j) {
    const int r = std::min(j / kStep, nodes - 2);
    const double fy = (j - r * kStep) / static_cast<double>(kStep);
    const Eigen::Vector2d* top = &along[r * n];
    const Eigen::Vector2d* bottom = top + n;
    cv::Vec2f* out = map.ptr<cv::Vec2f>(j);
    for (int i = 0; i < n; ++i) {
      const Eigen::Vector2d p = (1.0 - fy) * top[i] + fy * bottom[i];
      out[i] = cv::Vec2f(static_cast<float>(p.x()), static_cast<float>(p.y()));
    }
  }
  cv::remap(grey, patch, map, cv::noArray(), cv::INTER_LINEAR, cv::BORDER_REPLICATE);

  // Ink: a low percentile of the patch (the triangle covers under a fifth of it). Paper: the
  // median of the quiet zone just outside the square.
  int histogram[256] = {};
  for (int j = 0; j < n; ++j) {
    const uint8_t* row = patch.ptr<uint8_t>(j);
    for (int i = 0; i < n; ++i) ++histogram[row[i]];
  }
  int ink = 0;
  for (int count = 0; ink < 255 && (count += histogram[ink]) < n * n * 3 / 10;) ++ink;
  std::vector<double>& paper = paper_buffer;
  paper.clear();
  constexpr int kPerSide = 8;
  const double out_by = 0.12 * kModelSide;
  for (int k = 0; k < kPerSide; ++k) {
    const double s = (k + 0.5) / kPerSide * kModelSide;
    for (const Eigen::Vector2d& m :
         {Eigen::Vector2d(s, -out_by), Eigen::Vector2d(s, kModelSide + out_by),
          Eigen::Vector2d(-out_by, s), Eigen::Vector2d(kModelSide + out_by, s)}) {
      const Eigen::Vector2d p = pixel_of_model(m);
      if (InImage(grey, p)) paper.push_back(SampleClamped(grey, p));
    }
  }
  if (paper.size() < 4) return std::nullopt;
  std::nth_element(paper.begin(), paper.begin() + paper.size() / 2, paper.end());
  const double light = paper[paper.size() / 2];
  constexpr double kMinContrast = 20.0;
  if (light - ink < kMinContrast) return std::nullopt;

  cv::threshold(patch, binary, 0.5 * (ink + light), 255, cv::THRESH_BINARY);
  // The outer band cleared (plain loops: Mat::setTo on a column range costs more than the rest).
  const int band = std::min(n, static_cast<int>(std::ceil(options.edge_band * n)));
  for (int j = 0; j < n; ++j) {
    uint8_t* row = binary.ptr<uint8_t>(j);
    if (j < band || j >= n - band) {
      std::fill(row, row + n, 0);
    } else {
      std::fill(row, row + band, 0);
      std::fill(row + n - band, row + n, 0);
    }
  }
  borders.Find(binary, RegionBorders::Points::kAll);
  const RegionBorder* largest = nullptr;
  for (const RegionBorder& border : borders.outer()) {
    if (border.area > (largest ? largest->area : 0.0)) largest = &border;
  }
  if (!largest || largest->point_count < 3) return std::nullopt;
  const cv::Mat largest_points = borders.PointsOf(*largest);

  std::vector<Eigen::Vector2d>& outline = outline_buffer;  // sample coordinates
  outline.clear();
  for (int k = 0; k < largest->point_count; ++k) {
    const cv::Point& p = largest_points.at<cv::Point>(k);
    outline.push_back({p.x, p.y});
  }
  const Eigen::Vector2d centre(n / 2.0 - 0.5, n / 2.0 - 0.5);
  std::array<Eigen::Vector2d, 3> v;
  v[0] = *std::min_element(outline.begin(), outline.end(), [&](auto& p, auto& q) {
    return (p - centre).squaredNorm() < (q - centre).squaredNorm();
  });
  v[1] = *std::max_element(outline.begin(), outline.end(), [&](auto& p, auto& q) {
    return (p - v[0]).squaredNorm() < (q - v[0]).squaredNorm();
  });
  const Eigen::Vector2d axis = v[1] - v[0];
  v[2] = *std::max_element(outline.begin(), outline.end(), [&](auto& p, auto& q) {
    return std::abs(Cross(axis, p - v[0])) < std::abs(Cross(axis, q - v[0]));
  });
  if (std::abs(Cross(axis, v[2] - v[0])) < 1.0) return std::nullopt;
  // Twice: the first from the rounded outline's vertices, the second from its own.
  if (const auto sides = StraightenedTriangle(outline, v, 2.5)) {
    v = *sides;
    if (const auto again = StraightenedTriangle(outline, v, 1.0)) v = *again;
  }
  InteriorTriangle out;
  for (int k = 0; k < 3; ++k) out.vertices[k] = (v[k] + Eigen::Vector2d(0.5, 0.5)) * unit;
  out.area = 0.5 * std::abs(Cross(v[1] - v[0], v[2] - v[0])) * unit * unit;
  std::array<Eigen::Vector2d, 3> side;  // unit directions v[k] -> v[k + 1]
  for (int k = 0; k < 3; ++k) side[k] = (v[(k + 1) % 3] - v[k]).normalized();
  for (const Eigen::Vector2d& p : outline) {
    double nearest = 1e9;
    for (int k = 0; k < 3; ++k) nearest = std::min(nearest, std::abs(Cross(side[k], p - v[k])));
    out.outline_deviation = std::max(out.outline_deviation, nearest * unit);
  }
  // The outline runs half a sample inside the boundary: grow it by half a sample all round.
  out.outline_area = (largest->area + 0.5 * cv::arcLength(largest_points, true)) * unit * unit;
  return out;
}

}  // namespace otslam::markers
