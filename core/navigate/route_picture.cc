#include "core/navigate/route_picture.h"

#include <cairo.h>

#include <cmath>
#include <string>

#include "core/io/atomic_file.h"
#include "core/io/cairo_image.h"
#include "core/map/frames.h"

namespace otslam::navigate {
void WriteRoutePicture(const OccupancyGrid& grid, const RoutePicture& picture,
                       const std::filesystem::path& png) {
  const double scale = picture.pixels_per_metre;
  const double cell = grid.options().cell_m;
  const int top = 40, bottom = 40;
  const int width = static_cast<int>(std::ceil(grid.width() * cell * scale));
  const int plot_h = static_cast<int>(std::ceil(grid.height() * cell * scale));
  cairo_surface_t* surface =
      cairo_image_surface_create(CAIRO_FORMAT_RGB24, width, plot_h + top + bottom);
  cairo_t* cr = cairo_create(surface);
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  const Eigen::Vector2d origin = grid.origin();
  const auto px = [&](const Eigen::Vector2d& p) {
    return Eigen::Vector2d((p.x() - origin.x()) * scale,
                           top + plot_h - (p.y() - origin.y()) * scale);
  };
  // The grid: occupied black, unsafe for the robot's centre grey.
  const double side = cell * scale;
  for (int j = 0; j < grid.height(); ++j) {
    for (int i = 0; i < grid.width(); ++i) {
      if (grid.Occupied(i, j)) {
        cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
      } else if (!grid.Safe(i, j)) {
        cairo_set_source_rgb(cr, 0.85, 0.85, 0.85);
      } else {
        continue;
      }
      const Eigen::Vector2d c = px(grid.CentreOf(i, j));
      cairo_rectangle(cr, c.x() - side / 2, c.y() - side / 2, side + 0.5, side + 0.5);
      cairo_fill(cr);
    }
  }
  const auto polyline = [&](const std::vector<Eigen::Vector2d>& points) {
    for (size_t k = 0; k < points.size(); ++k) {
      const Eigen::Vector2d p = px(points[k]);
      if (k == 0) {
        cairo_move_to(cr, p.x(), p.y());
      } else {
        cairo_line_to(cr, p.x(), p.y());
      }
    }
    cairo_stroke(cr);
  };
  const auto dot = [&](const Eigen::Vector2d& at, double r) {
    const Eigen::Vector2d p = px(at);
    cairo_arc(cr, p.x(), p.y(), r, 0, 2 * M_PI);
    cairo_fill(cr);
  };
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  // Markers: a short bar along the face and its ID.
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_BOLD);
  cairo_set_font_size(cr, 13);
  for (const MapMarkerPose& m : picture.markers) {
    const double yaw = map::MarkerFacingYaw(m.T_map_marker);
    const Eigen::Vector2d c = m.T_map_marker.translation().head<2>();
    const Eigen::Vector2d along(-std::sin(yaw), std::cos(yaw));
    cairo_set_source_rgb(cr, 0.75, 0.1, 0.6);
    cairo_set_line_width(cr, 5);
    polyline({c - 0.05 * along, c + 0.05 * along});
    const Eigen::Vector2d label = px(c + 0.07 * Eigen::Vector2d(std::cos(yaw), std::sin(yaw)));
    const std::string id = std::to_string(m.id);
    cairo_move_to(cr, label.x() - 4, label.y() + 5);
    cairo_show_text(cr, id.c_str());
  }
  // Plans.
  for (size_t k = 0; k < picture.paths.size(); ++k) {
    cairo_set_source_rgb(cr, 0.15, 0.35, 0.85);
    cairo_set_line_width(cr, 2);
    const double dash[] = {8, 6};
    cairo_set_dash(cr, dash, k == 0 ? 0 : 2, 0);
    polyline(picture.paths[k]);
    cairo_set_dash(cr, dash, 0, 0);
    if (k < picture.waypoints.size()) {
      for (const Eigen::Vector2d& w : picture.waypoints[k]) dot(w, 5);
    }
  }
  // Trajectories.
  if (!picture.truth.empty()) {
    std::vector<Eigen::Vector2d> points;
    for (const geometry::Pose2& p : picture.truth) points.emplace_back(p.x, p.y);
    cairo_set_source_rgb(cr, 0.1, 0.6, 0.2);
    cairo_set_line_width(cr, 2.5);
    polyline(points);
  }
  cairo_set_source_rgb(cr, 0.95, 0.5, 0.05);
  for (const geometry::Pose2& p : picture.estimated) {
    dot({p.x, p.y}, 3.5);
    cairo_set_line_width(cr, 1.5);
    polyline({{p.x, p.y}, {p.x + 0.05 * std::cos(p.yaw), p.y + 0.05 * std::sin(p.yaw)}});
  }
  if (!picture.estimated.empty()) {
    cairo_set_source_rgb(cr, 0.0, 0.0, 0.0);
    dot({picture.estimated.front().x, picture.estimated.front().y}, 6);
  }
  if (picture.goal) {
    const Eigen::Vector2d g = px(*picture.goal);
    cairo_set_source_rgb(cr, 0.85, 0.1, 0.1);
    cairo_set_line_width(cr, 3);
    cairo_move_to(cr, g.x() - 8, g.y() - 8);
    cairo_line_to(cr, g.x() + 8, g.y() + 8);
    cairo_move_to(cr, g.x() + 8, g.y() - 8);
    cairo_line_to(cr, g.x() - 8, g.y() + 8);
    cairo_stroke(cr);
    cairo_arc(cr, g.x(), g.y(), 0.10 * scale, 0, 2 * M_PI);  // Algorithm 1's 10 cm
    cairo_set_line_width(cr, 1);
    cairo_stroke(cr);
  }
  // Title and legend.
  cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
  cairo_set_font_size(cr, 16);
  cairo_move_to(cr, 10, 26);
  cairo_show_text(cr, picture.title.c_str());
  cairo_set_font_size(cr, 12);
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_move_to(cr, 10, top + plot_h + 16);
  cairo_show_text(cr,
                  "map frame | black: walls, boxes | grey: too close for the robot's centre | "
                  "blue: plan, waypoints (dashed: replanned)");
  cairo_move_to(cr, 10, top + plot_h + 31);
  cairo_show_text(cr, "orange: stops as estimated | green: true path | red: goal, 10 cm circle");
  cairo_destroy(cr);
  const std::string bytes = io::CairoImagePng(surface);
  cairo_surface_destroy(surface);
  io::WriteFileAtomically(png, bytes);
}

}  // namespace otslam::navigate
