#include "core/navigate/change_detection.h"

#include <algorithm>
#include <cstdio>

#include "core/map/frames.h"
#include "core/util/log.h"

namespace otslam::navigate {

bool ChangeOptions::IsValid(std::string* error) const {
  if (confirmations < 1 || missing_confirmations < 1 || !(same_place_m > 0.0) ||
      min_matched_to_judge < 1 || !(evidence_max_range_m > 0.0) || !(min_move_m >= 0.0)) {
    *error =
        "changes: confirmations and min_matched_to_judge at least 1, same_place_m and "
        "evidence_max_range_m positive, min_move_m not negative";
    return false;
  }
  return true;
}

std::string MapChange::Describe() const {
  char text[160];
  switch (kind) {
    case Kind::kMissing:
      std::snprintf(text, sizeof text, "marker %d (ID %d) missing from (%.0f, %.0f) cm", key, id,
                    100 * from.x(), 100 * from.y());
      break;
    case Kind::kMoved:
      std::snprintf(text, sizeof text,
                    "marker %d (ID %d) moved from (%.0f, %.0f) to (%.0f, %.0f) cm", key, id,
                    100 * from.x(), 100 * from.y(), 100 * to.x(), 100 * to.y());
      break;
    case Kind::kNew:
      std::snprintf(text, sizeof text, "new marker %d (ID %d) at (%.0f, %.0f) cm", key, id,
                    100 * to.x(), 100 * to.y());
      break;
  }
  return text;
}

void ChangeDetector::Vote(const MapChange& change, std::vector<MapChange>& confirmed) {
  auto same = std::find_if(pending_.begin(), pending_.end(), [&](const Pending& p) {
    return p.change.kind == change.kind && p.change.id == change.id && p.change.key == change.key &&
           (p.change.to - change.to).norm() < options_.same_place_m;
  });
  if (same == pending_.end()) same = pending_.insert(pending_.end(), Pending{change, 0});
  ++same->votes;
  LOG_DEBUG("change vote " << same->votes << ": " << change.Describe());
  const int needed = change.kind == MapChange::Kind::kMissing ? options_.missing_confirmations
                                                              : options_.confirmations;
  if (same->votes >= needed) {
    confirmed.push_back(same->change);
    pending_.erase(same);
  }
}

std::vector<MapChange> ChangeDetector::Observe(const geometry::Pose2& pose,
                                               const std::vector<SeenMarker>& sightings,
                                               std::vector<MapMarkerPose>& markers,
                                               const Layout& layout, const ViewModel& view,
                                               const RelocaliseOptions& relocalise) {
  const std::vector<SeenMarker> seen = MergeSightings(sightings, relocalise.same_marker_m);
  const Candidate at = ScorePose(pose, seen, markers, layout, view, relocalise);
  std::vector<MapChange> confirmed;
  if (at.matched < options_.min_matched_to_judge) return confirmed;
  const auto find_key = [&](int key) {
    return std::find_if(markers.begin(), markers.end(),
                        [&](const MapMarkerPose& m) { return m.key == key; });
  };
  // A marker seen where the map has it: the votes that it is missing or moved were wrong.
  for (const auto& [s, key] : at.matches) {
    // `seen_key`: clang before 16 cannot capture a structured binding (the fuzz preset).
    std::erase_if(pending_, [&, seen_key = key](const Pending& p) {
      return p.change.key == seen_key && p.change.kind != MapChange::Kind::kNew;
    });
  }
  // Seen where the map has nothing of its ID.
  std::vector<char> matched(seen.size(), 0);
  for (const auto& [s, key] : at.matches) matched[s] = 1;
  std::vector<int> seen_keys;  // map markers seen, if not quite where the map has them
  for (size_t s = 0; s < seen.size(); ++s) {
    if (matched[s] || seen[s].id == options_.wall_marker_id ||
        seen[s].range_m > options_.evidence_max_range_m) {
      continue;
    }
    MapChange change;
    change.id = seen[s].id;
    change.to = at.pose * Eigen::Vector2d(seen[s].T_base_marker.translation().head<2>());
    const auto same_id = std::find_if(markers.begin(), markers.end(),
                                      [&](const MapMarkerPose& m) { return m.id == change.id; });
    if (same_id != markers.end()) {
      change.from = same_id->T_map_marker.translation().head<2>();
      seen_keys.push_back(same_id->key);
      if ((change.to - change.from).norm() < options_.min_move_m) continue;
      change.kind = MapChange::Kind::kMoved;
      change.key = same_id->key;
    } else {
      change.kind = MapChange::Kind::kNew;
    }
    Vote(change, confirmed);
  }
  // Expected in view, not seen (a moved marker is reported as moved, not also as missing).
  for (int key : at.missed_keys) {
    const auto m = find_key(key);
    if (m == markers.end() || m->id == options_.wall_marker_id ||
        std::count(seen_keys.begin(), seen_keys.end(), key) > 0) {
      continue;
    }
    MapChange change;
    change.kind = MapChange::Kind::kMissing;
    change.key = key;
    change.id = m->id;
    change.from = change.to = m->T_map_marker.translation().head<2>();
    Vote(change, confirmed);
  }
  // Apply what is confirmed.
  for (MapChange& change : confirmed) {
    if (change.kind == MapChange::Kind::kNew) {
      int next = 0;
      for (const MapMarkerPose& m : markers) next = std::max(next, m.key + 1);
      change.key = next;
    }
    const auto m = find_key(change.key);
    const SeenMarker* sighting = nullptr;
    for (const SeenMarker& s : seen) {
      if (s.id == change.id &&
          (at.pose * Eigen::Vector2d(s.T_base_marker.translation().head<2>()) - change.to).norm() <
              options_.same_place_m) {
        sighting = &s;
      }
    }
    switch (change.kind) {
      case MapChange::Kind::kMissing:
        if (m != markers.end()) {
          missing_.push_back(*m);
          markers.erase(m);
        }
        break;
      case MapChange::Kind::kMoved:
      case MapChange::Kind::kNew: {
        if (sighting == nullptr) break;
        const Eigen::Isometry3d T_map_marker = at.pose.ToIsometry3() * sighting->T_base_marker;
        if (change.kind == MapChange::Kind::kMoved && m != markers.end()) {
          m->T_map_marker = T_map_marker;
        } else {
          markers.push_back({change.key, change.id, T_map_marker});
        }
        break;
      }
    }
    changes_.push_back(change);
  }
  return confirmed;
}

std::vector<MapMarkerPose> ChangeDetector::ObstacleMarkers(
    const std::vector<MapMarkerPose>& markers) const {
  std::vector<MapMarkerPose> obstacles = markers;
  obstacles.insert(obstacles.end(), missing_.begin(), missing_.end());
  return obstacles;
}

}  // namespace otslam::navigate
