#include "sim/top_down.h"

#include <cmath>
#include <cstdio>
#include <opencv2/imgproc.hpp>

namespace otslam::sim {
namespace {

constexpr int kShift = 4;  // sub-pixel bits for OpenCV drawing

// One colour per marker ID (BGR), also used in the legend.
cv::Scalar IdColour(int id) {
  switch (id) {
    case 1:
      return {180, 90, 20};  // blue: wall markers
    case 2:
      return {40, 40, 210};  // red
    case 3:
      return {40, 150, 40};  // green
    default:
      return {170, 40, 170};  // magenta
  }
}

class Canvas {
 public:
  Canvas(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi, double ppm)
      : lo_(lo), hi_(hi), ppm_(ppm) {
    image_ = cv::Mat(static_cast<int>(std::ceil((hi.y() - lo.y()) * ppm)),
                     static_cast<int>(std::ceil((hi.x() - lo.x()) * ppm)), CV_8UC3,
                     cv::Scalar(250, 250, 250));
  }
  cv::Mat& image() { return image_; }
  double ppm() const { return ppm_; }

  cv::Point Fixed(const Eigen::Vector2d& p) const {
    return {static_cast<int>(std::lround((p.x() - lo_.x()) * ppm_ * (1 << kShift))),
            static_cast<int>(std::lround((hi_.y() - p.y()) * ppm_ * (1 << kShift)))};
  }
  cv::Point Pixel(const Eigen::Vector2d& p) const {
    const cv::Point f = Fixed(p);
    return {f.x >> kShift, f.y >> kShift};
  }
  void Polygon(const std::vector<Eigen::Vector2d>& points, const cv::Scalar& colour) {
    std::vector<cv::Point> fixed;
    for (const auto& p : points) fixed.push_back(Fixed(p));
    cv::fillPoly(image_, std::vector<std::vector<cv::Point>>{fixed}, colour, cv::LINE_AA, kShift);
  }
  void Line(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const cv::Scalar& colour,
            int thickness) {
    cv::line(image_, Fixed(a), Fixed(b), colour, thickness, cv::LINE_AA, kShift);
  }
  void Arrow(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const cv::Scalar& colour,
             int thickness) {
    cv::arrowedLine(image_, Fixed(a), Fixed(b), colour, thickness, cv::LINE_AA, kShift, 0.3);
  }
  // Text centred on `p`.
  void Text(const std::string& text, const Eigen::Vector2d& p, double scale,
            const cv::Scalar& colour) {
    int baseline = 0;
    const cv::Size size = cv::getTextSize(text, cv::FONT_HERSHEY_SIMPLEX, scale, 1, &baseline);
    const cv::Point c = Pixel(p);
    cv::putText(image_, text, {c.x - size.width / 2, c.y + size.height / 2},
                cv::FONT_HERSHEY_SIMPLEX, scale, colour, 1, cv::LINE_AA);
  }

 private:
  Eigen::Vector2d lo_, hi_;
  double ppm_;
  cv::Mat image_;
};

std::string Metres(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", v);
  return text;
}

}  // namespace

cv::Mat DrawTopDown(const World& world, double pixels_per_metre) {
  const auto& inner = world.walls.polygon;
  Eigen::Vector2d lo = inner[0], hi = inner[0];
  for (const auto& p : inner) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const double margin = 0.25;  // metres around the walls, for labels and the scale bar
  Canvas canvas(lo - Eigen::Vector2d::Constant(margin), hi + Eigen::Vector2d::Constant(margin),
                pixels_per_metre);
  const double px = 1.0 / pixels_per_metre;  // one pixel in metres
  const double font = std::clamp(pixels_per_metre / 500.0, 0.35, 0.8);

  // Walls as a thick band, then the floor, then the grid on the floor.
  canvas.Polygon(inner, cv::Scalar(70, 100, 130));
  for (size_t i = 0; i < inner.size(); ++i) {
    canvas.Line(inner[i], inner[(i + 1) % inner.size()], cv::Scalar(40, 70, 110),
                std::max(2, static_cast<int>(std::lround(2 * world.walls.thickness_m / px))));
  }
  canvas.Polygon(inner, cv::Scalar(222, 232, 238));
  // The grid, drawn on a copy and kept only on the floor.
  cv::Mat floor_mask = cv::Mat::zeros(canvas.image().size(), CV_8U);
  {
    std::vector<cv::Point> fixed;
    for (const auto& p : inner) fixed.push_back(canvas.Fixed(p));
    cv::fillPoly(floor_mask, std::vector<std::vector<cv::Point>>{fixed}, cv::Scalar(255),
                 cv::LINE_8, kShift);
  }
  const cv::Mat before_grid = canvas.image().clone();
  for (int pass = 0; pass < 2; ++pass) {  // 10 cm lines, then the half-metre ones over them
    const double step = pass == 0 ? 0.1 : 0.5;
    const cv::Scalar colour = pass == 0 ? cv::Scalar(205, 210, 212) : cv::Scalar(160, 165, 170);
    for (double x = std::ceil(lo.x() / step) * step; x <= hi.x() + 1e-9; x += step) {
      canvas.Line({x, lo.y()}, {x, hi.y()}, colour, 1);
    }
    for (double y = std::ceil(lo.y() / step) * step; y <= hi.y() + 1e-9; y += step) {
      canvas.Line({lo.x(), y}, {hi.x(), y}, colour, 1);
    }
  }
  before_grid.copyTo(canvas.image(), ~floor_mask);
  // Grid labels along the bottom and the left, every half metre.
  for (double x = std::ceil(lo.x() / 0.5) * 0.5; x <= hi.x() + 1e-9; x += 0.5) {
    canvas.Text(Metres(x), {x, lo.y() - 0.06}, font, cv::Scalar(90, 90, 90));
  }
  for (double y = std::ceil(lo.y() / 0.5) * 0.5; y <= hi.y() + 1e-9; y += 0.5) {
    canvas.Text(Metres(y), {lo.x() - 0.09, y}, font, cv::Scalar(90, 90, 90));
  }
  // Boxes with their names.
  for (const Box& box : world.boxes) {
    const auto c = box.Footprint();
    const std::vector<Eigen::Vector2d> outline(c.begin(), c.end());
    canvas.Polygon(outline, cv::Scalar(110, 160, 200));
    for (int k = 0; k < 4; ++k) canvas.Line(c[k], c[(k + 1) % 4], cv::Scalar(50, 90, 130), 2);
    double top = -INFINITY;  // the name goes just above the footprint
    for (const auto& corner : c) top = std::max(top, corner.y());
    canvas.Text(box.name, {box.pose.x, top + 0.04}, font, cv::Scalar(30, 50, 70));
  }
  // Markers: a bar as wide as the black square on the face, an arrow the way it faces, a label.
  for (const PlacedMarker& m : world.markers) {
    const Eigen::Vector3d centre = m.T_world_marker.translation();
    const Eigen::Vector2d c = centre.head<2>();
    const Eigen::Vector2d facing = -m.T_world_marker.linear().col(2).head<2>().normalized();
    const Eigen::Vector2d across(-facing.y(), facing.x());
    const cv::Scalar colour = IdColour(m.id);
    canvas.Line(c - across * m.side_m / 2, c + across * m.side_m / 2, colour,
                std::max(3, static_cast<int>(std::lround(0.012 / px))));
    canvas.Arrow(c + facing * 0.01, c + facing * 0.09, colour, 2);
    const std::string label = m.name.empty() ? std::to_string(m.id) : m.name;
    canvas.Text(label, c + facing * 0.14, font, colour);
  }
  // World axes at the origin, and a half-metre scale bar below the floor.
  canvas.Arrow({0, 0}, {0.2, 0}, cv::Scalar(0, 0, 220), 2);
  canvas.Arrow({0, 0}, {0, 0.2}, cv::Scalar(0, 160, 0), 2);
  canvas.Text("x", {0.23, -0.03}, font, cv::Scalar(0, 0, 220));
  canvas.Text("y", {-0.03, 0.23}, font, cv::Scalar(0, 160, 0));
  const Eigen::Vector2d bar(hi.x() - 0.5, lo.y() - 0.16);
  canvas.Line(bar, bar + Eigen::Vector2d(0.5, 0), cv::Scalar(0, 0, 0), 3);
  canvas.Text("0.5 m", bar - Eigen::Vector2d(0.15, 0), font, cv::Scalar(0, 0, 0));
  // Title and legend along the top.
  canvas.Text(world.name + "   markers: ID 1 blue, 2 red, 3 green, 4 magenta",
              {(lo.x() + hi.x()) / 2, hi.y() + 0.15}, font, cv::Scalar(40, 40, 40));
  return canvas.image();
}

}  // namespace otslam::sim
