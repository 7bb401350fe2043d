#include "tests/support/marker_scene.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "core/markers/marker_model.h"

namespace otslam::test_support {
namespace {

constexpr int kGridStep = 4;  // output pixels between exact lens inversions in a marker patch

// Marker-frame point (metres) of a bitmap pixel-edge coordinate.
Eigen::Vector3d BitmapToMarker(const MarkerArt& art, double side_m, double x, double y) {
  return {((x - art.square.x) / art.square.width - 0.5) * side_m,
          ((y - art.square.y) / art.square.height - 0.5) * side_m, 0.0};
}

// The bitmap's outline projected into the image; false if part of it is behind the camera.
bool ProjectedOutline(const camera::CameraModel& camera, const PlacedMarker& m,
                      std::vector<Eigen::Vector2d>* out) {
  constexpr int kPerEdge = 8;
  const double w = m.art->bitmap.cols, h = m.art->bitmap.rows;
  const double corners[5][2] = {{0, 0}, {w, 0}, {w, h}, {0, h}, {0, 0}};
  out->clear();
  for (int e = 0; e < 4; ++e) {
    for (int k = 0; k < kPerEdge; ++k) {
      const double s = static_cast<double>(k) / kPerEdge;
      const double x = corners[e][0] + s * (corners[e + 1][0] - corners[e][0]);
      const double y = corners[e][1] + s * (corners[e + 1][1] - corners[e][1]);
      const Eigen::Vector3d p = m.T_camera_marker * BitmapToMarker(*m.art, m.side_m, x, y);
      if (!(p.z() > 1e-3)) return false;
      out->push_back(camera.Project(p));
    }
  }
  return true;
}

cv::Rect Bounds(const std::vector<Eigen::Vector2d>& points) {
  double x0 = 1e9, y0 = 1e9, x1 = -1e9, y1 = -1e9;
  for (const auto& p : points) {
    x0 = std::min(x0, p.x());
    y0 = std::min(y0, p.y());
    x1 = std::max(x1, p.x());
    y1 = std::max(y1, p.y());
  }
  return cv::Rect(
      cv::Point(static_cast<int>(std::floor(x0)), static_cast<int>(std::floor(y0))),
      cv::Point(static_cast<int>(std::ceil(x1)) + 1, static_cast<int>(std::ceil(y1)) + 1));
}

cv::Mat RenderBackground(cv::Size size, int clutter, std::mt19937& rng) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  cv::Mat base(size, CV_32F, cv::Scalar(110 + 80 * unit(rng)));
  cv::Mat coarse(6, 8, CV_32F), fine(size.height / 4, size.width / 4, CV_32F), up;
  // OpenCV's fills from a generator of the scene's own (cv::randu and cv::randn draw from a
  // global one, so that a scene would depend on every scene drawn before it in the process).
  cv::RNG texture_rng(rng());
  texture_rng.fill(coarse, cv::RNG::UNIFORM, -35.0, 35.0);
  cv::resize(coarse, up, size, 0, 0, cv::INTER_CUBIC);
  base += up;
  texture_rng.fill(fine, cv::RNG::NORMAL, 0.0, 12.0);
  cv::resize(fine, up, size, 0, 0, cv::INTER_LINEAR);
  base += up;
  cv::Mat out;
  base.convertTo(out, CV_8U);
  auto grey = [&] { return cv::Scalar(255 * unit(rng)); };
  // Every draw is a named statement of its own: the order of evaluation of function arguments
  // is unspecified, and arm64 and x86-64 compilers do pick different orders (different scenes).
  auto point = [&] {
    const double x = size.width * unit(rng);
    const double y = size.height * unit(rng);
    return cv::Point2d(x, y);
  };
  for (int i = 0; i < clutter; ++i) {
    const cv::Point2d c = point();
    const double r = 5 + 55 * unit(rng);
    const double angle = 360 * unit(rng);
    switch (static_cast<int>(7 * unit(rng))) {
      case 0: {  // filled rotated rectangle
        cv::Point2f v[4];
        const double aspect = 0.3 + unit(rng);
        cv::RotatedRect(c, cv::Size2f(r * 2, r * aspect), angle).points(v);
        std::vector<cv::Point> poly(v, v + 4);
        cv::fillConvexPoly(out, poly, grey(), cv::LINE_AA);
        break;
      }
      case 1:
        cv::circle(out, c, static_cast<int>(r), grey(), cv::FILLED, cv::LINE_AA);
        break;
      case 2: {
        const cv::Point2d end = point();
        const cv::Scalar colour = grey();
        const int thickness = 1 + static_cast<int>(6 * unit(rng));
        cv::line(out, c, end, colour, thickness, cv::LINE_AA);
      } break;
      case 3:    // dark square with a round hole
      case 4: {  // dark square with a triangle away from its centre
        cv::Point2f v[4];
        cv::RotatedRect(c, cv::Size2f(r * 2, r * 2), angle).points(v);
        std::vector<cv::Point> poly(v, v + 4);
        cv::fillConvexPoly(out, poly, cv::Scalar(20 + 40 * unit(rng)), cv::LINE_AA);
        const cv::Point2f centre(c);
        auto along = [&](int k, float f) { return centre + f * (v[k] - centre); };
        if (static_cast<int>(7 * unit(rng)) % 2 == 0) {
          cv::circle(out, along(0, 0.3f), static_cast<int>(r * 0.3), cv::Scalar(230), cv::FILLED,
                     cv::LINE_AA);
        } else {
          std::vector<cv::Point> tri = {along(0, 0.8f), along(1, 0.5f),
                                        along(0, 0.3f) + 0.3f * (v[3] - centre)};
          cv::fillConvexPoly(out, tri, cv::Scalar(230), cv::LINE_AA);
        }
        break;
      }
      case 5: {
        const cv::Scalar colour = grey();
        const int thickness = 1 + static_cast<int>(3 * unit(rng));
        cv::putText(out, "otslam 42", c, cv::FONT_HERSHEY_SIMPLEX, 0.3 + r / 40, colour, thickness,
                    cv::LINE_AA);
      } break;
      default: {  // random triangle
        const cv::Point2d corner = point();
        const double rise = r * unit(rng);
        std::vector<cv::Point> tri = {corner, c, c + cv::Point2d(r, rise)};
        cv::fillConvexPoly(out, tri, grey(), cv::LINE_AA);
        break;
      }
    }
  }
  return out;
}

// Draws one marker through the lens into `image`: per patch, bitmap coordinates are computed
// exactly every kGridStep output pixels and interpolated to the supersampled grid (the lens is
// smooth), the bitmap is sampled there over the supersampled background and area-averaged.
void DrawMarker(const camera::CameraModel& camera, const PlacedMarker& m, int supersample,
                int ink_grey, cv::Mat& image) {
  std::vector<Eigen::Vector2d> outline;
  if (!ProjectedOutline(camera, m, &outline)) return;
  const int g = kGridStep, s = supersample;
  const cv::Rect roi = cv::Rect(Bounds(outline).tl() - cv::Point(2 * g, 2 * g),
                                Bounds(outline).br() + cv::Point(2 * g, 2 * g)) &
                       cv::Rect(0, 0, image.cols, image.rows);
  if (roi.empty()) return;
  const int n = (roi.width + g - 1) / g, rows = (roi.height + g - 1) / g;
  Eigen::Matrix3d plane_to_ray;
  plane_to_ray << m.T_camera_marker.linear().col(0), m.T_camera_marker.linear().col(1),
      m.T_camera_marker.translation();
  const Eigen::Matrix3d ray_to_plane = plane_to_ray.inverse();
  // Node (i, j) sits where cv::resize puts the centre of source pixel (i, j) when it scales the
  // grid by g * s: at output coordinate roi.x + (g - 1) / 2 + i * g.
  cv::Mat grid(rows, n, CV_32FC2);
  for (int j = 0; j < rows; ++j) {
    for (int i = 0; i < n; ++i) {
      const Eigen::Vector2d pixel(roi.x + (g - 1) / 2.0 + i * g, roi.y + (g - 1) / 2.0 + j * g);
      const Eigen::Vector3d on_plane = ray_to_plane * camera.Undistort(pixel).homogeneous();
      cv::Vec2f& out = grid.at<cv::Vec2f>(j, i);
      if (on_plane.z() <= 0.0) {
        out = cv::Vec2f(-1e4f, -1e4f);
        continue;
      }
      const double x = on_plane.x() / on_plane.z(), y = on_plane.y() / on_plane.z();
      out[0] =
          static_cast<float>(m.art->square.x + (x / m.side_m + 0.5) * m.art->square.width - 0.5);
      out[1] =
          static_cast<float>(m.art->square.y + (y / m.side_m + 0.5) * m.art->square.height - 0.5);
    }
  }
  cv::Mat map, patch, canvas, down;
  cv::resize(grid, map, cv::Size(n * g * s, rows * g * s), 0, 0, cv::INTER_LINEAR);
  cv::copyMakeBorder(image(roi), patch, 0, rows * g - roi.height, 0, n * g - roi.width,
                     cv::BORDER_REPLICATE);
  cv::resize(patch, canvas, cv::Size(), s, s, cv::INTER_NEAREST);
  cv::Mat printed;
  m.art->bitmap.convertTo(printed, CV_8U, (255.0 - ink_grey) / 255.0, ink_grey);
  cv::remap(printed, canvas, map, cv::noArray(), cv::INTER_LINEAR, cv::BORDER_TRANSPARENT);
  cv::resize(canvas, down, patch.size(), 0, 0, cv::INTER_AREA);
  down(cv::Rect(0, 0, roi.width, roi.height)).copyTo(image(roi));
}

// A smooth gain in [gain_min, 1]: a linear ramp in a random direction and a soft dark patch.
cv::Mat GainField(cv::Size size, double gain_min, std::mt19937& rng) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double angle = 2 * M_PI * unit(rng);
  const double cx = size.width * unit(rng), cy = size.height * unit(rng);
  const double spread = 0.3 * size.width;
  const double diag = std::hypot(size.width, size.height);
  cv::Mat gain(size, CV_32F);
  for (int y = 0; y < size.height; ++y) {
    float* row = gain.ptr<float>(y);
    for (int x = 0; x < size.width; ++x) {
      const double ramp = 0.5 + ((x - size.width / 2.0) * std::cos(angle) +
                                 (y - size.height / 2.0) * std::sin(angle)) /
                                    diag;
      const double patch =
          0.3 * std::exp(-((x - cx) * (x - cx) + (y - cy) * (y - cy)) / (2 * spread * spread));
      const double s = std::clamp(ramp - patch, 0.0, 1.0);
      row[x] = static_cast<float>(gain_min + (1.0 - gain_min) * s);
    }
  }
  return gain;
}

// Uneven light, then the lens blur, then sensor noise; rounded and saturated to 8 bits.
cv::Mat LightAndSense(const cv::Mat& scene, const SceneOptions& options, std::mt19937& rng) {
  cv::Mat lit;
  scene.convertTo(lit, CV_32F);
  lit = lit.mul(GainField(scene.size(), options.gain_min, rng));
  if (options.blur_sigma_px > 0.0) cv::GaussianBlur(lit, lit, cv::Size(), options.blur_sigma_px);
  cv::Mat noise(scene.size(), CV_32F);
  cv::RNG noise_rng(rng());
  noise_rng.fill(noise, cv::RNG::NORMAL, 0.0, options.noise_sigma);
  lit += noise;
  cv::Mat out;
  lit.convertTo(out, CV_8U);
  return out;
}

}  // namespace

MarkerArt OrderTypeArt(int id, int square_px) {
  const int quiet = square_px / 4;
  return {markers::RenderMarkerBitmap(id, square_px, quiet),
          cv::Rect2d(quiet, quiet, square_px, square_px)};
}

Scene RenderScene(const camera::CameraModel& camera, const std::vector<PlacedMarker>& markers,
                  const SceneOptions& options) {
  std::mt19937 rng(options.seed);
  const cv::Size size(camera.width, camera.height);
  Scene scene;
  scene.image = RenderBackground(size, options.clutter_shapes, rng);
  for (const PlacedMarker& m : markers) {
    assert(m.art);
    DrawMarker(camera, m, options.supersample, options.ink_grey, scene.image);
    TruthMarker truth;
    truth.placed = m;
    const double model[4][2] = {{0, 0}, {255, 0}, {255, 255}, {0, 255}};
    double perimeter = 0.0;
    for (int k = 0; k < 4; ++k) {
      truth.square_corners[k] = camera.Project(
          m.T_camera_marker * markers::ModelToMarkerFrame({model[k][0], model[k][1]}, m.side_m));
    }
    for (int k = 0; k < 4; ++k) {
      perimeter += (truth.square_corners[(k + 1) % 4] - truth.square_corners[k]).norm();
    }
    truth.side_px = perimeter / 4;
    truth.centre_px = camera.Project(m.T_camera_marker.translation());
    const Eigen::Vector3d normal = m.T_camera_marker.linear().col(2);
    truth.tilt_rad =
        std::acos(std::clamp(normal.dot(m.T_camera_marker.translation().normalized()), -1.0, 1.0));
    scene.markers.push_back(truth);
  }
  scene.image = LightAndSense(scene.image, options, rng);
  return scene;
}

cv::Mat RenderClutter(const camera::CameraModel& camera, const SceneOptions& options) {
  std::mt19937 rng(options.seed);
  const cv::Mat scene =
      RenderBackground(cv::Size(camera.width, camera.height), options.clutter_shapes, rng);
  return LightAndSense(scene, options, rng);
}

int NearestTruth(const std::vector<TruthMarker>& truth, const Eigen::Vector2d& centre_px) {
  int best = -1;
  double best_d = 0.0;
  for (size_t i = 0; i < truth.size(); ++i) {
    const double d = (truth[i].centre_px - centre_px).norm();
    if (d < 0.25 * truth[i].side_px && (best < 0 || d < best_d)) {
      best = static_cast<int>(i);
      best_d = d;
    }
  }
  return best;
}

Eigen::Isometry3d MarkerPoseOnRay(const camera::CameraModel& camera, const Eigen::Vector2d& pixel,
                                  double distance, double roll, double tilt, double tilt_axis) {
  const Eigen::Vector3d ray = camera.Undistort(pixel).homogeneous().normalized();
  const Eigen::Matrix3d look =
      Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), ray).toRotationMatrix();
  const Eigen::Vector3d axis(std::cos(tilt_axis), std::sin(tilt_axis), 0.0);
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = look * Eigen::AngleAxisd(tilt, axis).toRotationMatrix() *
                  Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  pose.translation() = distance * ray;
  return pose;
}

std::vector<Eigen::Isometry3d> RandomLayout(const camera::CameraModel& camera, int count,
                                            double side_m, const LayoutRange& range,
                                            std::mt19937& rng) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  // The footprint to keep clear: the quiet zone's outline, as a dummy bitmap of that extent.
  auto art = std::make_shared<MarkerArt>();
  const int square = 100, quiet = static_cast<int>(std::round(range.quiet_zone_fraction * square));
  art->bitmap = cv::Mat(square + 2 * quiet, square + 2 * quiet, CV_8UC1);
  art->square = cv::Rect2d(quiet, quiet, square, square);
  const cv::Rect image(2, 2, camera.width - 4, camera.height - 4);
  std::vector<cv::Rect> taken;
  std::vector<Eigen::Isometry3d> out;
  std::vector<Eigen::Vector2d> outline;
  for (int attempt = 0; attempt < 400 * count && static_cast<int>(out.size()) < count; ++attempt) {
    const double side_px = range.min_side_px + (range.max_side_px - range.min_side_px) * unit(rng);
    const double distance = camera.fx * side_m / side_px;
    const double u = camera.width * unit(rng);
    const double v = camera.height * unit(rng);
    const double roll = 2 * M_PI * unit(rng);
    const double tilt = range.max_tilt_rad * unit(rng);
    const double tilt_axis = 2 * M_PI * unit(rng);
    PlacedMarker m;
    m.art = art;
    m.side_m = side_m;
    m.T_camera_marker =
        MarkerPoseOnRay(camera, Eigen::Vector2d(u, v), distance, roll, tilt, tilt_axis);
    if (!ProjectedOutline(camera, m, &outline)) continue;
    const cv::Rect box = Bounds(outline);
    if ((box & image) != box) continue;
    const cv::Rect padded(box.tl() - cv::Point(3, 3), box.br() + cv::Point(3, 3));
    if (std::any_of(taken.begin(), taken.end(),
                    [&](const cv::Rect& r) { return (r & padded).area() > 0; })) {
      continue;
    }
    taken.push_back(padded);
    out.push_back(m.T_camera_marker);
  }
  return out;
}

}  // namespace otslam::test_support
