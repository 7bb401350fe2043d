// The marker map (thesis §3.8): one node per physical marker, found again by ID and a gate on
// its global position, because IDs repeat (only four exist). A node keeps the thesis's record:
// ID, orientation relative to the origin, global pose MG, running sums of its floor position,
// times seen, evasions done when first seen, and every observation with what produced it. New
// sightings wait as candidates until seen `sightings_to_confirm` times (the thesis's guard
// against false positives) and are never reported as mapped before that. The photo log (the
// thesis's detection list, lista.dat) is kept too, so a map file alone can resume a run and
// feed both optimisations. Frames: docs/conventions.md (map frame M).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <nlohmann/json.hpp>
#include <string>
#include <unordered_map>
#include <vector>

#include "core/geometry/pose2.h"
#include "core/map/frames.h"
#include "core/markers/detection.h"

namespace otslam::map {

struct MapOptions {
  double association_gate_m = 0.10;  // thesis: the marker's size
  // Ours: the gate grows by this times the sighting's squared range (metres per square metre).
  // A far sighting lands farther off, by range times the robot's heading error: in the
  // L-shaped room, sightings more than 10 cm from their own node became second nodes of the
  // same marker (the origin among them), each placed from its own views. 0: the thesis's fixed
  // gate.
  double association_gate_per_m2 = 0.0;
  // Ours: a sighting beyond the gate of every node of its ID, but within this many gates of one,
  // is neither that node nor a new marker: it is logged, not mapped (Association::kNearNode).
  // Re-seen from afar at the end of the L-shaped room's loop, when the map's estimate of the
  // robot had drifted 15-20 cm, the origin itself landed 18 cm from its node (seed 8, from
  // 3.5-3.6 m: gate 16.5 cm) and became a second node 9 cm from it after the joint BA, too far
  // apart to merge. Two markers of one ID on one wall are 0.7 m apart or more, 0.42 m across a
  // corner. 1: every sighting beyond the gate is a new marker (the thesis's).
  double new_marker_min_gates = 1.0;
  int sightings_to_confirm = 2;  // thesis: seen at least twice
  double marker_side_m = 0.10;   // black square's side, for reprojection
  CameraMount mount;             // the camera on the robot (robot model)
  bool IsValid(std::string* error) const;
};

// One photo as the map logs it. Photos without detections are logged too (the trajectory).
struct PhotoRecord {
  int number = 0;         // hal::Photo::number, increasing
  geometry::Pose2 robot;  // C: the robot pose estimate in M when the photo was taken
  double pan_rad = 0.0;   // camera pan at the photo (positive left)
  int turns = 0;          // evasions done before this photo
  // The robot's stop (drive motions made before the photo): photos of one stop were taken from
  // one robot pose, only the pan differing. -1: not known (every photo its own stop).
  int stop = -1;
  std::vector<markers::MarkerDetection> detections;
};

// One sighting of a node: the thesis's observation record.
struct Observation {
  int photo = 0;      // PhotoRecord::number
  int detection = 0;  // index into that photo's detections
  Eigen::Isometry3d T_camera_marker = Eigen::Isometry3d::Identity();  // relative M
  geometry::Pose2 robot;                                              // C at the photo
  double pan_rad = 0.0;
  Eigen::Isometry3d T_map_marker = Eigen::Isometry3d::Identity();  // MG = C M (eq. 3.16)
  std::array<Eigen::Vector2d, markers::kPointsPerMarker> points;   // pixels, label order
  double ambiguity = 0.0;
  int turns = 0;
};

struct MarkerNode {
  int key = 0;  // stable number in order of first sighting; the origin is 0
  int id = 0;   // 1..4 (1: wall marker, others: obstacle markers)
  // x and y (floor) are the running mean of the sightings; height and rotation the latest.
  // The origin stays at MapFromOriginMarker(height) whatever its later sightings say.
  Eigen::Isometry3d T_map_marker = Eigen::Isometry3d::Identity();
  Eigen::Vector2d sum_xy = Eigen::Vector2d::Zero();  // running sums of x_M, y_M (metres)
  int turns = 0;                                     // evasions done when first seen
  std::vector<Observation> observations;             // in photo order

  int times_seen() const { return static_cast<int>(observations.size()); }
  // Facing direction relative to the origin's, radians (MarkerFacingYaw).
  double yaw_rad() const { return MarkerFacingYaw(T_map_marker); }
  Eigen::Vector2d xy() const { return T_map_marker.translation().head<2>(); }
};

// What became of one detection of a photo.
struct Association {
  enum class Kind {
    kMatched,    // a further sighting of a mapped node
    kConfirmed,  // a candidate's confirming sighting: it is a node from now on
    kCandidate,  // a sighting of a candidate not yet confirmed (new or known)
    kUnknownId,  // ID 5 (well-formed, none of the four): logged, not mapped
    kDuplicate,  // a second detection in one photo gated onto a node already taken
    kNearNode,   // beyond a node's gate but too near it for another marker: logged, not mapped
  };
  int detection = 0;
  int key = -1;  // the node or candidate, -1 for kUnknownId, kDuplicate and kNearNode
  Kind kind = Kind::kCandidate;
};
const char* AssociationKindName(Association::Kind kind);

class MarkerMap {
 public:
  // Precondition: options.IsValid().
  explicit MarkerMap(const MapOptions& options);

  // The first photo: detections[origin_detection] becomes the origin (the thesis's MG = I; here
  // MapFromOriginMarker at the height the camera sees it). The photo's robot pose is replaced by
  // the one the origin implies (eq. 3.4) and the rest of the photo is added as by AddPhoto.
  // Preconditions: !HasOrigin(), the detection exists and has ID 1..4.
  std::vector<Association> AddFirstPhoto(PhotoRecord photo, int origin_detection);
  // Every later photo, with the robot pose localisation estimated. Precondition: HasOrigin()
  // and photo.number greater than the last one's.
  std::vector<Association> AddPhoto(PhotoRecord photo);

  bool HasOrigin() const { return !nodes_.empty(); }
  const MarkerNode& Origin() const;  // Precondition: HasOrigin()
  double origin_height_m() const { return origin_height_m_; }

  // Confirmed nodes, the origin first, then in order of confirmation.
  const std::vector<MarkerNode>& Nodes() const { return nodes_; }
  // Sightings not yet confirmed (never part of the map).
  const std::vector<MarkerNode>& Candidates() const { return candidates_; }
  const MarkerNode* FindNode(int key) const;  // confirmed only; nullptr when none
  // The confirmed node of this ID nearest to `xy_map` within `max_distance_m`, or nullptr.
  const MarkerNode* NearestNode(int id, const Eigen::Vector2d& xy_map, double max_distance_m) const;

  const std::vector<PhotoRecord>& Photos() const { return photos_; }
  const PhotoRecord* FindPhoto(int number) const;
  const MapOptions& options() const { return options_; }

  // Whatever the caller needs to resume a run (exploration state, counters), saved with the
  // map verbatim. Must be a JSON object.
  const nlohmann::json& client_state() const { return client_state_; }
  void set_client_state(nlohmann::json state);

 private:
  friend class MapFileReader;
  struct Cell {
    int id;
    long long cx, cy;
    bool operator==(const Cell&) const = default;
  };
  struct CellHash {
    size_t operator()(const Cell& c) const;
  };
  // A per-ID grid of cell side = gate: a gated query looks at 3 x 3 cells, whatever the size.
  using Grid = std::unordered_map<Cell, std::vector<int>, CellHash>;

  Cell CellOf(int id, const Eigen::Vector2d& xy) const;
  void GridInsert(Grid& grid, const MarkerNode& node);
  void GridErase(Grid& grid, const MarkerNode& node);
  int NearestIn(const Grid& grid, const std::vector<MarkerNode>& list, int id,
                const Eigen::Vector2d& xy, double max_distance_m,
                const std::vector<int>& taken) const;
  Association AddObservation(const Observation& observation, int id, std::vector<int>& taken);
  void AddSighting(MarkerNode& node, const Observation& observation);
  void IndexAll();

  MapOptions options_;
  double origin_height_m_ = 0.0;
  int next_key_ = 0;
  std::vector<MarkerNode> nodes_;
  std::vector<MarkerNode> candidates_;
  std::unordered_map<int, int> node_index_;  // key -> index in nodes_
  std::unordered_map<int, int> candidate_index_;
  Grid node_grid_;
  Grid candidate_grid_;
  std::vector<PhotoRecord> photos_;
  std::unordered_map<int, int> photo_index_;  // number -> index in photos_
  nlohmann::json client_state_ = nlohmann::json::object();
};

}  // namespace otslam::map
