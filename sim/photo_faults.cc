#include "sim/photo_faults.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <numbers>
#include <opencv2/imgproc.hpp>

#include "core/markers/marker_model.h"

namespace otslam::sim {
namespace {

constexpr double kInkAlbedo = 0.05, kPaperAlbedo = 0.88;  // as the markers' prints (gl_scene.cc)
constexpr double kPatchHalf = 0.75;  // a patch spans the square and a quarter side round it

const PlacedMarker* FindMarker(const World& world, const std::string& name) {
  for (const PlacedMarker& m : world.markers) {
    if (m.name == name) return &m;
  }
  return nullptr;
}

// Model coordinates (0..255 across the black square, y down) of each shape's triangle.
std::array<cv::Point2d, 3> PosterTriangle(Poster::Shape shape) {
  switch (shape) {
    case Poster::Shape::kPlay:
      return {cv::Point2d(85, 60), cv::Point2d(85, 196), cv::Point2d(200, 128)};
    case Poster::Shape::kForeign:  // with the square's corners: no order type of the four
      return {cv::Point2d(127.5, 127.5), cv::Point2d(180, 200), cv::Point2d(230, 60)};
    case Poster::Shape::kLookalike:  // with the square's corners: ID 3's order type
      return {cv::Point2d(127.5, 127.5), cv::Point2d(205, 40), cv::Point2d(222, 120)};
  }
  return {};
}

// 0 below `from`, 1 above `to`, smooth between.
double SmoothStep(double from, double to, double x) {
  const double t = std::clamp((x - from) / (to - from), 0.0, 1.0);
  return t * t * (3.0 - 2.0 * t);
}

}  // namespace

std::string CheckFaultsAgainstWorld(const FaultOptions& options, const World& world) {
  std::vector<std::pair<std::string, std::string>> named;  // (what, marker)
  for (const std::string& m : options.lighting.glare_markers) named.push_back({"glare", m});
  for (const std::string& m : options.lighting.shadow_markers) named.push_back({"shadow", m});
  for (const Poster& p : options.posters) named.push_back({"a poster", p.beside});
  for (const auto& [what, marker] : named) {
    if (!FindMarker(world, marker)) {
      return "no marker named '" + marker + "' (for " + what + ") in " + world.file.string();
    }
  }
  return {};
}

cv::Mat PosterAlbedo(Poster::Shape shape, int square_px) {
  const int margin = square_px / 4;
  const int side = square_px + 2 * margin;
  // Drawn at 8x and area-averaged, so the edges are anti-aliased as the markers' are.
  constexpr int kFine = 8;
  cv::Mat fine(side * kFine, side * kFine, CV_8U, cv::Scalar(255));
  const double scale = square_px * kFine / markers::kModelSide;
  const cv::Point offset(margin * kFine, margin * kFine);
  cv::rectangle(fine, cv::Rect(offset, cv::Size(square_px * kFine, square_px * kFine)),
                cv::Scalar(0), cv::FILLED);
  std::vector<cv::Point> triangle;
  for (const cv::Point2d& v : PosterTriangle(shape)) {
    triangle.push_back(offset + cv::Point(static_cast<int>(std::lround(v.x * scale)),
                                          static_cast<int>(std::lround(v.y * scale))));
  }
  cv::fillConvexPoly(fine, triangle, cv::Scalar(255), cv::LINE_8);
  cv::Mat coarse, albedo;
  cv::resize(fine, coarse, cv::Size(side, side), 0, 0, cv::INTER_AREA);
  coarse.convertTo(albedo, CV_32F, (kPaperAlbedo - kInkAlbedo) / 255.0, kInkAlbedo);
  return albedo;
}

PhotoFaults::PhotoFaults(const FaultOptions& options, const World& world) {
  assert(CheckFaultsAgainstWorld(options, world).empty());
  for (const std::string& name : options.lighting.glare_markers) {
    const PlacedMarker& m = *FindMarker(world, name);
    patches_.push_back({Kind::kGlare, m.T_world_marker, m.side_m, {}, 1.0});
  }
  for (const std::string& name : options.lighting.shadow_markers) {
    const PlacedMarker& m = *FindMarker(world, name);
    patches_.push_back({Kind::kShadow, m.T_world_marker, m.side_m, {}, 1.0});
  }
  for (const Poster& p : options.posters) {
    const PlacedMarker& m = *FindMarker(world, p.beside);
    Eigen::Isometry3d T_world_poster = m.T_world_marker;
    T_world_poster.translation() += m.T_world_marker.linear().col(0) * p.offset_m;
    const SurfaceTexture& surface =
        m.surface.starts_with("box") ? world.textures.boxes : world.textures.walls;
    patches_.push_back({Kind::kPoster, T_world_poster, p.side_m, PosterAlbedo(p.shape, 128),
                        surface.colour_rgb.mean()});
  }
}

void PhotoFaults::Apply(cv::Mat& image, const camera::CameraModel& camera,
                        const Eigen::Isometry3d& T_world_camera) const {
  assert(image.cols == camera.width && image.rows == camera.height);
  assert(image.depth() == CV_8U);
  const int channels = image.channels();
  for (const Patch& patch : patches_) {
    const Eigen::Isometry3d T_patch_camera = patch.T_world_patch.inverse() * T_world_camera;
    const Eigen::Vector3d eye = T_patch_camera.translation();
    if (!(eye.z() < 0.0)) continue;  // the camera is behind the surface
    // The pixels the patch can cover: its corners through the lens, and a margin for the
    // distortion's curving of its edges.
    const Eigen::Isometry3d T_camera_patch = T_patch_camera.inverse();
    const double half = kPatchHalf * patch.side_m;
    std::vector<cv::Point2f> corners;
    for (const auto& [x, y] :
         {std::pair{-half, -half}, {half, -half}, {half, half}, {-half, half}}) {
      const Eigen::Vector3d p = T_camera_patch * Eigen::Vector3d(x, y, 0.0);
      if (p.z() <= 0.01) break;
      const Eigen::Vector2d px = camera.Project(p);
      corners.emplace_back(static_cast<float>(px.x()), static_cast<float>(px.y()));
    }
    if (corners.size() < 4) continue;  // partly behind the camera
    cv::Rect pixels = cv::boundingRect(corners);
    pixels = cv::Rect(pixels.x - 4, pixels.y - 4, pixels.width + 8, pixels.height + 8) &
             cv::Rect(0, 0, image.cols, image.rows);
    if (pixels.empty()) continue;
    // The light on a poster: the wall's pixels around it, smoothed, over the wall's albedo.
    cv::Mat light;
    if (patch.kind == Kind::kPoster) cv::blur(image(pixels), light, cv::Size(7, 7));
    const Eigen::Matrix3d R = T_patch_camera.linear();
    for (int r = pixels.y; r < pixels.br().y; ++r) {
      uchar* row = image.ptr<uchar>(r);
      for (int c = pixels.x; c < pixels.br().x; ++c) {
        const Eigen::Vector2d ray = camera.Undistort({c + 0.5, r + 0.5});
        const Eigen::Vector3d d = R * Eigen::Vector3d(ray.x(), ray.y(), 1.0);
        if (!(d.z() > 0.0)) continue;
        const Eigen::Vector3d at = eye - eye.z() / d.z() * d;  // on the plane z = 0
        const double u = at.x() / patch.side_m, v = at.y() / patch.side_m;
        if (std::abs(u) > kPatchHalf || std::abs(v) > kPatchHalf) continue;
        uchar* px = row + c * channels;
        switch (patch.kind) {
          case Kind::kGlare: {
            // A lamp's reflection, saturated at its core, over the square's upper right.
            const double r2 = (u - 0.25) * (u - 0.25) + (v + 0.25) * (v + 0.25);
            const double w = std::min(1.0, 1.6 * std::exp(-r2 / (2 * 0.15 * 0.15)));
            for (int k = 0; k < channels; ++k) {
              px[k] = cv::saturate_cast<uchar>(px[k] + (255.0 - px[k]) * w);
            }
            break;
          }
          case Kind::kShadow: {
            // The edge of a shadow across the square, slanted 20 degrees, its penumbra a tenth
            // of the side: the light falls to 35 % on its left.
            const double across = u * std::cos(0.35) + v * std::sin(0.35);
            const double lit = 0.35 + 0.65 * SmoothStep(-0.15, -0.05, across);
            for (int k = 0; k < channels; ++k) px[k] = cv::saturate_cast<uchar>(px[k] * lit);
            break;
          }
          case Kind::kPoster: {
            const cv::Mat& albedo = patch.albedo;
            const double n = albedo.cols;  // texels across the patch
            const cv::Point2f texel(static_cast<float>((u / (2 * kPatchHalf) + 0.5) * n - 0.5),
                                    static_cast<float>((v / (2 * kPatchHalf) + 0.5) * n - 0.5));
            cv::Mat sample;
            cv::getRectSubPix(albedo, cv::Size(1, 1), texel, sample);
            const double a = sample.at<float>(0, 0);
            const uchar* lit = light.ptr<uchar>(r - pixels.y) + (c - pixels.x) * channels;
            for (int k = 0; k < channels; ++k) {
              px[k] = cv::saturate_cast<uchar>(lit[k] * a / patch.surface_albedo);
            }
            break;
          }
        }
      }
    }
  }
}

void BlurPhoto(cv::Mat& image, double length_px, double direction_rad) {
  const int size = 2 * static_cast<int>(std::ceil(length_px / 2)) + 1;
  cv::Mat kernel = cv::Mat::zeros(size, size, CV_32F);
  const cv::Point2d centre(size / 2, size / 2);
  const cv::Point2d half(0.5 * length_px * std::cos(direction_rad),
                         0.5 * length_px * std::sin(direction_rad));
  // Anti-aliased, drawn at 16x sub-pixel precision.
  constexpr int kShift = 4;
  auto fixed = [](const cv::Point2d& p) {
    return cv::Point(static_cast<int>(std::lround(p.x * (1 << kShift))),
                     static_cast<int>(std::lround(p.y * (1 << kShift))));
  };
  cv::line(kernel, fixed(centre - half), fixed(centre + half), cv::Scalar(1.0), 1, cv::LINE_AA,
           kShift);
  kernel /= cv::sum(kernel)[0];
  cv::filter2D(image, image, -1, kernel, cv::Point(-1, -1), 0, cv::BORDER_REFLECT);
}

}  // namespace otslam::sim
