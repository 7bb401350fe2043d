#include "core/camera/chessboard_photos.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <opencv2/calib3d.hpp>

namespace otslam::camera {
namespace {

constexpr int kSamples = 8;  // per pixel side, where an edge crosses the pixel

// Which part of the print a board-plane point (metres from the first inner corner) falls on:
// a square (numbered), the white paper border, or the background beyond the paper.
constexpr int kPaper = -1, kBackground = -2;

// Plain doubles: this runs a few million times per photo, also in unoptimised test builds.
struct BoardPlane {
  const ChessboardSpec& board;
  double m[9];  // normalised ray (x, y, 1) to board-plane homogeneous point, row-major

  int Region(double rx, double ry) const {
    const double hz = m[6] * rx + m[7] * ry + m[8];
    if (hz <= 0) return kBackground;  // behind the camera
    const double inv = 1.0 / (hz * board.square_m);
    const double col = (m[0] * rx + m[1] * ry + m[2]) * inv + 1.0;  // squares from the edge
    const double row = (m[3] * rx + m[4] * ry + m[5]) * inv + 1.0;
    const int squares_x = board.inner_cols + 1, squares_y = board.inner_rows + 1;
    if (col < -1 || row < -1 || col >= squares_x + 1 || row >= squares_y + 1) return kBackground;
    if (col < 0 || row < 0 || col >= squares_x || row >= squares_y) return kPaper;
    return static_cast<int>(row) * squares_x + static_cast<int>(col);
  }

  double Grey(int region, const BoardLook& look) const {
    if (region == kBackground) return look.background;
    if (region == kPaper) return look.white;
    const int squares_x = board.inner_cols + 1;
    return (region / squares_x + region % squares_x) % 2 == 0 ? look.black : look.white;
  }
};

}  // namespace

ChessboardPhotographer::ChessboardPhotographer(const CameraModel& camera,
                                               const ChessboardSpec& board)
    : camera_(camera), board_(board) {
  max_ray_ = camera.Undistort({-0.5, -0.5})
                 .cwiseAbs()
                 .cwiseMax(camera.Undistort({camera.width - 0.5, camera.height - 0.5}).cwiseAbs());
  // Pixel corners sit half a pixel off the centres (OpenCV's convention). OpenCV inverts the
  // distortion here (fast also in debug builds), iterated until it converges.
  cv::Mat corners((camera.width + 1) * (camera.height + 1), 1, CV_64FC2);
  for (int r = 0; r <= camera.height; ++r) {
    for (int c = 0; c <= camera.width; ++c) {
      corners.at<cv::Vec2d>(r * (camera.width + 1) + c) = {c - 0.5, r - 0.5};
    }
  }
  cv::Mat rays;
  cv::undistortPoints(corners, rays, camera.K(), camera.DistortionCoefficients(), cv::noArray(),
                      cv::noArray(), {cv::TermCriteria::COUNT + cv::TermCriteria::EPS, 100, 1e-14});
  const double* xy = rays.ptr<double>();
  corner_rays_.assign(xy, xy + 2 * rays.total());
}

cv::Mat ChessboardPhotographer::Photograph(const BoardPose& pose, const BoardLook& look,
                                           std::mt19937* rng) const {
  Eigen::Matrix3d to_image;  // board (X, Y, 1) to ray (x, y, 1), up to scale
  to_image << pose.R.col(0), pose.R.col(1), pose.t;
  const Eigen::Matrix3d to_board = to_image.inverse();
  BoardPlane plane{board_, {}};
  for (int i = 0; i < 9; ++i) plane.m[i] = to_board(i / 3, i % 3);
  const int w = camera_.width, h = camera_.height;
  std::vector<int> regions(corner_rays_.size() / 2);
  for (size_t i = 0; i < regions.size(); ++i) {
    regions[i] = plane.Region(corner_rays_[2 * i], corner_rays_[2 * i + 1]);
  }
  std::normal_distribution<double> noise(0.0, look.noise_sigma);
  cv::Mat image(h, w, CV_8UC1);
  for (int r = 0; r < h; ++r) {
    for (int c = 0; c < w; ++c) {
      const size_t tl = static_cast<size_t>(r) * (w + 1) + c, bl = tl + w + 1;
      const int region = regions[tl];
      double grey;
      if (regions[tl + 1] == region && regions[bl] == region && regions[bl + 1] == region) {
        grey = plane.Grey(region, look);
      } else {
        // Bilinear rays between the pixel's corners: the distortion is smooth at this scale.
        const double* a = &corner_rays_[2 * tl];
        const double* b = &corner_rays_[2 * (tl + 1)];
        const double* d = &corner_rays_[2 * bl];
        const double* e = &corner_rays_[2 * (bl + 1)];
        double sum = 0;
        for (int sy = 0; sy < kSamples; ++sy) {
          const double v = (sy + 0.5) / kSamples;
          for (int sx = 0; sx < kSamples; ++sx) {
            const double u = (sx + 0.5) / kSamples;
            const double wa = (1 - v) * (1 - u), wb = (1 - v) * u, wd = v * (1 - u), we = v * u;
            sum += plane.Grey(plane.Region(wa * a[0] + wb * b[0] + wd * d[0] + we * e[0],
                                           wa * a[1] + wb * b[1] + wd * d[1] + we * e[1]),
                              look);
          }
        }
        grey = sum / (kSamples * kSamples);
      }
      image.at<uint8_t>(r, c) = cv::saturate_cast<uint8_t>(grey + noise(*rng));
    }
  }
  return image;
}

bool ChessboardPhotographer::InView(const BoardPose& pose) const {
  const double s = board_.square_m;
  // The paper's corners: one square of border around the outer squares.
  const double x0 = -2 * s, y0 = -2 * s;
  const double x1 = (board_.inner_cols + 1) * s, y1 = (board_.inner_rows + 1) * s;
  constexpr double kMarginPx = 3.0;
  for (const Eigen::Vector3d& corner : {Eigen::Vector3d(x0, y0, 0), Eigen::Vector3d(x1, y0, 0),
                                        Eigen::Vector3d(x1, y1, 0), Eigen::Vector3d(x0, y1, 0)}) {
    const Eigen::Vector3d p = pose.R * corner + pose.t;
    if (p.z() < 0.05) return false;
    // Beyond the picture's corner rays the distortion polynomial may fold back into the
    // picture, so a point is in view only if its ray lies within them and it projects inside.
    if (std::abs(p.x() / p.z()) > max_ray_.x() || std::abs(p.y() / p.z()) > max_ray_.y()) {
      return false;
    }
    const Eigen::Vector2d px = camera_.Project(p);
    if (px.x() < kMarginPx || px.y() < kMarginPx || px.x() > camera_.width - 1 - kMarginPx ||
        px.y() > camera_.height - 1 - kMarginPx) {
      return false;
    }
  }
  return true;
}

std::vector<BoardPose> ChessboardPhotographer::VariedPoses(int count, uint32_t seed) const {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double s = board_.square_m;
  const Eigen::Vector3d centre((board_.inner_cols - 1) * s / 2, (board_.inner_rows - 1) * s / 2, 0);
  const Eigen::Vector2d middle((camera_.width - 1) / 2.0, (camera_.height - 1) / 2.0);
  // The first eight photos push the board as far as it goes towards the picture's corners and
  // edges, where the distortion shows most; the rest go anywhere between.
  const Eigen::Vector2d directions[8] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1},
                                         {0, -1},  {1, 0},  {0, 1}, {-1, 0}};
  std::vector<BoardPose> poses;
  while (static_cast<int>(poses.size()) < count) {
    const size_t n = poses.size();
    const double distance = 0.3 + 0.3 * unit(rng);
    const double tilt_x = (unit(rng) - 0.5) * 2 * 35 * M_PI / 180;
    const double tilt_y = (unit(rng) - 0.5) * 2 * 35 * M_PI / 180;
    const double roll = (unit(rng) - 0.5) * 2 * 20 * M_PI / 180;
    const double angle = unit(rng) * 2 * M_PI;
    const Eigen::Vector2d direction =
        n < 8 ? directions[n] : Eigen::Vector2d(std::cos(angle), std::sin(angle));
    const double reach = n < 8 ? 1.0 : unit(rng);
    BoardPose pose;
    pose.R = (Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitZ()) *
              Eigen::AngleAxisd(tilt_x, Eigen::Vector3d::UnitX()) *
              Eigen::AngleAxisd(tilt_y, Eigen::Vector3d::UnitY()))
                 .toRotationMatrix();
    auto aimed_at = [&](double k) {
      const Eigen::Vector2d ray = camera_.Undistort(middle + k * direction.cwiseProduct(middle));
      BoardPose aimed = pose;
      aimed.t = distance * Eigen::Vector3d(ray.x(), ray.y(), 1.0).normalized() - pose.R * centre;
      return aimed;
    };
    if (!InView(aimed_at(0.0))) continue;  // too close or too tilted to fit at all
    double k = 0.0;
    while (k + 0.02 <= reach && InView(aimed_at(k + 0.02))) k += 0.02;
    poses.push_back(aimed_at(k));
  }
  return poses;
}

}  // namespace otslam::camera
