#include "core/markers/edge_lines.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cassert>
#include <cmath>
#include <memory>

namespace otslam::markers {
namespace {

// Grey levels as doubles: a load instead of an integer conversion per pixel read.
struct GreyLevels {
  double value[256];
  constexpr GreyLevels() : value() {
    for (int i = 0; i < 256; ++i) value[i] = i;
  }
};
constexpr GreyLevels kGreyLevels;

// Bilinear grey value; the caller keeps p inside [0, cols-1] x [0, rows-1].
inline double Sample(const cv::Mat& grey, double x, double y) {
  const int x0 = std::min(static_cast<int>(x), grey.cols - 2);
  const int y0 = std::min(static_cast<int>(y), grey.rows - 2);
  const double fx = x - x0, fy = y - y0;
  const uint8_t* r0 = grey.ptr<uint8_t>(y0) + x0;
  const uint8_t* r1 = r0 + grey.step[0];
  const double* level = kGreyLevels.value;
  return (1.0 - fy) * ((1.0 - fx) * level[r0[0]] + fx * level[r0[1]]) +
         fy * ((1.0 - fx) * level[r1[0]] + fx * level[r1[1]]);
}

struct EdgePoint {
  Eigen::Vector2d xy;  // undistorted normalised
  double weight;
};

std::optional<EdgeLine> WeightedPrincipalLine(const std::vector<EdgePoint>& points) {
  double total = 0.0;
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (const auto& p : points) {
    total += p.weight;
    mean += p.weight * p.xy;
  }
  if (!(total > 0.0)) return std::nullopt;
  mean /= total;
  Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
  for (const auto& p : points) {
    const Eigen::Vector2d d = p.xy - mean;
    cov += p.weight * d * d.transpose();
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(cov);
  EdgeLine line;
  line.normal = eig.eigenvectors().col(0);  // smallest spread: across the line
  line.offset = line.normal.dot(mean);
  return line;
}

}  // namespace

UndistortionGrid::UndistortionGrid(const camera::CameraModel& camera, int step_px)
    : camera_(camera),
      step_px_(step_px),
      cols_(camera.width / step_px + 2),
      rows_(camera.height / step_px + 2) {
  assert(step_px > 0);
  table_.resize(static_cast<size_t>(cols_) * rows_);
  for (int r = 0; r < rows_; ++r) {
    for (int c = 0; c < cols_; ++c) {
      table_[r * cols_ + c] = camera.Undistort({c * step_px, r * step_px});
    }
  }
}

Eigen::Vector2d UndistortionGrid::Lookup(const Eigen::Vector2d& pixel) const {
  const double gx = std::clamp(pixel.x() / step_px_, 0.0, cols_ - 1.000001);
  const double gy = std::clamp(pixel.y() / step_px_, 0.0, rows_ - 1.000001);
  const int c = static_cast<int>(gx), r = static_cast<int>(gy);
  const double fx = gx - c, fy = gy - r;
  const Eigen::Vector2d* row0 = &table_[r * cols_ + c];
  const Eigen::Vector2d* row1 = row0 + cols_;
  return (1.0 - fy) * ((1.0 - fx) * row0[0] + fx * row0[1]) +
         fy * ((1.0 - fx) * row1[0] + fx * row1[1]);
}

const UndistortionGrid& CachedUndistortionGrid(const camera::CameraModel& camera) {
  thread_local std::unique_ptr<UndistortionGrid> cached;
  auto same = [&](const camera::CameraModel& c) {
    return c.width == camera.width && c.height == camera.height && c.fx == camera.fx &&
           c.fy == camera.fy && c.cx == camera.cx && c.cy == camera.cy &&
           c.distortion == camera.distortion;
  };
  if (!cached || !same(cached->camera())) cached = std::make_unique<UndistortionGrid>(camera, 8);
  return *cached;
}

namespace {

// Whether the profile from centre - reach to centre + reach lies where bilinear samples exist.
bool ProfileInside(const cv::Mat& grey, const Eigen::Vector2d& centre,
                   const Eigen::Vector2d& reach) {
  const Eigen::Vector2d lo = centre - reach, hi = centre + reach;
  return std::min({lo.x(), hi.x(), lo.y(), hi.y()}) >= 0.0 &&
         std::max(lo.x(), hi.x()) <= grey.cols - 1.0 && std::max(lo.y(), hi.y()) <= grey.rows - 1.0;
}

// Where a step from dark to light lies along the profile through `centre` in direction
// `to_light`, from the area between the profile and its light level over +-half_px: for a step
// at c, the integral of (light - I) / (light - dark) over [-h, h] is c + h whatever the blur.
// Unlike the mid-grey crossing of interpolated samples, which leans toward pixel centres by up to
// a tenth of a pixel and so turns a nearly axis-aligned edge toward the axis (a 10 cm marker
// seen frontally at 1 m then looked 3 degrees turned), the area has no such bias. The levels are
// the means of the profile's two ends; nullopt when they are not at least `min_step` apart.
std::optional<double> StepByArea(const cv::Mat& grey, const Eigen::Vector2d& centre,
                                 const Eigen::Vector2d& to_light, double half_px, double min_step) {
  constexpr double kStep = 0.25;  // pixels; the trapezoid rule on bilinear samples
  constexpr int kMaxSamples = 65;
  const int n = std::min(kMaxSamples, 2 * static_cast<int>(std::lround(half_px / kStep)) + 1);
  if (n < 5) return std::nullopt;  // each level is the mean of two samples
  const double h = (n - 1) / 2 * kStep;
  double profile[kMaxSamples];
  for (int k = 0; k < n; ++k) {
    const Eigen::Vector2d p = centre + (k * kStep - h) * to_light;
    profile[k] = Sample(grey, p.x(), p.y());
  }
  const double dark = 0.5 * (profile[0] + profile[1]);
  const double light = 0.5 * (profile[n - 1] + profile[n - 2]);
  if (!(light - dark >= min_step)) return std::nullopt;
  double area = 0.0;
  for (int k = 0; k < n; ++k) {
    area += (k == 0 || k == n - 1 ? 0.5 : 1.0) * (light - profile[k]);
  }
  return area * kStep / (light - dark) - h;
}

// Edge points (into `points`) from profiles across the segment a -> b, `to_light` pointing from
// the dark side to the light side. Each profile's edge is first where it crosses the mid-grey
// between its dark and light extremes around the steepest rise; with `area_half_px` > 0 it is
// then refined by StepByArea over that half-width about the crossing.
void SampleEdge(const cv::Mat& grey, const UndistortionGrid& grid, const Eigen::Vector2d& a,
                const Eigen::Vector2d& b, const Eigen::Vector2d& to_light, double margin_a_px,
                double margin_b_px, double search_px, double spacing_px, double min_gradient,
                double area_half_px, std::vector<EdgePoint>* points_out) {
  std::vector<EdgePoint>& points = *points_out;
  points.clear();
  const double length = (b - a).norm();
  const double span = length - margin_a_px - margin_b_px;
  if (!(span >= 1.0)) return;
  const Eigen::Vector2d dir = (b - a) / length;
  constexpr double kStep = 0.5;  // along the profile, pixels
  constexpr int kMaxHalf = 16;
  const int half = std::min(kMaxHalf, static_cast<int>(std::ceil(search_px / kStep)));
  const int count = 2 * half + 1;
  const int samples = std::clamp(static_cast<int>(span / spacing_px), 3, 96);
  const double reach = half * kStep + 0.5;
  points.reserve(samples);
  double profile[2 * kMaxHalf + 1];
  for (int s = 0; s < samples; ++s) {
    const Eigen::Vector2d base = a + dir * (margin_a_px + span * (s + 0.5) / samples);
    if (!ProfileInside(grey, base, reach * to_light)) continue;
    for (int k = 0; k < count; ++k) {
      const Eigen::Vector2d p = base + ((k - half) * kStep) * to_light;
      profile[k] = Sample(grey, p.x(), p.y());
    }
    // Steepest dark-to-light rise over one pixel (two steps).
    int best = -1;
    double best_d = 0.0;
    for (int k = 1; k + 1 < count; ++k) {
      const double d = profile[k + 1] - profile[k - 1];
      if (d > best_d) {
        best_d = d;
        best = k;
      }
    }
    if (best < 1 || best > count - 2 || best_d < min_gradient) continue;
    double dark = profile[best], light = profile[best];
    for (int k = 0; k <= best; ++k) dark = std::min(dark, profile[k]);
    for (int k = best; k < count; ++k) light = std::max(light, profile[k]);
    const double mid = 0.5 * (dark + light);
    int j = best;
    while (j > 0 && profile[j] > mid) --j;
    while (j + 1 < count - 1 && profile[j + 1] <= mid) ++j;
    if (!(profile[j] <= mid && profile[j + 1] > mid)) continue;
    double offset = (j + (mid - profile[j]) / (profile[j + 1] - profile[j]) - half) * kStep;
    if (area_half_px > 0.0) {
      const Eigen::Vector2d at = base + offset * to_light;
      // Where the window leaves the image or the ends are not the step's two levels (another
      // edge in the window), the crossing stands.
      const std::optional<double> step =
          ProfileInside(grey, at, (area_half_px + 0.5) * to_light)
              ? StepByArea(grey, at, to_light, area_half_px, 0.5 * (light - dark))
              : std::nullopt;
      if (step && std::abs(*step) <= 0.5) offset += *step;
    }
    points.push_back({grid.Lookup(base + offset * to_light), light - dark});
  }
}

// Edge points (into `points`) from strips one pixel wide along the pixel grid across the edge
// near the segment a -> b (full-resolution pixels), `to_light` pointing from the dark side to the
// light side: rows when the edge runs more up and down than across, else columns. A photo's pixel
// is the mean of the light over its cell, so the sum of (light - I) / (light - dark) over the
// cells of a row is the width of the dark part of that row's strip, and for a straight edge that
// is where the edge crosses the row's centre line, exactly, at any angle and phase, whatever the
// blur. Interpolated profiles along the normal, used before, lean with the edge's phase against
// the grid by a few hundredths of a pixel; along a short side the phase changes by less than a
// pixel, so the lean turned the line (session 14). Each strip starts at its steepest rise within
// `search_px` of the segment and sums over +-`half_px`, plus half the edge's slant across the
// strip, about it and then about that first estimate, so that the window is centred on the edge
// (then the blur's tails outside it cancel); the levels are the cells `level_gap` beyond the
// window's ends.
void SampleEdgeByStrips(const cv::Mat& grey, const UndistortionGrid& grid, const Eigen::Vector2d& a,
                        const Eigen::Vector2d& b, const Eigen::Vector2d& to_light,
                        double margin_a_px, double margin_b_px, double search_px, double half_px,
                        int level_gap, double min_step, std::vector<EdgePoint>* points_out) {
  std::vector<EdgePoint>& points = *points_out;
  points.clear();
  const double length = (b - a).norm();
  if (!(length - margin_a_px - margin_b_px >= 1.0)) return;
  const Eigen::Vector2d dir = (b - a) / length;
  const Eigen::Vector2d from = a + margin_a_px * dir, to = b - margin_b_px * dir;
  // u across the edge (x for rows), v along the strips' index (y for rows).
  const bool rows = std::abs(to_light.x()) >= std::abs(to_light.y());
  const int u_axis = rows ? 0 : 1, v_axis = 1 - u_axis;
  const double du_dv = dir[u_axis] / dir[v_axis];  // |du_dv| <= 1
  const double sign = to_light[u_axis] > 0.0 ? 1.0 : -1.0;
  const double h = half_px + 0.5 * std::abs(du_dv);
  const int u_limit = rows ? grey.cols : grey.rows, v_limit = rows ? grey.rows : grey.cols;
  auto level = [&](int u, int v) {
    return kGreyLevels.value[rows ? grey.at<uint8_t>(v, u) : grey.at<uint8_t>(u, v)];
  };
  // Where the edge crosses strip v from the sum over [c - h, c + h], each cell constant over
  // [i - 0.5, i + 0.5], the levels `level_gap` cells beyond the window's ends; nullopt when they
  // leave the image or the step is too small.
  auto crossing = [&](int v, double c, double* step) -> std::optional<double> {
    const double lo = c - h, hi = c + h;
    const int i_lo = static_cast<int>(std::floor(lo + 0.5));
    const int i_hi = static_cast<int>(std::floor(hi + 0.5));
    if (i_lo - level_gap < 0 || i_hi + level_gap >= u_limit || i_hi - i_lo < 2) {
      return std::nullopt;
    }
    const int i_dark = sign > 0.0 ? i_lo - level_gap : i_hi + level_gap;
    const int i_light = sign > 0.0 ? i_hi + level_gap : i_lo - level_gap;
    const double dark = level(i_dark, v), light = level(i_light, v);
    if (!(light - dark >= min_step)) return std::nullopt;
    double dark_width = 0.0;
    for (int i = i_lo; i <= i_hi; ++i) {
      const double cell = std::min(hi, i + 0.5) - std::max(lo, i - 0.5);
      dark_width += cell * (light - level(i, v));
    }
    dark_width /= light - dark;
    *step = light - dark;
    return sign > 0.0 ? lo + dark_width : hi - dark_width;
  };
  const double v_from = std::min(from[v_axis], to[v_axis]);
  const double v_to = std::max(from[v_axis], to[v_axis]);
  const int first = std::max(0, static_cast<int>(std::ceil(v_from)));
  const int last = std::min(v_limit - 1, static_cast<int>(std::floor(v_to)));
  points.reserve(std::max(0, last - first + 1));
  // The line is straight in undistorted coordinates, not in pixels: its pixels every 4 px, so
  // that each strip's window is centred on the edge however the lens bends it.
  const Eigen::Vector2d xy_from = grid.Lookup(from), xy_to = grid.Lookup(to);
  const int nodes = std::clamp(static_cast<int>(std::ceil((to - from).norm() / 4.0)), 1, 64) + 1;
  Eigen::Vector2d bent[65];
  for (int k = 0; k < nodes; ++k) {
    const Eigen::Vector2d xy = xy_from + (xy_to - xy_from) * (k / (nodes - 1.0));
    bent[k] = grid.camera().Project({xy.x(), xy.y(), 1.0});
  }
  int node = 0;
  for (int v = first; v <= last; ++v) {
    // The nodes run monotonically in v (the edge is within 45 degrees of the strips' normal).
    const double dv = bent[nodes - 1][v_axis] - bent[0][v_axis];
    while (node + 2 < nodes && (bent[node + 1][v_axis] - v) * dv < 0.0) ++node;
    const Eigen::Vector2d& p = bent[node];
    const Eigen::Vector2d& q = bent[node + 1];
    const double c0 =
        std::abs(q[v_axis] - p[v_axis]) > 1e-9
            ? p[u_axis] + (v - p[v_axis]) * (q[u_axis] - p[u_axis]) / (q[v_axis] - p[v_axis])
            : p[u_axis];
    // The steepest dark-to-light rise within `search_px` of the line starts the sums: the first
    // pass's line can be a few pixels off at one end of a long side.
    const int i_from = static_cast<int>(std::floor(c0 - search_px + 0.5));
    const int i_to = static_cast<int>(std::floor(c0 + search_px + 0.5));
    if (i_from < 1 || i_to + 1 >= u_limit) continue;
    int steepest = -1;
    double rise = min_step;
    for (int i = i_from; i <= i_to; ++i) {
      const double d = sign * (level(i + 1, v) - level(i - 1, v));
      if (d >= rise) {
        rise = d;
        steepest = i;
      }
    }
    if (steepest < 0) continue;
    double step = 0.0;
    const std::optional<double> c1 = crossing(v, steepest, &step);
    if (!c1 || std::abs(*c1 - steepest) > 1.0) continue;
    const std::optional<double> c2 = crossing(v, *c1, &step);
    if (!c2 || std::abs(*c2 - steepest) > 1.0) continue;
    Eigen::Vector2d pixel;
    pixel[u_axis] = *c2;
    pixel[v_axis] = v;
    points.push_back({grid.Lookup(pixel), step});
  }
}

// The weighted principal line after dropping profiles caught by texture or a neighbouring edge;
// nullopt if what is left is not straight (RMS above max_rms_px), such as the rim of a hole.
std::optional<EdgeLine> RobustLine(const std::vector<EdgePoint>& points, double px_per_unit,
                                   double max_rms_px) {
  if (points.size() < 3) return std::nullopt;
  std::optional<EdgeLine> line = WeightedPrincipalLine(points);
  if (!line) return std::nullopt;
  thread_local std::vector<double> residuals_buffer, sorted_buffer;  // kept between calls
  thread_local std::vector<EdgePoint> kept_buffer;
  std::vector<double>& residuals = residuals_buffer;
  std::vector<double>& sorted = sorted_buffer;
  std::vector<EdgePoint>& kept = kept_buffer;
  residuals.clear();
  for (const auto& p : points) {
    residuals.push_back(std::abs(line->normal.dot(p.xy) - line->offset) * px_per_unit);
  }
  sorted = residuals;
  std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
  const double limit = std::max(0.2, 3.0 * 1.4826 * sorted[sorted.size() / 2]);
  kept.clear();
  for (size_t i = 0; i < points.size(); ++i) {
    if (residuals[i] <= limit) kept.push_back(points[i]);
  }
  if (kept.size() < 3) return std::nullopt;
  if (kept.size() < points.size()) line = WeightedPrincipalLine(kept);
  if (!line) return std::nullopt;
  double sum_sq = 0.0;
  for (const auto& p : kept) {
    const double r = (line->normal.dot(p.xy) - line->offset) * px_per_unit;
    sum_sq += r * r;
  }
  if (std::sqrt(sum_sq / kept.size()) > max_rms_px) return std::nullopt;
  return line;
}

// The pixel on `line` nearest (in undistorted coordinates) to `pixel`.
Eigen::Vector2d ProjectOntoLine(const UndistortionGrid& grid, const EdgeLine& line,
                                const Eigen::Vector2d& pixel) {
  const Eigen::Vector2d xy = grid.Lookup(pixel);
  const Eigen::Vector2d on = xy - (line.normal.dot(xy) - line.offset) * line.normal;
  return grid.camera().Project({on.x(), on.y(), 1.0});
}

}  // namespace

std::optional<EdgeLine> FitEdgeLine(const cv::Mat& grey, const UndistortionGrid& grid,
                                    const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                                    bool dark_on_left, double margin_a_px, double margin_b_px,
                                    const EdgeFitOptions& options) {
  const Eigen::Vector2d dir = (b - a).normalized();
  const Eigen::Vector2d left(dir.y(), -dir.x());  // screen left of a -> b (y down)
  const Eigen::Vector2d to_light = dark_on_left ? Eigen::Vector2d(-left) : left;
  const double px_per_unit = grid.camera().fx;
  // Pass 1 finds the edge near the coarse outline; pass 2 samples across the fitted line, a
  // profile per pixel, with short profiles that see nothing but this edge, each placed by area
  // (half a pixel between profiles measured the same corners no better, at a sixth more time),
  // or with `pixel_sums` a strip of pixels per row or column.
  thread_local std::vector<EdgePoint> points_buffer;  // kept between calls
  std::vector<EdgePoint>& points = points_buffer;
  SampleEdge(grey, grid, a, b, to_light, margin_a_px, margin_b_px, options.search_px,
             options.coarse_spacing_px, options.min_gradient, 0.0, &points);
  const std::optional<EdgeLine> coarse = RobustLine(points, px_per_unit, 2.0 * options.max_rms_px);
  if (!coarse) return std::nullopt;
  const Eigen::Vector2d a2 = ProjectOntoLine(grid, *coarse, a);
  const Eigen::Vector2d b2 = ProjectOntoLine(grid, *coarse, b);
  const Eigen::Vector2d dir2 = (b2 - a2).normalized();
  const Eigen::Vector2d left2(dir2.y(), -dir2.x());
  const Eigen::Vector2d to_light2 = left2.dot(to_light) > 0.0 ? left2 : Eigen::Vector2d(-left2);
  if (options.pixel_sums) {
    SampleEdgeByStrips(grey, grid, a2, b2, to_light2, margin_a_px, margin_b_px, options.search_px,
                       options.strip_half_px, options.strip_level_gap, options.min_gradient,
                       &points);
  } else {
    SampleEdge(grey, grid, a2, b2, to_light2, margin_a_px, margin_b_px,
               std::min(options.search_px, options.refine_search_px), 1.0, options.min_gradient,
               options.area_half_px, &points);
  }
  return RobustLine(points, px_per_unit, options.max_rms_px);
}

std::optional<Eigen::Vector2d> Intersect(const EdgeLine& a, const EdgeLine& b) {
  Eigen::Matrix2d m;
  m << a.normal.transpose(), b.normal.transpose();
  const double det = m.determinant();
  if (std::abs(det) < 1e-6) return std::nullopt;
  return m.inverse() * Eigen::Vector2d(a.offset, b.offset);
}

}  // namespace otslam::markers
