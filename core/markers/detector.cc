#include "core/markers/detector.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "core/markers/edge_lines.h"
#include "core/markers/local_threshold.h"
#include "core/markers/order_type.h"
#include "core/markers/region_borders.h"
#include "core/markers/square_interior.h"

namespace otslam::markers {
namespace {

using Clock = std::chrono::steady_clock;

double MsSince(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

// A dark quadrilateral with a light hole, in full-resolution pixels, before refinement.
struct Candidate {
  std::array<Eigen::Vector2d, 4> corners;  // cyclic order
  bool dark_on_left = true;                // the inside is on the left of corners[0] -> [1]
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

bool Inside(const cv::Mat& image, const Eigen::Vector2d& p, double border) {
  return p.x() >= border && p.y() >= border && p.x() <= image.cols - 1 - border &&
         p.y() <= image.rows - 1 - border;
}

// Interior angle at vertex v between the directions to p and q, radians.
double Angle(const Eigen::Vector2d& v, const Eigen::Vector2d& p, const Eigen::Vector2d& q) {
  const Eigen::Vector2d u = (p - v).normalized(), w = (q - v).normalized();
  return std::acos(std::clamp(u.dot(w), -1.0, 1.0));
}

std::vector<Candidate> FindCandidates(const RegionBorders& borders, const cv::Mat& image,
                                      const DetectorOptions& options) {
  const int dec = options.decimate;
  const double min_side = options.min_side_px / dec;
  std::vector<Candidate> out;
  std::vector<cv::Point> quad;
  for (const RegionBorder& border : borders.outer()) {
    if (!std::isfinite(border.smallest_hole_area)) continue;  // outer boundaries with a hole
    const cv::Mat contour = borders.PointsOf(border);
    const double perimeter = cv::arcLength(contour, true);
    if (perimeter < 4.0 * min_side) continue;
    cv::approxPolyDP(contour, quad, 0.06 * perimeter, true);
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
    // A light hole no larger than a quarter of the square: where the triangle may be.
    if (!(border.smallest_hole_area <= 0.25 * area)) continue;
    out.push_back(c);
  }
  return out;
}

// The square's refined corners and the triangle found inside, in undistorted normalised
// coordinates; `model_to_xy` maps model coordinates to them with the square's corners at (0,0)
// (255,0) (255,255) (0,255), in the model's handedness but at any of four rotations.
struct RefinedMarker {
  std::array<Eigen::Vector2d, 4> corners;  // the candidate's cyclic order
  Eigen::Matrix3d model_to_xy;
  InteriorTriangle triangle;  // model units of model_to_xy
  std::array<Eigen::Vector2d, 3> triangle_xy;
  double side_px = 0.0;
};

Eigen::Vector2d Apply(const Eigen::Matrix3d& h, const Eigen::Vector2d& p) {
  return (h * p.homogeneous()).hnormalized();
}

// Refines a polygon's sides (vertices `v` in cyclic order, pixels, the dark side given) and
// intersects them: vertex k lies between sides k-1 and k (undistorted normalised coordinates).
template <size_t N>
std::optional<std::array<Eigen::Vector2d, N>> FitPolygon(const cv::Mat& grey,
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
  std::array<Eigen::Vector2d, N> out;
  for (size_t k = 0; k < N; ++k) {
    const auto vertex = Intersect(lines[(k + N - 1) % N], lines[k]);
    if (!vertex) return std::nullopt;
    out[k] = *vertex;
  }
  return out;
}

const Eigen::Vector2d kModelCentre(kModelSide / 2, kModelSide / 2);

EdgeFitOptions EdgeOptions(const DetectorOptions& options) {
  EdgeFitOptions edge;
  edge.search_px = options.edge_search_px;
  edge.pixel_sums = options.edge_pixel_sums;
  return edge;
}

std::optional<RefinedMarker> Refine(const cv::Mat& grey, const UndistortionGrid& grid,
                                    const Candidate& c, const DetectorOptions& options) {
  const auto corners = FitPolygon(grey, grid, c.corners, c.dark_on_left, 0.5 * options.decimate,
                                  EdgeOptions(options));
  if (!corners) return std::nullopt;
  RefinedMarker out;
  out.corners = *corners;
  const double fx = grid.camera().fx;
  double perimeter = 0.0;
  for (int k = 0; k < 4; ++k) perimeter += (out.corners[(k + 1) % 4] - out.corners[k]).norm();
  out.side_px = perimeter / 4.0 * fx;

  // The model's square has its inside on the right of (0,0) -> (255,0) (y down).
  const bool as_model = !LeftOf(out.corners[0], out.corners[1], out.corners[2]);
  const std::vector<Eigen::Vector2d> model_corners = {
      {0, 0}, {kModelSide, 0}, {kModelSide, kModelSide}, {0, kModelSide}};
  std::vector<Eigen::Vector2d> xy;
  for (int k = 0; k < 4; ++k) xy.push_back(out.corners[as_model ? k : (4 - k) % 4]);
  const std::optional<Eigen::Matrix3d> h = EstimateHomography(model_corners, xy);
  if (!h) return std::nullopt;
  out.model_to_xy = *h;
  const std::optional<InteriorTriangle> triangle =
      FindInteriorTriangle(grey, grid.camera(), *h, SquareInteriorOptions{});
  if (!triangle) return std::nullopt;
  // The triangle's third vertex sits on the square's centre.
  if ((triangle->vertices[0] - kModelCentre).norm() > options.max_vertex_offset * kModelSide) {
    return std::nullopt;
  }
  // The light region must be a triangle: its outline close to the sides through its vertices
  // (within the blur: 12 model units, or 1.5 px on small squares) and its area that of the
  // triangle (blurred tips take a few per cent off; a disc or a blob is far off).
  const double fill = triangle->outline_area / triangle->area;
  if (!(fill > 0.8 && fill < 1.1)) return std::nullopt;
  if (triangle->outline_deviation > std::max(12.0, 1.5 * kModelSide / out.side_px)) {
    return std::nullopt;
  }
  out.triangle = *triangle;
  for (int k = 0; k < 3; ++k) out.triangle_xy[k] = Apply(*h, triangle->vertices[k]);
  return out;
}

double TriangleArea(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c) {
  return 0.5 * std::abs(Cross(b - a, c - a));
}

// The six points in model label order (undistorted normalised) of a marker whose order type is
// known marker `identity.id`'s. The triangle found inside must be that marker's: each vertex
// within max_vertex_offset of the model's, its area within a factor 1.2. The square's corners are
// the refined ones; the triangle's two label vertices are the model's, projected through the
// homography of those corners: the square's long sides are measured far better than the
// triangle's short, sharp-tipped ones. Nullopt if the triangle is not the marker's.
std::optional<PointSet> KnownMarkerPoints(const RefinedMarker& r, const PointSet& measured,
                                          const MarkerIdentity& identity,
                                          const DetectorOptions& options) {
  const ModelPoints& model = MarkerModelPoints(identity.id);
  PointSet xy;
  for (int l = 0; l < kPointsPerMarker; ++l) xy[l] = measured[identity.point_for_label[l]];
  const std::optional<Eigen::Matrix3d> h =
      EstimateHomography({model[0], model[1], model[4], model[5]}, {xy[0], xy[1], xy[4], xy[5]});
  if (!h) return std::nullopt;
  const Eigen::Matrix3d xy_to_model = h->inverse();
  const double tolerance = options.max_vertex_offset * kModelSide;
  if ((Apply(xy_to_model, xy[2]) - model[2]).norm() > tolerance ||
      (Apply(xy_to_model, xy[3]) - model[3]).norm() > tolerance ||
      (Apply(xy_to_model, r.triangle_xy[0]) - kModelCentre).norm() > tolerance) {
    return std::nullopt;
  }
  const double area_ratio = r.triangle.area / TriangleArea(model[2], model[3], kModelCentre);
  if (!(area_ratio > 1.0 / 1.2 && area_ratio < 1.2)) return std::nullopt;
  xy[2] = Apply(*h, model[2]);
  xy[3] = Apply(*h, model[3]);
  return xy;
}

// The six points in the canonical labelling of a marker of no known order type. Without a model
// to hold it to, the triangle must show straight sides of its own: lines fitted to them, starting
// from the outline found inside, give its vertices. Nullopt if they cannot be fitted or disagree
// with the outline's.
std::optional<PointSet> UnknownMarkerPoints(const cv::Mat& grey, const UndistortionGrid& grid,
                                            const RefinedMarker& r, PointSet measured,
                                            const MarkerIdentity& identity,
                                            const DetectorOptions& options) {
  std::array<Eigen::Vector2d, 3> pixels;
  for (int k = 0; k < 3; ++k) {
    pixels[k] = grid.camera().Project({r.triangle_xy[k].x(), r.triangle_xy[k].y(), 1.0});
  }
  // The triangle is light inside: its outside (dark) is on the left when its interior is not.
  const bool interior_left = LeftOf(pixels[0], pixels[1], pixels[2]);
  const auto triangle = FitPolygon(grey, grid, pixels, !interior_left, 0.5, EdgeOptions(options));
  if (!triangle) return std::nullopt;
  // Its fitted vertices must agree with the outline's, the third on the square's centre.
  const Eigen::Matrix3d xy_to_model = r.model_to_xy.inverse();
  const double tolerance = options.max_vertex_offset * kModelSide;
  if ((Apply(xy_to_model, (*triangle)[0]) - kModelCentre).norm() > tolerance) return std::nullopt;
  for (int k = 0; k < 3; ++k) {
    if ((Apply(xy_to_model, (*triangle)[k]) - r.triangle.vertices[k]).norm() > tolerance) {
      return std::nullopt;
    }
  }
  // The measured set had the outline's vertices 1 and 2 at indices 4 and 5.
  measured[4] = (*triangle)[1];
  measured[5] = (*triangle)[2];
  const std::optional<MarkerIdentity> again = IdentifyMarker(measured);
  if (!again || again->id != identity.id) return std::nullopt;
  PointSet xy;
  for (int l = 0; l < kPointsPerMarker; ++l) xy[l] = measured[again->point_for_label[l]];
  return xy;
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
  if (!(max_vertex_offset > 0.0 && max_vertex_offset <= 0.5)) {
    return fail("max_vertex_offset must be in (0, 0.5]");
  }
  if (!(edge_search_px >= 1.0 && edge_search_px <= 8.0)) return fail("edge_search_px must be 1..8");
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

  // Buffers kept from one photo to the next (per thread): photos keep their size.
  thread_local cv::Mat grey_buffer, search_buffer, dark;
  thread_local RegionBorders borders;

  auto start = Clock::now();
  cv::Mat grey = image;
  if (image.channels() == 3) {
    cv::cvtColor(image, grey_buffer, cv::COLOR_BGR2GRAY);
    grey = grey_buffer;
  }
  t.grey_ms = MsSince(start);

  start = Clock::now();
  cv::Mat search = grey;
  if (options.decimate > 1) {
    cv::resize(grey, search_buffer,
               cv::Size(grey.cols / options.decimate, grey.rows / options.decimate), 0, 0,
               cv::INTER_AREA);
    search = search_buffer;
  }
  t.decimate_ms = MsSince(start);

  start = Clock::now();
  ThresholdDark(search, {options.tile_px, options.min_contrast}, &dark);
  t.threshold_ms = MsSince(start);

  start = Clock::now();
  borders.Find(dark, RegionBorders::Points::kCorners);
  t.contours_ms = MsSince(start);

  start = Clock::now();
  const std::vector<Candidate> candidates = FindCandidates(borders, grey, options);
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
    const PointSet measured = {r.corners[0], r.corners[1],     r.corners[2],
                               r.corners[3], r.triangle_xy[1], r.triangle_xy[2]};
    const std::optional<MarkerIdentity> identity = IdentifyMarker(measured);
    std::optional<PointSet> xy;
    if (identity && identity->id != kUnknownMarkerId) {
      xy = KnownMarkerPoints(r, measured, *identity, options);
    } else if (identity) {
      xy = UnknownMarkerPoints(grey, grid, r, measured, *identity, options);
    }
    t.identify_ms += MsSince(start);
    if (!xy) continue;

    start = Clock::now();
    MarkerDetection d;
    d.id = identity->id;
    PlanarCorrespondences correspondences;
    const double side = options.SideForId(d.id);
    for (int l = 0; l < kPointsPerMarker; ++l) {
      d.points[l] = cam.Project({(*xy)[l].x(), (*xy)[l].y(), 1.0});
      d.centroid += d.points[l] / kPointsPerMarker;
    }
    if (d.id != kUnknownMarkerId) {
      const auto model = MarkerFramePoints(d.id, side);
      correspondences.marker.assign(model.begin(), model.end());
      correspondences.pixels.assign(d.points.begin(), d.points.end());
    } else {
      // The square's corners alone: the model's at the corners model_to_xy maps them to.
      const double model_corners[4][2] = {
          {0, 0}, {kModelSide, 0}, {kModelSide, kModelSide}, {0, kModelSide}};
      for (const auto& m : model_corners) {
        correspondences.marker.push_back(ModelToMarkerFrame({m[0], m[1]}, side));
        const Eigen::Vector2d corner = Apply(r.model_to_xy, {m[0], m[1]});
        correspondences.pixels.push_back(cam.Project({corner.x(), corner.y(), 1.0}));
      }
    }
    const std::optional<MarkerPose> pose = EstimateMarkerPose(correspondences, cam, options.pose);
    t.pose_ms += MsSince(start);
    if (!pose) continue;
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
