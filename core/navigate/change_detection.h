// The room changed since it was mapped (thesis section 5.1: detect changes and update the map).
// At every stop, with the robot's pose known from the markers that still agree with the map, a
// marker the map says the camera should see but which is not there is "missing", and a marker
// seen where the map has nothing of its ID is "moved" (when the map has its ID elsewhere) or
// "new". A detector miss or a false detection must not rewrite the map, so a change is reported
// only once several stops agree on it, and a stop that sees the marker where the map has it
// cancels the votes against it. Then the map is updated (a new version: the
// marker moved, removed or added; the old versions are kept) and its layout rebuilt, so the
// route can be replanned around a box that moved. A missing marker's box stays an obstacle.
#pragma once

#include <string>
#include <vector>

#include "core/navigate/relocalise.h"

namespace otslam::navigate {

struct ChangeOptions {
  // Stops that must agree before a change is made. A marker seen where the map does not have
  // it is positive evidence; one not seen where it should be may only be the detector missing
  // it at range or at a slant, so a missing marker needs more stops.
  int confirmations = 2;
  int missing_confirmations = 3;
  double same_place_m = 0.12;    // sightings of one change closer than this agree
  int wall_marker_id = 1;        // walls do not move: only obstacle markers are tracked
  int min_matched_to_judge = 2;  // the stop's pose must rest on this many unchanged markers
  // A sighting says where a marker is only from this close (pose errors grow with range)...
  double evidence_max_range_m = 1.0;
  // ... and that it moved only when this far from where the map has it (closer, it is the
  // same marker seen poorly: its facing off the match gate).
  double min_move_m = 0.15;
  bool IsValid(std::string* error) const;
};

struct MapChange {
  enum class Kind { kMissing, kMoved, kNew };
  Kind kind = Kind::kMissing;
  int key = -1;  // the map marker (missing, moved); the new key for kNew
  int id = 0;
  Eigen::Vector2d from = Eigen::Vector2d::Zero();  // where the map had it (missing, moved)
  Eigen::Vector2d to = Eigen::Vector2d::Zero();    // where it was seen (moved, new)
  std::string Describe() const;
};

class ChangeDetector {
 public:
  // Precondition: options.IsValid().
  explicit ChangeDetector(ChangeOptions options) : options_(options) {}

  // One stop: the pose, the sightings (robot frame) and what the camera could see. Returns the
  // changes confirmed at this stop (usually none); `markers` is updated for them.
  std::vector<MapChange> Observe(const geometry::Pose2& pose, const std::vector<SeenMarker>& seen,
                                 std::vector<MapMarkerPose>& markers, const Layout& layout,
                                 const ViewModel& view, const RelocaliseOptions& relocalise);

  const std::vector<MapChange>& changes() const { return changes_; }  // all, in order

  // What the layout should be built from: `markers` and the markers found missing. A marker not
  // seen where it should be says nothing of its box, which may still be there with the marker
  // turned away or unreadable: the planner keeps clear of it (a marker seen elsewhere, moved, is
  // evidence, and its box moves with it).
  std::vector<MapMarkerPose> ObstacleMarkers(const std::vector<MapMarkerPose>& markers) const;

 private:
  struct Pending {
    MapChange change;
    int votes = 0;
  };
  void Vote(const MapChange& change, std::vector<MapChange>& confirmed);

  ChangeOptions options_;
  std::vector<Pending> pending_;
  std::vector<MapChange> changes_;
  std::vector<MapMarkerPose> missing_;
};

}  // namespace otslam::navigate
