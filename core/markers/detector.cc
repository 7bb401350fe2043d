#include "core/markers/detector.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "core/markers/edge_lines.h"
#include "core/markers/local_threshold.h"
#include "core/markers/order_type.h"

namespace otslam::markers {
namespace {

using Clock = std::chrono::steady_clock;

double MsSince(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

// A dark quadrilateral with a light hole, in full-resolution pixels, before refinement.
struct Candidate {
  std::array<Eigen::Vector2d, 4> corners;  // cyclic order, dark inside on the left
  bool dark_on_left = true;
  Eigen::Vector2d centre_vertex, a, b;  // the hole's vertices: at the centre, then the two others
};

Eigen::Vector2d ToFullResolution(const cv::Point& p, int decimate) {
  return {(p.x + 0.5) * decimate - 0.5, (p.y + 0.5) * decimate - 0.5};
}

double Cross(const Eigen::Vector2d& u, const Eigen::Vector2d& v) {
  return u.x() * v.y() - u.y() * v.x();
}

// Screen "left" of a -> b (x right, y down) is where Cross(b - a, p - a) < 0.
bool LeftOf(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& p) {
  return Cross(b - a, p - a) < 0.0;
}

std::optional<Eigen::Vector2d> DiagonalCrossing(const std::array<Eigen::Vector2d, 4>& q) {
  const Eigen::Vector2d d1 = q[2] - q[0], d2 = q[3] - q[1];
  const double det = Cross(d1, d2);
  if (std::abs(det) < 1e-12) return std::nullopt;
  return q[0] + d1 * (Cross(q[1] - q[0], d2) / det);
}

bool Inside(const cv::Mat& image, const Eigen::Vector2d& p, double border) {
  return p.x() >= border && p.y() >= border && p.x() <= image.cols - 1 - border &&
         p.y() <= image.rows - 1 - border;
}

// Interior angle at vertex v between the directions to p and q, radians.
double Angle(const Eigen::Vector2d& v, const Eigen::Vector2d& p, const Eigen::Vector2d& q) {
  const Eigen::Vector2d u = (p - v).normalized(), w = (q - v).normalized();
  return std::acos(std::clamp(u.dot(w), -1.0, 1.0));
}

std::vector<Candidate> FindCandidates(const std::vector<std::vector<cv::Point>>& contours,
                                      const std::vector<cv::Vec4i>& hierarchy, const cv::Mat& image,
                                      const DetectorOptions& options) {
  const int dec = options.decimate;
  const double min_side = options.min_side_px / dec;
  std::vector<Candidate> out;
  std::vector<cv::Point> quad;
  for (size_t i = 0; i < contours.size(); ++i) {
    if (hierarchy[i][3] >= 0 || hierarchy[i][2] < 0) continue;  // outer boundaries with a hole
    const double perimeter = cv::arcLength(contours[i], true);
    if (perimeter < 4.0 * min_side) continue;
    cv::approxPolyDP(contours[i], quad, 0.06 * perimeter, true);
    if (quad.size() != 4 || !cv::isContourConvex(quad)) continue;
    const double area = std::abs(cv::contourArea(quad));
    if (area < min_side * min_side) continue;
    Candidate c;
    bool inside = true;
    for (int k = 0; k < 4; ++k) {
      c.corners[k] = ToFullResolution(quad[k], dec);
      inside = inside && Inside(image, c.corners[k], options.border_px);
    }
    if (!inside) continue;
    c.dark_on_left = LeftOf(c.corners[0], c.corners[1], c.corners[2]);
    // The largest hole is the triangle's candidate.
    int hole = -1;
    double hole_area = 0.0;
    for (int j = hierarchy[i][2]; j >= 0; j = hierarchy[j][0]) {
      const double a = std::abs(cv::contourArea(contours[j]));
      if (a > hole_area) {
        hole_area = a;
        hole = j;
      }
    }
    if (hole < 0 || hole_area > 0.25 * area || contours[hole].size() < 3) continue;
    const std::optional<Eigen::Vector2d> centre = DiagonalCrossing(c.corners);
    if (!centre) continue;
    const double side = std::sqrt(area) * dec;
    // Coarse triangle: the hole point nearest the centre, the one farthest from it, and the one
    // farthest from the line through those two.
    std::vector<Eigen::Vector2d> hole_points;
    for (const cv::Point& p : contours[hole]) hole_points.push_back(ToFullResolution(p, dec));
    auto nearest = std::min_element(hole_points.begin(), hole_points.end(), [&](auto& p, auto& q) {
      return (p - *centre).squaredNorm() < (q - *centre).squaredNorm();
    });
    c.centre_vertex = *nearest;
    if ((c.centre_vertex - *centre).norm() > 0.25 * side) continue;
    c.a = *std::max_element(hole_points.begin(), hole_points.end(), [&](auto& p, auto& q) {
      return (p - c.centre_vertex).squaredNorm() < (q - c.centre_vertex).squaredNorm();
    });
    const Eigen::Vector2d axis = c.a - c.centre_vertex;
    c.b = *std::max_element(hole_points.begin(), hole_points.end(), [&](auto& p, auto& q) {
      return std::abs(Cross(axis, p - c.centre_vertex)) <
             std::abs(Cross(axis, q - c.centre_vertex));
    });
    if (std::abs(Cross(axis, c.b - c.centre_vertex)) < 1.0) continue;  // no triangle
    out.push_back(c);
  }
  return out;
}

// Six refined points: the square's corners in the candidate's cyclic order, then the triangle's
// two label vertices; in undistorted normalised coordinates.
struct RefinedMarker {
  std::array<Eigen::Vector2d, 4> corners;
  Eigen::Vector2d a, b;
  double side_px = 0.0;
};

// Refines a polygon's sides (vertices in cyclic order, the dark side given) and intersects them.
template <size_t N>
std::optional<std::array<EdgeLine, N>> FitPolygonSides(const cv::Mat& grey,
                                                       const UndistortionGrid& grid,
                                                       const std::array<Eigen::Vector2d, N>& v,
                                                       bool dark_on_left, double slack_px,
                                                       const EdgeFitOptions& edge) {
  std::array<EdgeLine, N> lines;
  for (size_t k = 0; k < N; ++k) {
    const Eigen::Vector2d& p = v[k];
    const Eigen::Vector2d& q = v[(k + 1) % N];
    // Clear of the neighbouring sides: a profile of half-length w at distance d from a vertex of
    // angle theta stays off the other side when d sin(theta) > w + 1.
    auto margin = [&](const Eigen::Vector2d& at, const Eigen::Vector2d& other_end,
                      const Eigen::Vector2d& neighbour) {
      const double theta = std::min(Angle(at, other_end, neighbour), M_PI / 2);
      return std::min((edge.search_px + 1.0) / std::max(std::sin(theta), 0.2) + slack_px,
                      0.4 * (q - p).norm());
    };
    const double margin_p = margin(p, q, v[(k + N - 1) % N]);
    const double margin_q = margin(q, p, v[(k + 2) % N]);
    const auto line = FitEdgeLine(grey, grid, p, q, dark_on_left, margin_p, margin_q, edge);
    if (!line) return std::nullopt;
    lines[k] = *line;
  }
  return lines;
}

std::optional<RefinedMarker> Refine(const cv::Mat& grey, const UndistortionGrid& grid,
                                    const Candidate& c, const DetectorOptions& options) {
  EdgeFitOptions edge;
  edge.search_px = options.edge_search_px;
  const double slack = 0.5 * options.decimate;
  const auto square = FitPolygonSides(grey, grid, c.corners, c.dark_on_left, slack, edge);
  if (!square) return std::nullopt;
  // The triangle is light inside: its outside (dark) is on the left when its interior is not.
  const std::array<Eigen::Vector2d, 3> tri = {c.centre_vertex, c.a, c.b};
  const bool interior_left = LeftOf(tri[0], tri[1], tri[2]);
  const auto triangle = FitPolygonSides(grey, grid, tri, !interior_left, slack, edge);
  if (!triangle) return std::nullopt;

  RefinedMarker out;
  for (int k = 0; k < 4; ++k) {
    const auto corner = Intersect((*square)[(k + 3) % 4], (*square)[k]);
    if (!corner) return std::nullopt;
    out.corners[k] = *corner;
  }
  const auto a = Intersect((*triangle)[0], (*triangle)[1]);
  const auto b = Intersect((*triangle)[1], (*triangle)[2]);
  const auto centre_vertex = Intersect((*triangle)[2], (*triangle)[0]);
  const auto centre = DiagonalCrossing(out.corners);
  if (!a || !b || !centre_vertex || !centre) return std::nullopt;
  out.a = *a;
  out.b = *b;
  // Sizes in pixels from the normalised coordinates.
  const double fx = grid.camera().fx;
  double perimeter = 0.0;
  for (int k = 0; k < 4; ++k) perimeter += (out.corners[(k + 1) % 4] - out.corners[k]).norm();
  out.side_px = perimeter / 4.0 * fx;
  if ((*centre_vertex - *centre).norm() * fx > options.max_centre_offset * out.side_px + 1.0) {
    return std::nullopt;
  }
  // The triangle must lie inside the square.
  for (const Eigen::Vector2d& p : {out.a, out.b}) {
    for (int k = 0; k < 4; ++k) {
      const Eigen::Vector2d& u = out.corners[k];
      const Eigen::Vector2d& w = out.corners[(k + 1) % 4];
      const Eigen::Vector2d& opposite = out.corners[(k + 2) % 4];
      if ((Cross(w - u, p - u) > 0.0) != (Cross(w - u, opposite - u) > 0.0)) return std::nullopt;
    }
  }
  return out;
}

}  // namespace

double DetectorOptions::SideForId(int id) const {
  const auto it = marker_side_m_by_id.find(id);
  return it == marker_side_m_by_id.end() ? marker_side_m : it->second;
}

bool DetectorOptions::IsValid(std::string* error) const {
  auto fail = [&](const std::string& why) {
    if (error) *error = why;
    return false;
  };
  if (decimate < 1 || decimate > 8) return fail("decimate must be 1..8");
  if (tile_px < 2 || tile_px > 64) return fail("tile_px must be 2..64");
  if (min_contrast < 1 || min_contrast > 255) return fail("min_contrast must be 1..255");
  if (!(min_side_px >= 4.0)) return fail("min_side_px must be at least 4");
  if (!(border_px >= 1.0)) return fail("border_px must be at least 1");
  if (!(max_centre_offset > 0.0 && max_centre_offset <= 0.5)) {
    return fail("max_centre_offset must be in (0, 0.5]");
  }
  if (!(edge_search_px >= 1.0 && edge_search_px <= 8.0)) return fail("edge_search_px must be 1..8");
  if (!(max_fit_rms_px > 0.0)) return fail("max_fit_rms_px must be positive");
  if (!(marker_side_m > 0.0 && std::isfinite(marker_side_m))) {
    return fail("marker_side_m must be a positive length in metres");
  }
  for (const auto& [id, side] : marker_side_m_by_id) {
    if (id < 1 || id > kUnknownMarkerId) return fail("marker_side_m_by_id: IDs are 1..5");
    if (!(side > 0.0 && std::isfinite(side))) {
      return fail("marker_side_m_by_id: sides must be positive lengths in metres");
    }
  }
  std::string why;
  if (!pose.IsValid(&why)) return fail("pose: " + why);
  return true;
}

DetectorOptions DefaultDetectorOptions() { return DetectorOptions{}; }

double DetectorStageTimes::TotalMs() const {
  double total = 0.0;
  for (const auto& [name, ms] : Stages()) total += ms;
  return total;
}

std::vector<std::pair<std::string, double>> DetectorStageTimes::Stages() const {
  return {{"grey", grey_ms},         {"decimate", decimate_ms}, {"threshold", threshold_ms},
          {"contours", contours_ms}, {"quads", quads_ms},       {"refine", refine_ms},
          {"identify", identify_ms}, {"pose", pose_ms}};
}

std::vector<MarkerDetection> DetectMarkers(const cv::Mat& image, const camera::CameraModel& camera,
                                           const DetectorOptions& options,
                                           DetectorStageTimes* times) {
  std::string why;
  if (!options.IsValid(&why)) throw std::invalid_argument("DetectorOptions: " + why);
  if (image.type() != CV_8UC1 && image.type() != CV_8UC3) {
    throw std::invalid_argument("DetectMarkers: expected an 8-bit grey or BGR image");
  }
  if (image.cols < 16 || image.rows < 16) {
    throw std::invalid_argument("DetectMarkers: image smaller than 16x16");
  }
  camera::CameraModel cam = camera;
  if (image.cols != camera.width || image.rows != camera.height) {
    const double a = static_cast<double>(image.cols) * camera.height;
    const double b = static_cast<double>(image.rows) * camera.width;
    if (std::abs(a - b) > 0.01 * b) {
      throw std::invalid_argument(
          "DetectMarkers: image " + std::to_string(image.cols) + "x" + std::to_string(image.rows) +
          " has another aspect ratio than the camera model's " + std::to_string(camera.width) +
          "x" + std::to_string(camera.height));
    }
    cam = camera.ScaledTo(image.cols, image.rows);
  }
  DetectorStageTimes local;
  DetectorStageTimes& t = times ? *times : local;
  t = DetectorStageTimes{};

  auto start = Clock::now();
  cv::Mat grey;
  if (image.channels() == 3) {
    cv::cvtColor(image, grey, cv::COLOR_BGR2GRAY);
  } else {
    grey = image;
  }
  t.grey_ms = MsSince(start);

  start = Clock::now();
  cv::Mat search = grey;
  if (options.decimate > 1) {
    cv::resize(grey, search, cv::Size(grey.cols / options.decimate, grey.rows / options.decimate),
               0, 0, cv::INTER_AREA);
  }
  t.decimate_ms = MsSince(start);

  start = Clock::now();
  const cv::Mat dark = ThresholdDark(search, {options.tile_px, options.min_contrast});
  t.threshold_ms = MsSince(start);

  start = Clock::now();
  std::vector<std::vector<cv::Point>> contours;
  std::vector<cv::Vec4i> hierarchy;
  cv::findContours(dark, contours, hierarchy, cv::RETR_CCOMP, cv::CHAIN_APPROX_SIMPLE);
  t.contours_ms = MsSince(start);

  start = Clock::now();
  const std::vector<Candidate> candidates = FindCandidates(contours, hierarchy, grey, options);
  t.quads_ms = MsSince(start);
  t.candidates = static_cast<int>(candidates.size());

  start = Clock::now();
  const UndistortionGrid& grid = CachedUndistortionGrid(cam);
  std::vector<RefinedMarker> refined;
  for (const Candidate& c : candidates) {
    if (auto r = Refine(grey, grid, c, options)) refined.push_back(*r);
  }
  t.refine_ms = MsSince(start);

  std::vector<MarkerDetection> detections;
  for (const RefinedMarker& r : refined) {
    start = Clock::now();
    const PointSet points = {r.corners[0], r.corners[1], r.corners[2], r.corners[3], r.a, r.b};
    const std::optional<MarkerIdentity> identity = IdentifyMarker(points);
    t.identify_ms += MsSince(start);
    if (!identity) continue;

    start = Clock::now();
    MarkerDetection d;
    d.id = identity->id;
    PlanarCorrespondences correspondences;
    const double side = options.SideForId(d.id);
    for (int l = 0; l < kPointsPerMarker; ++l) {
      const Eigen::Vector2d& xy = points[identity->point_for_label[l]];
      d.points[l] = cam.Project({xy.x(), xy.y(), 1.0});
      d.centroid += d.points[l] / kPointsPerMarker;
    }
    if (d.id != kUnknownMarkerId) {
      const auto model = MarkerFramePoints(d.id, side);
      correspondences.marker.assign(model.begin(), model.end());
      correspondences.pixels.assign(d.points.begin(), d.points.end());
    } else {
      // Corners in their cyclic order, oriented like the model's (0,0) (255,0) (255,255) (0,255),
      // which has the square on its right.
      const double model_corners[4][2] = {
          {0, 0}, {kModelSide, 0}, {kModelSide, kModelSide}, {0, kModelSide}};
      const bool as_model = !LeftOf(r.corners[0], r.corners[1], r.corners[2]);
      for (int k = 0; k < 4; ++k) {
        const int index = as_model ? k : (4 - k) % 4;
        correspondences.marker.push_back(
            ModelToMarkerFrame({model_corners[k][0], model_corners[k][1]}, side));
        const Eigen::Vector2d& xy = r.corners[index];
        correspondences.pixels.push_back(cam.Project({xy.x(), xy.y(), 1.0}));
      }
    }
    const std::optional<MarkerPose> pose = EstimateMarkerPose(correspondences, cam, options.pose);
    t.pose_ms += MsSince(start);
    if (!pose || pose->rms_px > options.max_fit_rms_px) continue;
    d.T_camera_marker = pose->T_camera_marker;
    d.rms_px = pose->rms_px;
    d.ambiguity = pose->ambiguity;
    d.alternative = pose->alternative;
    detections.push_back(d);
  }
  std::sort(detections.begin(), detections.end(),
            [](const auto& a, const auto& b) { return a.centroid.x() < b.centroid.x(); });
  std::map<int, int> per_id;
  for (auto& d : detections) d.index_in_photo = per_id[d.id]++;
  return detections;
}

}  // namespace otslam::markers
