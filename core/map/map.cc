#include "core/map/map.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

namespace otslam::map {

bool MapOptions::IsValid(std::string* error) const {
  auto fail = [&](const char* why) {
    if (error) *error = why;
    return false;
  };
  if (!(association_gate_m > 0.0) || !std::isfinite(association_gate_m)) {
    return fail("association_gate_m must be positive");
  }
  if (!(association_gate_per_m2 >= 0.0) || !std::isfinite(association_gate_per_m2)) {
    return fail("association_gate_per_m2 must not be negative");
  }
  if (!(new_marker_min_gates >= 1.0) || !std::isfinite(new_marker_min_gates)) {
    return fail("new_marker_min_gates must be at least 1");
  }
  if (sightings_to_confirm < 1) return fail("sightings_to_confirm must be at least 1");
  if (!(marker_side_m > 0.0) || !std::isfinite(marker_side_m)) {
    return fail("marker_side_m must be positive");
  }
  for (double v :
       {mount.forward_m, mount.left_m, mount.height_m, mount.pan_axis_forward_m, mount.tilt_rad}) {
    if (!std::isfinite(v)) return fail("camera mount values must be finite");
  }
  if (!(mount.height_m > 0.0)) return fail("camera mount height must be positive");
  return true;
}

const char* AssociationKindName(Association::Kind kind) {
  switch (kind) {
    case Association::Kind::kMatched:
      return "matched";
    case Association::Kind::kConfirmed:
      return "confirmed";
    case Association::Kind::kCandidate:
      return "candidate";
    case Association::Kind::kUnknownId:
      return "unknown-id";
    case Association::Kind::kDuplicate:
      return "duplicate";
    case Association::Kind::kNearNode:
      return "near-node";
  }
  return "?";
}

MarkerMap::MarkerMap(const MapOptions& options) : options_(options) {
  assert(options.IsValid(nullptr));
}

size_t MarkerMap::CellHash::operator()(const Cell& c) const {
  // Large odd multipliers spread neighbouring cells over the buckets.
  const auto h = static_cast<unsigned long long>(c.cx) * 0x9E3779B97F4A7C15ull ^
                 static_cast<unsigned long long>(c.cy) * 0xC2B2AE3D27D4EB4Full ^
                 static_cast<unsigned long long>(c.id);
  return static_cast<size_t>(h);
}

MarkerMap::Cell MarkerMap::CellOf(int id, const Eigen::Vector2d& xy) const {
  const double side = options_.association_gate_m;
  return {id, static_cast<long long>(std::floor(xy.x() / side)),
          static_cast<long long>(std::floor(xy.y() / side))};
}

void MarkerMap::GridInsert(Grid& grid, const MarkerNode& node) {
  grid[CellOf(node.id, node.xy())].push_back(node.key);
}

void MarkerMap::GridErase(Grid& grid, const MarkerNode& node) {
  auto it = grid.find(CellOf(node.id, node.xy()));
  assert(it != grid.end());
  std::erase(it->second, node.key);
  if (it->second.empty()) grid.erase(it);
}

int MarkerMap::NearestIn(const Grid& grid, const std::vector<MarkerNode>& list, int id,
                         const Eigen::Vector2d& xy, double max_distance_m,
                         const std::vector<int>& taken) const {
  const std::unordered_map<int, int>& index = &list == &nodes_ ? node_index_ : candidate_index_;
  const Cell centre = CellOf(id, xy);
  // Cells of side = gate: a query reaching further than the gate looks at more rings.
  const long long reach =
      static_cast<long long>(std::ceil(max_distance_m / options_.association_gate_m));
  int best = -1;
  double best_distance = max_distance_m;
  for (long long dx = -reach; dx <= reach; ++dx) {
    for (long long dy = -reach; dy <= reach; ++dy) {
      auto it = grid.find({id, centre.cx + dx, centre.cy + dy});
      if (it == grid.end()) continue;
      for (int key : it->second) {
        if (std::find(taken.begin(), taken.end(), key) != taken.end()) continue;
        const double d = (list[index.at(key)].xy() - xy).norm();
        // Ties go to the older node (smaller key), so the result does not depend on hashing.
        if (d < best_distance || (d == best_distance && best >= 0 && key < best)) {
          best_distance = d;
          best = key;
        }
      }
    }
  }
  return best;
}

const MarkerNode& MarkerMap::Origin() const {
  assert(HasOrigin());
  return nodes_.front();
}

const MarkerNode* MarkerMap::FindNode(int key) const {
  auto it = node_index_.find(key);
  return it == node_index_.end() ? nullptr : &nodes_[it->second];
}

const MarkerNode* MarkerMap::NearestNode(int id, const Eigen::Vector2d& xy_map,
                                         double max_distance_m) const {
  const int key = NearestIn(node_grid_, nodes_, id, xy_map, max_distance_m, {});
  return key < 0 ? nullptr : FindNode(key);
}

const PhotoRecord* MarkerMap::FindPhoto(int number) const {
  auto it = photo_index_.find(number);
  return it == photo_index_.end() ? nullptr : &photos_[it->second];
}

void MarkerMap::set_client_state(nlohmann::json state) {
  assert(state.is_object());
  client_state_ = std::move(state);
}

void MarkerMap::AddSighting(MarkerNode& node, const Observation& observation) {
  node.observations.push_back(observation);
  if (node.key == 0) return;  // the origin defines the frame: its pose never moves
  node.sum_xy += observation.T_map_marker.translation().head<2>();
  node.T_map_marker = observation.T_map_marker;
  node.T_map_marker.translation().head<2>() = node.sum_xy / node.times_seen();
}

Association MarkerMap::AddObservation(const Observation& observation, int id,
                                      std::vector<int>& taken) {
  const Eigen::Vector2d xy = observation.T_map_marker.translation().head<2>();
  const double range_m = observation.T_camera_marker.translation().norm();
  const double gate =
      options_.association_gate_m + options_.association_gate_per_m2 * range_m * range_m;
  const int detection = observation.detection;

  if (const int key = NearestIn(node_grid_, nodes_, id, xy, gate, taken); key >= 0) {
    MarkerNode& node = nodes_[node_index_.at(key)];
    GridErase(node_grid_, node);
    AddSighting(node, observation);
    GridInsert(node_grid_, node);
    taken.push_back(key);
    return {detection, key, Association::Kind::kMatched};
  }
  // Near a node already taken in this photo: the same marker twice is a detector artefact.
  if (NearestIn(node_grid_, nodes_, id, xy, gate, {}) >= 0) {
    return {detection, -1, Association::Kind::kDuplicate};
  }
  if (options_.new_marker_min_gates > 1.0 &&
      NearestIn(node_grid_, nodes_, id, xy, options_.new_marker_min_gates * gate, {}) >= 0) {
    return {detection, -1, Association::Kind::kNearNode};
  }

  const int candidate_key = NearestIn(candidate_grid_, candidates_, id, xy, gate, taken);
  MarkerNode* candidate = nullptr;
  if (candidate_key >= 0) {
    candidate = &candidates_[candidate_index_.at(candidate_key)];
    GridErase(candidate_grid_, *candidate);
  } else {
    MarkerNode fresh;
    fresh.key = next_key_++;
    fresh.id = id;
    fresh.turns = observation.turns;
    candidate_index_[fresh.key] = static_cast<int>(candidates_.size());
    candidates_.push_back(std::move(fresh));
    candidate = &candidates_.back();
  }
  AddSighting(*candidate, observation);
  taken.push_back(candidate->key);
  if (candidate->times_seen() < options_.sightings_to_confirm) {
    GridInsert(candidate_grid_, *candidate);
    return {detection, candidate->key, Association::Kind::kCandidate};
  }
  // Promote: move the candidate into the map.
  const int key = candidate->key;
  node_index_[key] = static_cast<int>(nodes_.size());
  nodes_.push_back(std::move(*candidate));
  GridInsert(node_grid_, nodes_.back());
  candidates_.erase(candidates_.begin() + candidate_index_.at(key));
  candidate_index_.clear();
  for (size_t i = 0; i < candidates_.size(); ++i) {
    candidate_index_[candidates_[i].key] = static_cast<int>(i);
  }
  return {detection, key, Association::Kind::kConfirmed};
}

namespace {

Observation MakeObservation(const PhotoRecord& photo, int detection, const CameraMount& mount) {
  const markers::MarkerDetection& d = photo.detections[detection];
  Observation o;
  o.photo = photo.number;
  o.detection = detection;
  o.T_camera_marker = d.T_camera_marker;
  o.robot = photo.robot;
  o.pan_rad = photo.pan_rad;
  o.T_map_marker = MapFromMarker(photo.robot, mount, photo.pan_rad, d.T_camera_marker);
  o.points = d.points;
  o.ambiguity = d.ambiguity;
  o.turns = photo.turns;
  return o;
}

}  // namespace

std::vector<Association> MarkerMap::AddFirstPhoto(PhotoRecord photo, int origin_detection) {
  assert(!HasOrigin() && photos_.empty());
  assert(origin_detection >= 0 && origin_detection < static_cast<int>(photo.detections.size()));
  const markers::MarkerDetection& origin = photo.detections[origin_detection];
  assert(origin.id >= 1 && origin.id <= markers::kNumMarkerIds);

  const Eigen::Isometry3d T_map_origin =
      localise::OriginAnchor(origin.T_camera_marker, options_.mount, photo.pan_rad);
  origin_height_m_ = T_map_origin.translation().z();
  photo.robot =
      RobotFromMarker(T_map_origin, options_.mount, photo.pan_rad, origin.T_camera_marker);

  MarkerNode node;
  node.key = next_key_++;
  node.id = origin.id;
  node.T_map_marker = T_map_origin;
  node.turns = photo.turns;
  Observation first = MakeObservation(photo, origin_detection, options_.mount);
  node.observations.push_back(first);
  node_index_[node.key] = 0;
  nodes_.push_back(std::move(node));
  GridInsert(node_grid_, nodes_.front());
  return AddPhoto(std::move(photo));
}

std::vector<Association> MarkerMap::AddPhoto(PhotoRecord photo) {
  assert(HasOrigin());
  assert(photos_.empty() || photo.number > photos_.back().number);
  std::vector<Association> result;
  // In AddFirstPhoto the origin's own detection is already on the origin node.
  const bool first = photos_.empty();
  std::vector<int> taken;
  if (first) taken.push_back(0);
  for (int i = 0; i < static_cast<int>(photo.detections.size()); ++i) {
    const int id = photo.detections[i].id;
    if (first && Origin().observations.front().detection == i) {
      result.push_back({i, 0, Association::Kind::kMatched});
      continue;
    }
    if (id < 1 || id > markers::kNumMarkerIds) {
      result.push_back({i, -1, Association::Kind::kUnknownId});
      continue;
    }
    result.push_back(AddObservation(MakeObservation(photo, i, options_.mount), id, taken));
  }
  photo_index_[photo.number] = static_cast<int>(photos_.size());
  photos_.push_back(std::move(photo));
  return result;
}

void MarkerMap::IndexAll() {
  node_index_.clear();
  candidate_index_.clear();
  node_grid_.clear();
  candidate_grid_.clear();
  photo_index_.clear();
  for (size_t i = 0; i < nodes_.size(); ++i) {
    node_index_[nodes_[i].key] = static_cast<int>(i);
    GridInsert(node_grid_, nodes_[i]);
  }
  for (size_t i = 0; i < candidates_.size(); ++i) {
    candidate_index_[candidates_[i].key] = static_cast<int>(i);
    GridInsert(candidate_grid_, candidates_[i]);
  }
  for (size_t i = 0; i < photos_.size(); ++i) photo_index_[photos_[i].number] = static_cast<int>(i);
}

}  // namespace otslam::map
