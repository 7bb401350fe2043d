#include "core/navigate/relocalise.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdio>

#include "core/map/frames.h"

namespace otslam::navigate {

std::vector<SeenMarker> SeenInPhoto(const std::vector<markers::MarkerDetection>& detections,
                                    const localise::CameraMount& mount, double pan_rad, int photo) {
  std::vector<SeenMarker> seen;
  const Eigen::Isometry3d T_base_camera = localise::BaseFromCamera(mount, pan_rad);
  for (const markers::MarkerDetection& d : detections) {
    if (d.id < 1 || d.id > 4) continue;  // ID 5: a marker, but none of the four
    seen.push_back({d.id, photo, pan_rad, d.T_camera_marker.translation().norm(),
                    T_base_camera * d.T_camera_marker});
  }
  return seen;
}

std::vector<SeenMarker> MergeSightings(const std::vector<SeenMarker>& seen, double same_marker_m) {
  std::vector<SeenMarker> merged;
  for (const SeenMarker& s : seen) {
    const Eigen::Vector2d at = s.T_base_marker.translation().head<2>();
    auto same = std::find_if(merged.begin(), merged.end(), [&](const SeenMarker& m) {
      return m.id == s.id && (m.T_base_marker.translation().head<2>() - at).norm() < same_marker_m;
    });
    if (same == merged.end()) {
      merged.push_back(s);
    } else if (s.range_m < same->range_m) {
      *same = s;
    }
  }
  return merged;
}

bool RelocaliseOptions::IsValid(std::string* error) const {
  if (!(same_marker_m > 0.0) || !(match_gate_m > 0.0) || !(facing_gate_rad > 0.0) ||
      !(same_pose_m > 0.0) || !(same_pose_rad > 0.0) || min_matched < 1 || !(min_margin >= 0.0) ||
      !(miss_cost >= 0.0) || !(expect_max_range_m > expect_min_range_m) ||
      !(expect_min_range_m >= 0.0) || !(expect_facing_rad > 0.0 && expect_facing_rad < M_PI / 2) ||
      !(expect_margin_px >= 0.0)) {
    *error =
        "relocalise: gates and tolerances positive, min_matched at least 1, expect ranges "
        "ordered, expect_facing below 90 degrees";
    return false;
  }
  return true;
}

const char* VerdictName(Relocalisation::Verdict verdict) {
  switch (verdict) {
    case Relocalisation::Verdict::kLocalised:
      return "localised";
    case Relocalisation::Verdict::kAmbiguous:
      return "ambiguous";
    case Relocalisation::Verdict::kNoMatch:
      return "no match";
  }
  return "?";
}

std::string PoseText(const geometry::Pose2& p) {
  char text[96];
  std::snprintf(text, sizeof text, "(%.1f, %.1f) cm, %.1f deg", 100 * p.x, 100 * p.y,
                p.yaw * 180.0 / M_PI);
  return text;
}

namespace {

Eigen::Vector2d FloorXY(const Eigen::Isometry3d& T) { return T.translation().head<2>(); }

bool SegmentsCross(const Eigen::Vector2d& p, const Eigen::Vector2d& q, const Eigen::Vector2d& a,
                   const Eigen::Vector2d& b) {
  const auto cross = [](const Eigen::Vector2d& u, const Eigen::Vector2d& v) {
    return u.x() * v.y() - u.y() * v.x();
  };
  const double d1 = cross(q - p, a - p), d2 = cross(q - p, b - p);
  const double d3 = cross(b - a, p - a), d4 = cross(b - a, q - a);
  return ((d1 > 0) != (d2 > 0)) && ((d3 > 0) != (d4 > 0));
}

// The line of sight from `eye` to `target` passes through a wall or a box. It stops a few
// centimetres short of the target, so the surface the marker sits on does not hide it.
bool Hidden(const Layout& layout, const Eigen::Vector2d& eye, const Eigen::Vector2d& target) {
  const double length = (target - eye).norm();
  if (length < 0.05) return false;
  const Eigen::Vector2d end = target + (eye - target) * (0.03 / length);
  for (const Segment& wall : layout.walls) {
    if (SegmentsCross(eye, end, wall.a, wall.b)) return true;
  }
  for (const auto& box : layout.boxes) {
    for (size_t k = 0; k < box.size(); ++k) {
      if (SegmentsCross(eye, end, box[k], box[(k + 1) % box.size()])) return true;
    }
  }
  return false;
}

// What matching (or missing) one marker of `id` says: 1 + log2(N / n) for an ID that n of the
// map's N markers carry. A sighting lands on some wall marker at many wrong poses, on the one
// box marker of its ID at few: in a room symmetric but for its boxes, they decide. A map of one
// ID weighs every marker 1 (the score counts markers).
double IdWeight(int id, const std::vector<MapMarkerPose>& map_markers) {
  const auto n = std::count_if(map_markers.begin(), map_markers.end(),
                               [&](const MapMarkerPose& m) { return m.id == id; });
  assert(n > 0);
  return 1.0 + std::log2(static_cast<double>(map_markers.size()) / static_cast<double>(n));
}

// Seen markers matched one to one with map markers at `pose`, nearest pairs first.
std::vector<std::pair<int, int>> Match(const geometry::Pose2& pose,
                                       const std::vector<SeenMarker>& seen,
                                       const std::vector<MapMarkerPose>& map_markers,
                                       const RelocaliseOptions& options) {
  struct Pair {
    double distance;
    int s, m;
  };
  std::vector<Pair> pairs;
  for (size_t s = 0; s < seen.size(); ++s) {
    const Eigen::Vector2d at = pose * FloorXY(seen[s].T_base_marker);
    const double facing = pose.yaw + map::MarkerFacingYaw(seen[s].T_base_marker);
    for (size_t m = 0; m < map_markers.size(); ++m) {
      if (map_markers[m].id != seen[s].id) continue;
      const double distance = (FloorXY(map_markers[m].T_map_marker) - at).norm();
      if (distance >= options.match_gate_m) continue;
      const double turn =
          std::abs(geometry::WrapAngle(map::MarkerFacingYaw(map_markers[m].T_map_marker) - facing));
      if (turn < options.facing_gate_rad)
        pairs.push_back({distance, static_cast<int>(s), static_cast<int>(m)});
    }
  }
  std::sort(pairs.begin(), pairs.end(), [](const Pair& a, const Pair& b) {
    return a.distance < b.distance || (a.distance == b.distance && a.s < b.s);
  });
  std::vector<char> seen_used(seen.size(), 0), map_used(map_markers.size(), 0);
  std::vector<std::pair<int, int>> matches;
  for (const Pair& p : pairs) {
    if (seen_used[p.s] || map_used[p.m]) continue;
    seen_used[p.s] = map_used[p.m] = 1;
    matches.emplace_back(p.s, p.m);
  }
  return matches;
}

// The robot pose that puts one seen marker exactly on one map marker.
geometry::Pose2 PoseFromPair(const SeenMarker& seen, const MapMarkerPose& marker) {
  return geometry::Pose2::FromIsometry3(marker.T_map_marker * seen.T_base_marker.inverse());
}

// Least-squares rigid fit of the matched seen markers' floor positions onto the map's (Kabsch
// in the plane); a single match keeps the pose its own orientation gives.
geometry::Pose2 Refine(const geometry::Pose2& pose, const std::vector<std::pair<int, int>>& matches,
                       const std::vector<SeenMarker>& seen,
                       const std::vector<MapMarkerPose>& map_markers) {
  if (matches.empty()) return pose;
  if (matches.size() == 1)
    return PoseFromPair(seen[matches[0].first], map_markers[matches[0].second]);
  Eigen::Vector2d a_mean = Eigen::Vector2d::Zero(), b_mean = Eigen::Vector2d::Zero();
  for (const auto& [s, m] : matches) {
    a_mean += FloorXY(seen[s].T_base_marker);
    b_mean += FloorXY(map_markers[m].T_map_marker);
  }
  a_mean /= static_cast<double>(matches.size());
  b_mean /= static_cast<double>(matches.size());
  double sin_sum = 0.0, cos_sum = 0.0;
  for (const auto& [s, m] : matches) {
    const Eigen::Vector2d a = FloorXY(seen[s].T_base_marker) - a_mean;
    const Eigen::Vector2d b = FloorXY(map_markers[m].T_map_marker) - b_mean;
    sin_sum += a.x() * b.y() - a.y() * b.x();
    cos_sum += a.x() * b.x() + a.y() * b.y();
  }
  const double yaw = std::atan2(sin_sum, cos_sum);
  const Eigen::Vector2d t = b_mean - Eigen::Rotation2Dd(yaw) * a_mean;
  return {t.x(), t.y(), geometry::WrapAngle(yaw)};
}

// Map markers the camera should have seen from `pose` at one of the stop's pans.
std::vector<int> Missed(const geometry::Pose2& pose, const std::vector<char>& matched,
                        const std::vector<MapMarkerPose>& map_markers, const Layout& layout,
                        const ViewModel& view, const RelocaliseOptions& options) {
  std::vector<char> missed(map_markers.size(), 0);
  const double margin = options.expect_margin_px;
  for (double pan : view.pans_rad) {
    const Eigen::Isometry3d T_map_camera = localise::CameraPose(pose, view.mount, pan);
    const Eigen::Isometry3d T_camera_map = T_map_camera.inverse();
    for (size_t m = 0; m < map_markers.size(); ++m) {
      if (matched[m] || missed[m]) continue;
      const Eigen::Vector3d p_map = map_markers[m].T_map_marker.translation();
      const Eigen::Vector3d p_camera = T_camera_map * p_map;
      const double range = p_camera.norm();
      if (p_camera.z() <= 0.0 || range < options.expect_min_range_m ||
          range > options.expect_max_range_m) {
        continue;
      }
      const Eigen::Vector3d out = -map_markers[m].T_map_marker.linear().col(2);
      const Eigen::Vector3d to_camera = (T_map_camera.translation() - p_map) / range;
      if (out.dot(to_camera) < std::cos(options.expect_facing_rad)) continue;
      const Eigen::Vector2d px = view.camera.Project(p_camera);
      if (px.x() < margin || px.y() < margin || px.x() > view.camera.width - 1 - margin ||
          px.y() > view.camera.height - 1 - margin) {
        continue;
      }
      if (Hidden(layout, FloorXY(T_map_camera), p_map.head<2>())) continue;
      missed[m] = 1;
    }
  }
  std::vector<int> keys;
  for (size_t m = 0; m < map_markers.size(); ++m) {
    if (missed[m]) keys.push_back(map_markers[m].key);
  }
  return keys;
}

// The pose refined on its matches, without the misses (the costly part, left for the few
// distinct candidates).
Candidate FitPose(const geometry::Pose2& start, const std::vector<SeenMarker>& seen,
                  const std::vector<MapMarkerPose>& map_markers, const RelocaliseOptions& options) {
  Candidate c;
  c.pose = start;
  std::vector<std::pair<int, int>> matches = Match(c.pose, seen, map_markers, options);
  for (int iteration = 0; iteration < 3 && !matches.empty(); ++iteration) {
    c.pose = Refine(c.pose, matches, seen, map_markers);
    matches = Match(c.pose, seen, map_markers, options);
  }
  double sum = 0.0;
  for (const auto& [s, m] : matches) {
    c.matches.emplace_back(s, m);  // map indices until AddMisses turns them into keys
    sum += (FloorXY(map_markers[m].T_map_marker) - c.pose * FloorXY(seen[s].T_base_marker))
               .squaredNorm();
    c.score += IdWeight(map_markers[m].id, map_markers);
  }
  c.matched = static_cast<int>(matches.size());
  c.residual_m = matches.empty() ? 0.0 : std::sqrt(sum / matches.size());
  return c;
}

void AddMisses(Candidate& c, const std::vector<MapMarkerPose>& map_markers, const Layout& layout,
               const ViewModel& view, const RelocaliseOptions& options) {
  std::vector<char> matched(map_markers.size(), 0);
  for (auto& [s, m] : c.matches) {
    matched[m] = 1;
    m = map_markers[m].key;
  }
  c.missed_keys = Missed(c.pose, matched, map_markers, layout, view, options);
  c.missed = static_cast<int>(c.missed_keys.size());
  for (const int key : c.missed_keys) {
    const auto m = std::find_if(map_markers.begin(), map_markers.end(),
                                [&](const MapMarkerPose& marker) { return marker.key == key; });
    c.score -= options.miss_cost * IdWeight(m->id, map_markers);
  }
}

bool SamePose(const geometry::Pose2& a, const geometry::Pose2& b,
              const RelocaliseOptions& options) {
  return std::hypot(a.x - b.x, a.y - b.y) < options.same_pose_m &&
         std::abs(geometry::WrapAngle(a.yaw - b.yaw)) < options.same_pose_rad;
}

bool Better(const Candidate& a, const Candidate& b) {
  if (a.score != b.score) return a.score > b.score;
  return a.residual_m < b.residual_m;
}

}  // namespace

Candidate ScorePose(const geometry::Pose2& start, const std::vector<SeenMarker>& seen,
                    const std::vector<MapMarkerPose>& map_markers, const Layout& layout,
                    const ViewModel& view, const RelocaliseOptions& options) {
  Candidate c = FitPose(start, seen, map_markers, options);
  AddMisses(c, map_markers, layout, view, options);
  return c;
}

namespace {

// Relocalise and RelocaliseNear: every pairing of a seen marker with a map marker of its ID
// (and the `seeds`) refined, those `allowed` kept, merged into distinct answers and decided.
template <typename Allowed>
Relocalisation RelocaliseWhere(const std::vector<SeenMarker>& sightings,
                               const std::vector<MapMarkerPose>& map_markers, const Layout& layout,
                               const ViewModel& view, const RelocaliseOptions& options,
                               const std::vector<geometry::Pose2>& seeds, Allowed allowed) {
  Relocalisation result;
  result.seen = MergeSightings(sightings, options.same_marker_m);
  const std::vector<SeenMarker>& seen = result.seen;
  std::vector<Candidate> all;
  const auto propose = [&](const geometry::Pose2& start) {
    Candidate c = FitPose(start, seen, map_markers, options);
    if (allowed(c.pose)) all.push_back(std::move(c));
  };
  for (const geometry::Pose2& seed : seeds) propose(seed);
  for (const SeenMarker& s : seen) {
    for (const MapMarkerPose& m : map_markers) {
      if (m.id == s.id) propose(PoseFromPair(s, m));
    }
  }
  std::sort(all.begin(), all.end(), Better);
  for (Candidate& c : all) {
    const bool known =
        std::any_of(result.candidates.begin(), result.candidates.end(),
                    [&](const Candidate& k) { return SamePose(k.pose, c.pose, options); });
    if (!known) result.candidates.push_back(std::move(c));
  }
  // Misses only lower a score, so candidates that match too few markers to be chosen or to
  // rival the best are dropped before their misses are counted.
  std::vector<Candidate> scored;
  double best_score = -1e9;
  for (Candidate& c : result.candidates) {  // in decreasing score
    if (c.matched < options.min_matched || c.score <= best_score - options.min_margin) continue;
    AddMisses(c, map_markers, layout, view, options);
    best_score = std::max(best_score, c.score);
    scored.push_back(std::move(c));
  }
  if (scored.empty() && !result.candidates.empty()) {
    scored.push_back(std::move(result.candidates.front()));
    AddMisses(scored.front(), map_markers, layout, view, options);
  }
  std::stable_sort(scored.begin(), scored.end(), Better);
  result.candidates = std::move(scored);

  Decide(result, options);
  return result;
}

}  // namespace

Relocalisation Relocalise(const std::vector<SeenMarker>& sightings,
                          const std::vector<MapMarkerPose>& map_markers, const Layout& layout,
                          const ViewModel& view, const RelocaliseOptions& options) {
  return RelocaliseWhere(sightings, map_markers, layout, view, options, {},
                         [](const geometry::Pose2&) { return true; });
}

Relocalisation RelocaliseNear(const std::vector<SeenMarker>& sightings,
                              const std::vector<MapMarkerPose>& map_markers, const Layout& layout,
                              const ViewModel& view, const RelocaliseOptions& options,
                              const PoseGate& gate) {
  Relocalisation result = RelocaliseWhere(
      sightings, map_markers, layout, view, options, {gate.predicted},
      [&](const geometry::Pose2& p) {
        return std::hypot(p.x - gate.predicted.x, p.y - gate.predicted.y) < gate.distance_m &&
               std::abs(geometry::WrapAngle(p.yaw - gate.predicted.yaw)) < gate.yaw_rad;
      });
  if (result.verdict == Relocalisation::Verdict::kNoMatch) {  // "at any pose" would be untrue
    char text[200];
    std::snprintf(text, sizeof text,
                  "no match: %zu markers seen, at most %d of them fit the map within %.0f cm and "
                  "%.0f deg of the prediction (%d needed)",
                  result.seen.size(),
                  result.candidates.empty() ? 0 : result.candidates.front().matched,
                  100 * gate.distance_m, gate.yaw_rad * 180 / M_PI, options.min_matched);
    result.why = text;
  }
  return result;
}

void Decide(Relocalisation& result, const RelocaliseOptions& options) {
  char text[256];
  if (result.candidates.empty()) {  // callers that rule poses out say which
    result.verdict = Relocalisation::Verdict::kNoMatch;
    std::snprintf(text, sizeof text, "no match: %zu markers seen, no pose left to choose from",
                  result.seen.size());
    result.why = text;
    return;
  }
  if (result.candidates.front().matched < options.min_matched) {
    result.verdict = Relocalisation::Verdict::kNoMatch;
    std::snprintf(text, sizeof text,
                  "no match: %zu markers seen, at most %d of them fit the map at any pose (%d "
                  "needed)",
                  result.seen.size(), result.candidates.front().matched, options.min_matched);
    result.why = text;
    return;
  }
  const Candidate& best = result.candidates.front();
  if (result.candidates.size() > 1 &&
      result.candidates[1].score > best.score - options.min_margin) {
    const Candidate& rival = result.candidates[1];
    result.verdict = Relocalisation::Verdict::kAmbiguous;
    std::snprintf(text, sizeof text,
                  "ambiguous: %s (%d matched, %d missed) and %s (%d matched, %d missed) explain "
                  "the %zu markers seen about equally well (scores %.1f and %.1f)",
                  PoseText(best.pose).c_str(), best.matched, best.missed,
                  PoseText(rival.pose).c_str(), rival.matched, rival.missed, result.seen.size(),
                  best.score, rival.score);
    result.why = text;
    return;
  }
  result.verdict = Relocalisation::Verdict::kLocalised;
  std::snprintf(text, sizeof text,
                "localised at %s: %d of %zu markers seen matched (residual %.1f cm), %d missed; "
                "score %.1f, next best %.1f",
                PoseText(best.pose).c_str(), best.matched, result.seen.size(),
                100 * best.residual_m, best.missed, best.score,
                result.candidates.size() > 1 ? result.candidates[1].score : 0.0);
  result.why = text;
}

}  // namespace otslam::navigate
