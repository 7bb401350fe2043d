#include "core/map/map_picture.h"

#include <cairo-svg.h>
#include <cairo.h>

#include <algorithm>
#include <cassert>
#include <cmath>
#include <functional>
#include <iomanip>
#include <limits>
#include <sstream>

#include "core/io/atomic_file.h"
#include "core/io/cairo_image.h"

namespace otslam::map {

bool PictureOptions::IsValid(std::string* error) const {
  if (width_px < 400 || width_px > 8000 || !(box_side_m > 0.0) || !(wall_line_m > 0.0)) {
    if (error) *error = "picture: width_px in 400..8000, box_side_m and wall_line_m positive";
    return false;
  }
  return true;
}

std::vector<MapMarker> MapMarkers(const MarkerMap& map) {
  std::vector<MapMarker> out;
  for (const MarkerNode& n : map.Nodes()) out.push_back({n.key, n.id, n.T_map_marker});
  return out;
}

Eigen::Vector2d MapExtent(const std::vector<MapMarker>& markers) {
  if (markers.empty()) return Eigen::Vector2d::Zero();
  Eigen::Vector2d lo = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector2d hi = -lo;
  for (const MapMarker& m : markers) {
    const Eigen::Vector2d p = ToThesisXZ(m.T_map_marker.translation());
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  return hi - lo;
}

namespace {

struct Rgb {
  double r, g, b;
};
constexpr Rgb kInitial{0.20, 0.40, 0.85};
constexpr Rgb kOptimised{0.85, 0.15, 0.15};
constexpr Rgb kTruth{0.10, 0.60, 0.20};
constexpr Rgb kWall{0.15, 0.15, 0.15};
constexpr Rgb kBox{0.55, 0.35, 0.10};
constexpr Rgb kGrid{0.88, 0.88, 0.88};
constexpr Rgb kText{0.10, 0.10, 0.10};

// A marker's face seen from above: its centre and the floor direction of its x axis, in the
// thesis plane (metres).
struct Face {
  Eigen::Vector2d centre, along, facing;
};
Face FaceOf(const MapMarker& m) {
  const Eigen::Vector3d x = m.T_map_marker.linear().col(0);
  const Eigen::Vector3d out = -m.T_map_marker.linear().col(2);
  Face f;
  f.centre = ToThesisXZ(m.T_map_marker.translation());
  f.along = Eigen::Vector2d(x.y(), -x.x()).normalized();
  f.facing = Eigen::Vector2d(out.y(), -out.x()).normalized();
  return f;
}

// The plot: thesis x to the right, z up, a uniform scale, margins for the title, the axes and
// the legend.
class Plot {
 public:
  static constexpr double kLeft = 80, kRight = 300, kTop = 56, kBottom = 64;

  Plot(int width_px, Eigen::Vector2d lo, Eigen::Vector2d hi) : lo_(lo), hi_(hi) {
    width_ = width_px;
    scale_ = (width_ - kLeft - kRight) / (hi_.x() - lo_.x());
    height_ = static_cast<int>(std::ceil(kTop + kBottom + (hi_.y() - lo_.y()) * scale_));
    height_ = std::max(height_, 420);
  }
  int width() const { return width_; }
  int height() const { return height_; }
  double scale() const { return scale_; }
  Eigen::Vector2d lo() const { return lo_; }
  Eigen::Vector2d hi() const { return hi_; }
  // Thesis plane (metres) to the page (pixels, y down).
  Eigen::Vector2d Page(const Eigen::Vector2d& p) const {
    return {kLeft + (p.x() - lo_.x()) * scale_, kTop + (hi_.y() - p.y()) * scale_};
  }

 private:
  Eigen::Vector2d lo_, hi_;
  int width_ = 0, height_ = 0;
  double scale_ = 1.0;
};

class Painter {
 public:
  Painter(cairo_t* cr, const Plot& plot) : cr_(cr), plot_(plot) {}

  void Colour(const Rgb& c, double alpha = 1.0) {
    cairo_set_source_rgba(cr_, c.r, c.g, c.b, alpha);
  }
  void Width(double px) { cairo_set_line_width(cr_, px); }
  void Dash(double on_px) {
    const double dashes[] = {on_px, on_px * 0.7};
    cairo_set_dash(cr_, dashes, on_px > 0 ? 2 : 0, 0.0);
  }
  void Line(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    const Eigen::Vector2d pa = plot_.Page(a), pb = plot_.Page(b);
    cairo_move_to(cr_, pa.x(), pa.y());
    cairo_line_to(cr_, pb.x(), pb.y());
    cairo_stroke(cr_);
  }
  void Polyline(const std::vector<Eigen::Vector2d>& points, bool closed) {
    for (size_t i = 0; i < points.size(); ++i) {
      const Eigen::Vector2d p = plot_.Page(points[i]);
      i == 0 ? cairo_move_to(cr_, p.x(), p.y()) : cairo_line_to(cr_, p.x(), p.y());
    }
    if (closed) cairo_close_path(cr_);
  }
  void Stroke() { cairo_stroke(cr_); }
  void FillPreserve() { cairo_fill_preserve(cr_); }
  void Circle(const Eigen::Vector2d& centre, double radius_px, bool filled) {
    const Eigen::Vector2d p = plot_.Page(centre);
    cairo_new_sub_path(cr_);
    cairo_arc(cr_, p.x(), p.y(), radius_px, 0.0, 2.0 * M_PI);
    filled ? cairo_fill(cr_) : cairo_stroke(cr_);
  }
  void Cross(const Eigen::Vector2d& centre, double half_px) {
    const Eigen::Vector2d p = plot_.Page(centre);
    cairo_move_to(cr_, p.x() - half_px, p.y() - half_px);
    cairo_line_to(cr_, p.x() + half_px, p.y() + half_px);
    cairo_move_to(cr_, p.x() - half_px, p.y() + half_px);
    cairo_line_to(cr_, p.x() + half_px, p.y() - half_px);
    cairo_stroke(cr_);
  }
  // Text at a page position (pixels); `align` 0 left, 0.5 centre, 1 right.
  void TextAt(const Eigen::Vector2d& page, const std::string& text, double size, double align,
              bool bold = false) {
    cairo_select_font_face(cr_, "sans-serif", CAIRO_FONT_SLANT_NORMAL,
                           bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
    cairo_set_font_size(cr_, size);
    cairo_text_extents_t e;
    cairo_text_extents(cr_, text.c_str(), &e);
    cairo_move_to(cr_, page.x() - align * e.x_advance, page.y());
    cairo_show_text(cr_, text.c_str());
  }
  void Text(const Eigen::Vector2d& plane, const Eigen::Vector2d& offset_px, const std::string& text,
            double size) {
    TextAt(plot_.Page(plane) + offset_px, text, size, 0.0);
  }
  void PageLine(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    cairo_move_to(cr_, a.x(), a.y());
    cairo_line_to(cr_, b.x(), b.y());
    cairo_stroke(cr_);
  }
  const Plot& plot() const { return plot_; }
  cairo_t* cr() { return cr_; }

 private:
  cairo_t* cr_;
  const Plot& plot_;
};

// A tick step in metres giving five to ten ticks over `span`.
double TickStep(double span) {
  for (double step : {0.1, 0.2, 0.25, 0.5, 1.0, 2.0, 2.5, 5.0, 10.0, 20.0, 50.0, 100.0}) {
    if (span / step <= 10.0) return step;
  }
  return 200.0;
}

std::string Cm(double metres) {
  std::ostringstream s;
  s << std::lround(metres * 100.0);
  return s.str();
}

void DrawFrame(Painter& p, const std::string& title) {
  const Plot& plot = p.plot();
  const Eigen::Vector2d lo = plot.lo(), hi = plot.hi();
  const double step = TickStep(std::max(hi.x() - lo.x(), hi.y() - lo.y()));
  p.Width(1.0);
  p.Dash(0);
  for (int axis = 0; axis < 2; ++axis) {
    for (double t = std::ceil(lo[axis] / step) * step; t <= hi[axis] + 1e-9; t += step) {
      Eigen::Vector2d a = lo, b = hi;
      a[axis] = b[axis] = t;
      p.Colour(kGrid);
      p.Line(a, b);
      p.Colour(kText);
      const Eigen::Vector2d page = plot.Page(a);
      if (axis == 0) {
        p.TextAt({page.x(), plot.height() - Plot::kBottom + 20}, Cm(t), 13, 0.5);
      } else {
        p.TextAt({Plot::kLeft - 8, page.y() + 4}, Cm(t), 13, 1.0);
      }
    }
  }
  p.Colour(kText);
  p.TextAt({Plot::kLeft + (plot.width() - Plot::kLeft - Plot::kRight) / 2.0, plot.height() - 18.0},
           "x (cm): along the origin marker's wall", 14, 0.5);
  cairo_save(p.cr());
  cairo_translate(p.cr(), 22, Plot::kTop + (plot.height() - Plot::kTop - Plot::kBottom) / 2.0);
  cairo_rotate(p.cr(), -M_PI / 2);
  p.TextAt({0, 0}, "z (cm): the room is below the origin (0, 0)", 14, 0.5);
  cairo_restore(p.cr());
  p.TextAt({Plot::kLeft, 30}, title, 18, 0.0, true);

  // Scale bar: a round length about a fifth of the plot's width, under the legend.
  const double bar = TickStep((hi.x() - lo.x()) * 0.5);
  const Eigen::Vector2d start(plot.width() - Plot::kRight + 24, plot.height() - Plot::kBottom);
  p.Width(3.0);
  p.PageLine(start, start + Eigen::Vector2d(bar * plot.scale(), 0));
  p.Width(1.0);
  p.PageLine(start + Eigen::Vector2d(0, -5), start + Eigen::Vector2d(0, 5));
  p.PageLine(start + Eigen::Vector2d(bar * plot.scale(), -5),
             start + Eigen::Vector2d(bar * plot.scale(), 5));
  p.TextAt(start + Eigen::Vector2d(0, -10), Cm(bar) + " cm", 13, 0.0);
}

// One legend row: a symbol drawn by `symbol` at the row's page position, then its label.
class Legend {
 public:
  explicit Legend(Painter& p) : p_(p) {
    p_.Colour(kText);
    p_.TextAt(Origin() + Eigen::Vector2d(0, -8), "Legend", 15, 0.0, true);
  }
  void Row(const std::string& label, const std::function<void(const Eigen::Vector2d&)>& symbol) {
    const Eigen::Vector2d at = Origin() + Eigen::Vector2d(12, 22.0 * (rows_++ + 1));
    symbol(at);
    p_.Colour(kText);
    p_.TextAt(at + Eigen::Vector2d(22, 5), label, 13, 0.0);
  }

 private:
  Eigen::Vector2d Origin() const {
    return {p_.plot().width() - Plot::kRight + 20, Plot::kTop + 10};
  }
  Painter& p_;
  int rows_ = 0;
};

void PageCircle(Painter& p, const Eigen::Vector2d& at, double r, bool filled) {
  cairo_new_sub_path(p.cr());
  cairo_arc(p.cr(), at.x(), at.y(), r, 0, 2 * M_PI);
  filled ? cairo_fill(p.cr()) : cairo_stroke(p.cr());
}

void PageCross(Painter& p, const Eigen::Vector2d& at, double h) {
  p.PageLine(at + Eigen::Vector2d(-h, -h), at + Eigen::Vector2d(h, h));
  p.PageLine(at + Eigen::Vector2d(-h, h), at + Eigen::Vector2d(h, -h));
}

// A marker: its face (10 cm) as a thick segment, a tick towards the room, a dot at its centre.
void DrawMarker(Painter& p, const MapMarker& m, const Rgb& colour, bool filled, bool label) {
  const Face f = FaceOf(m);
  p.Colour(colour);
  p.Dash(0);
  p.Width(3.0);
  p.Line(f.centre - 0.05 * f.along, f.centre + 0.05 * f.along);
  p.Width(1.5);
  p.Line(f.centre, f.centre + 0.04 * f.facing);
  p.Circle(f.centre, 4.0, filled);
  if (label) p.Text(f.centre, {6, -6}, std::to_string(m.key), 12);
}

void DrawTrajectories(Painter& p, Legend& legend, const PictureOverlay& overlay) {
  auto draw = [&](const std::vector<geometry::Pose2>& poses, const Rgb& colour, double dash,
                  const std::string& label) {
    if (poses.empty()) return;
    std::vector<Eigen::Vector2d> points;
    for (const geometry::Pose2& r : poses) points.push_back(ToThesisXZ({r.x, r.y, 0.0}));
    p.Colour(colour, 0.8);
    p.Width(1.5);
    p.Dash(dash);
    p.Polyline(points, false);
    p.Stroke();
    p.Dash(0);
    for (const Eigen::Vector2d& q : points) p.Circle(q, 2.0, true);
    legend.Row(label, [&](const Eigen::Vector2d& at) {
      p.Colour(colour, 0.8);
      p.Width(1.5);
      p.Dash(dash);
      p.PageLine(at + Eigen::Vector2d(-10, 0), at + Eigen::Vector2d(10, 0));
      p.Dash(0);
    });
  };
  draw(overlay.trajectory, kInitial, 5.0, "robot poses (estimated)");
  draw(overlay.true_trajectory, kTruth, 0.0, "robot poses (true)");
}

void DrawTruth(Painter& p, Legend& legend, const PictureOverlay& overlay) {
  if (overlay.truth.empty()) return;
  p.Colour(kTruth);
  p.Width(2.0);
  for (const MapMarker& m : overlay.truth) p.Cross(FaceOf(m).centre, 6.0);
  legend.Row("true marker position", [&](const Eigen::Vector2d& at) {
    p.Colour(kTruth);
    p.Width(2.0);
    PageCross(p, at, 6.0);
  });
}

// The plot's bounds: everything drawn, padded, and never thinner than 1 m.
Plot PlotFor(int width_px, const std::vector<const std::vector<MapMarker>*>& layers,
             const PictureOverlay& overlay, double pad) {
  Eigen::Vector2d lo = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector2d hi = -lo;
  auto add = [&](const Eigen::Vector2d& q) {
    lo = lo.cwiseMin(q);
    hi = hi.cwiseMax(q);
  };
  for (const auto* layer : layers) {
    for (const MapMarker& m : *layer) add(FaceOf(m).centre);
  }
  for (const MapMarker& m : overlay.truth) add(FaceOf(m).centre);
  for (const auto* poses : {&overlay.trajectory, &overlay.true_trajectory}) {
    for (const geometry::Pose2& r : *poses) add(ToThesisXZ({r.x, r.y, 0.0}));
  }
  if (!std::isfinite(lo.x())) lo = hi = Eigen::Vector2d::Zero();
  lo.array() -= pad;
  hi.array() += pad;
  for (int i = 0; i < 2; ++i) {
    const double grow = std::max(0.0, 1.0 - (hi[i] - lo[i])) / 2.0;
    lo[i] -= grow;
    hi[i] += grow;
  }
  return Plot(width_px, lo, hi);
}

// Runs `draw` on a white PNG and an SVG page of the plot's size and writes both atomically.
void Render(const Plot& plot, const std::function<void(Painter&)>& draw,
            const std::filesystem::path& png, const std::filesystem::path& svg) {
  auto paint = [&](cairo_surface_t* surface) {
    cairo_t* cr = cairo_create(surface);
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_paint(cr);
    cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
    Painter painter(cr, plot);
    draw(painter);
    cairo_destroy(cr);
  };
  if (!png.empty()) {
    cairo_surface_t* surface =
        cairo_image_surface_create(CAIRO_FORMAT_RGB24, plot.width(), plot.height());
    paint(surface);
    // Encoded fast (cairo's own PNG writer has no choice: a tenth of a simulated run went into
    // compressing pictures).
    const std::string bytes = io::CairoImagePng(surface);
    cairo_surface_destroy(surface);
    io::WriteFileAtomically(png, bytes);
  }
  if (!svg.empty()) {
    std::string bytes;
    cairo_surface_t* surface = cairo_svg_surface_create_for_stream(io::AppendToString, &bytes,
                                                                   plot.width(), plot.height());
    paint(surface);
    cairo_surface_finish(surface);
    cairo_surface_destroy(surface);
    io::WriteFileAtomically(svg, bytes);
  }
}

}  // namespace

std::vector<ObstacleBox> ObstacleBoxes(const std::vector<MapMarker>& markers, double side_m) {
  struct Group {
    Eigen::Vector2d centre_sum = Eigen::Vector2d::Zero();
    Eigen::Vector2d quadrupled_heading_sum = Eigen::Vector2d::Zero();
    int n = 0;
    Eigen::Vector2d Centre() const { return centre_sum / n; }
  };
  std::vector<Group> groups;
  for (const MapMarker& m : markers) {
    if (m.id == 1) continue;
    const Face f = FaceOf(m);
    const Eigen::Vector2d centre = f.centre - side_m / 2 * f.facing;
    // Four times the heading: the four faces' headings become one direction.
    const double heading4 = 4.0 * std::atan2(f.along.y(), f.along.x());
    auto group = std::find_if(groups.begin(), groups.end(), [&](const Group& g) {
      return (g.Centre() - centre).norm() < side_m / 2;
    });
    if (group == groups.end()) group = groups.insert(groups.end(), Group{});
    group->centre_sum += centre;
    group->quadrupled_heading_sum += Eigen::Vector2d(std::cos(heading4), std::sin(heading4));
    ++group->n;
  }
  std::vector<ObstacleBox> boxes;
  for (const Group& g : groups) {
    const double heading =
        std::atan2(g.quadrupled_heading_sum.y(), g.quadrupled_heading_sum.x()) / 4.0;
    boxes.push_back({g.Centre(), {std::cos(heading), std::sin(heading)}, g.n});
  }
  return boxes;
}

void WriteComparisonPicture(const std::vector<MapMarker>& initial,
                            const std::vector<MapMarker>& optimised, const PictureOverlay& overlay,
                            const PictureOptions& options, const std::filesystem::path& png,
                            const std::filesystem::path& svg) {
  assert(options.IsValid(nullptr));
  const Plot plot = PlotFor(options.width_px, {&initial, &optimised}, overlay, 0.15);
  Render(
      plot,
      [&](Painter& p) {
        DrawFrame(p, options.title.empty() ? "Map as built against optimised (thesis Fig. 4.2)"
                                           : options.title);
        Legend legend(p);
        DrawTrajectories(p, legend, overlay);
        DrawTruth(p, legend, overlay);
        // The correction each optimisation made, as a thin line from the built position.
        p.Colour({0.5, 0.5, 0.5});
        p.Width(1.0);
        for (const MapMarker& a : initial) {
          for (const MapMarker& b : optimised) {
            if (a.key == b.key) p.Line(FaceOf(a).centre, FaceOf(b).centre);
          }
        }
        for (const MapMarker& m : initial) DrawMarker(p, m, kInitial, false, false);
        for (const MapMarker& m : optimised) DrawMarker(p, m, kOptimised, true, true);
        legend.Row("marker as built (running mean)", [&](const Eigen::Vector2d& at) {
          p.Colour(kInitial);
          p.Width(1.5);
          PageCircle(p, at, 4.0, false);
        });
        legend.Row("marker optimised (label: node)", [&](const Eigen::Vector2d& at) {
          p.Colour(kOptimised);
          PageCircle(p, at, 4.0, true);
        });
        legend.Row("face and facing direction", [&](const Eigen::Vector2d& at) {
          p.Colour(kText);
          p.Width(3.0);
          p.PageLine(at + Eigen::Vector2d(-8, 0), at + Eigen::Vector2d(8, 0));
          p.Width(1.5);
          p.PageLine(at, at + Eigen::Vector2d(0, 7));
        });
      },
      png, svg);
}

void WriteFinalMapPicture(const std::vector<MapMarker>& markers, const PictureOverlay& overlay,
                          const PictureOptions& options, const std::filesystem::path& png,
                          const std::filesystem::path& svg) {
  assert(options.IsValid(nullptr));
  const Plot plot = PlotFor(options.width_px, {&markers}, overlay,
                            std::max(options.wall_line_m / 2, options.box_side_m) + 0.05);
  Render(
      plot,
      [&](Painter& p) {
        DrawFrame(p, options.title.empty() ? "Final map (thesis Fig. 4.3)" : options.title);
        Legend legend(p);
        // Bounds from the markers' min/max (the thesis's map extent).
        if (!markers.empty()) {
          Eigen::Vector2d lo = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity());
          Eigen::Vector2d hi = -lo;
          for (const MapMarker& m : markers) {
            lo = lo.cwiseMin(FaceOf(m).centre);
            hi = hi.cwiseMax(FaceOf(m).centre);
          }
          p.Colour({0.4, 0.4, 0.4});
          p.Width(1.2);
          p.Dash(6.0);
          p.Polyline({lo, {hi.x(), lo.y()}, hi, {lo.x(), hi.y()}}, true);
          p.Stroke();
          p.Dash(0);
          const Eigen::Vector2d size = hi - lo;
          p.Colour(kText);
          p.Text({lo.x(), lo.y()}, {4, 18}, "extent " + Cm(size.x()) + " x " + Cm(size.y()) + " cm",
                 13);
          legend.Row("bounds (marker min/max)", [&](const Eigen::Vector2d& at) {
            p.Colour({0.4, 0.4, 0.4});
            p.Width(1.2);
            p.Dash(6.0);
            p.PageLine(at + Eigen::Vector2d(-10, 0), at + Eigen::Vector2d(10, 0));
            p.Dash(0);
          });
        }
        for (const MapMarker& m : markers) {
          if (m.id != 1) continue;
          const Face f = FaceOf(m);
          p.Colour(kWall);
          p.Width(4.0);
          p.Line(f.centre - options.wall_line_m / 2 * f.along,
                 f.centre + options.wall_line_m / 2 * f.along);
        }
        for (const ObstacleBox& box : ObstacleBoxes(markers, options.box_side_m)) {
          const double h = options.box_side_m / 2;
          const Eigen::Vector2d a = h * box.axis, b(-a.y(), a.x());
          const Eigen::Vector2d& c = box.centre;
          p.Polyline({c + a + b, c + a - b, c - a - b, c - a + b}, true);
          p.Colour(kBox, 0.35);
          p.FillPreserve();
          p.Colour(kBox);
          p.Width(2.0);
          p.Stroke();
        }
        legend.Row("wall (along a wall marker)", [&](const Eigen::Vector2d& at) {
          p.Colour(kWall);
          p.Width(4.0);
          p.PageLine(at + Eigen::Vector2d(-10, 0), at + Eigen::Vector2d(10, 0));
        });
        legend.Row("obstacle box (known size)", [&](const Eigen::Vector2d& at) {
          cairo_rectangle(p.cr(), at.x() - 7, at.y() - 7, 14, 14);
          p.Colour(kBox, 0.35);
          cairo_fill_preserve(p.cr());
          p.Colour(kBox);
          p.Width(2.0);
          p.Stroke();
        });
        DrawTrajectories(p, legend, overlay);
        DrawTruth(p, legend, overlay);
        for (const MapMarker& m : markers) DrawMarker(p, m, kOptimised, true, true);
        legend.Row("marker (label: node)", [&](const Eigen::Vector2d& at) {
          p.Colour(kOptimised);
          PageCircle(p, at, 4.0, true);
        });
      },
      png, svg);
}

}  // namespace otslam::map
