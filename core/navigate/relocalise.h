// Where am I in a saved map, from nothing ("kidnapped robot")? Wall markers all carry ID 1, so
// one sighting fits every wall marker of the map; what identifies the place is the
// constellation: the IDs of the markers seen from one stop and their poses relative to the
// robot. Every pairing of a seen marker with a map marker of its ID proposes a robot pose; each
// proposal is scored by the seen markers that land on a map marker of their ID (position and
// facing; a rare ID weighs more), refined by a rigid fit over those, and charged for map
// markers it says the camera should have seen but did not. Proposals that agree are merged; the
// best is chosen only when no rival explains the photos about as well (a symmetric room seen from
// its middle does not say which end is which): then the answer is "ambiguous" and the robot must
// not move on it.
#pragma once

#include <string>
#include <vector>

#include "core/camera/camera_model.h"
#include "core/geometry/pose2.h"
#include "core/localise/localise.h"
#include "core/markers/detection.h"
#include "core/navigate/layout.h"

namespace otslam::navigate {

// One detection taken into the robot's base frame (the photos of one stop differ only in pan).
struct SeenMarker {
  int id = 1;
  int photo = 0;         // the photo's number
  double pan_rad = 0.0;  // the camera pan it was seen at
  double range_m = 0.0;  // camera to marker
  Eigen::Isometry3d T_base_marker = Eigen::Isometry3d::Identity();
};
std::vector<SeenMarker> SeenInPhoto(const std::vector<markers::MarkerDetection>& detections,
                                    const localise::CameraMount& mount, double pan_rad, int photo);

// One physical marker is often in two photos of a sweep: sightings of one ID closer than
// `same_marker_m` (robot frame, floor) are one marker, kept as its nearest sighting (the most
// accurate: pose errors grow with range).
std::vector<SeenMarker> MergeSightings(const std::vector<SeenMarker>& seen, double same_marker_m);

struct RelocaliseOptions {
  double same_marker_m = 0.08;  // MergeSightings
  // A seen marker matches a map marker of its ID when a candidate pose puts it this close, its
  // face turned within facing_gate_rad (map-building errors are a few centimetres).
  double match_gate_m = 0.15;
  double facing_gate_rad = 40.0 * M_PI / 180.0;
  // Candidates closer than this are the same answer.
  double same_pose_m = 0.10;
  double same_pose_rad = 10.0 * M_PI / 180.0;
  // The chosen candidate must explain at least this many seen markers...
  int min_matched = 2;
  // ... and beat every other candidate's score by this much (score = the matched markers'
  // weights - miss_cost x the missed markers' weights; an ID carried by n of the map's N markers
  // weighs 1 + log2(N / n)); less is ambiguous.
  double min_margin = 1.0;
  double miss_cost = 0.5;
  // A map marker counts as missed when the candidate pose puts it in a photo's view, not hidden
  // behind a box, with its face turned toward the camera within this angle and within this
  // range (beyond the detector's sure range a miss says nothing).
  double expect_max_range_m = 1.2;
  double expect_min_range_m = 0.30;
  double expect_facing_rad = 45.0 * M_PI / 180.0;
  double expect_margin_px = 40.0;  // the marker's centre this far inside the image
  bool IsValid(std::string* error) const;
};

struct Candidate {
  geometry::Pose2 pose;     // the robot (base frame B) in the map frame M
  int matched = 0;          // seen markers explained
  int missed = 0;           // map markers that should have been seen and were not
  double score = 0.0;       // see RelocaliseOptions::min_margin
  double residual_m = 0.0;  // RMS floor distance between matched seen and map markers
  std::vector<std::pair<int, int>> matches;  // (index into seen, map marker key)
  std::vector<int> missed_keys;
};

struct Relocalisation {
  enum class Verdict { kLocalised, kAmbiguous, kNoMatch };
  Verdict verdict = Verdict::kNoMatch;
  std::string why;                    // for a person: what was decided, and why
  std::vector<SeenMarker> seen;       // the sightings merged: what Candidate::matches index
  std::vector<Candidate> candidates;  // distinct answers, best first
  const Candidate* chosen() const {
    return verdict == Verdict::kLocalised ? &candidates.front() : nullptr;
  }
};
const char* VerdictName(Relocalisation::Verdict verdict);

// A pose for a person: "(x, y) cm, yaw deg".
std::string PoseText(const geometry::Pose2& p);

// What the camera is and where photos were taken from, to tell which map markers were in view.
struct ViewModel {
  camera::CameraModel camera = camera::ThesisCamera();
  localise::CameraMount mount;
  std::vector<double> pans_rad;  // every pan a photo was taken at during this stop
};

// Precondition: options.IsValid(). `layout` hides markers behind boxes (may be empty).
Relocalisation Relocalise(const std::vector<SeenMarker>& seen,
                          const std::vector<MapMarkerPose>& map_markers, const Layout& layout,
                          const ViewModel& view, const RelocaliseOptions& options);

// Where the robot may be after a timed motion from a known pose: the motion's prediction and how
// far from it the truth may lie.
struct PoseGate {
  geometry::Pose2 predicted;
  double distance_m = 0.10;
  double yaw_rad = 0.2;
};

// Relocalise among the poses within `gate` only (tracking along a route): a far pose that fits
// the few wall markers of one photo as well is not a candidate, so it is never taken, and two
// distinct answers within the gate are still ambiguous. The prediction itself is tried too.
Relocalisation RelocaliseNear(const std::vector<SeenMarker>& seen,
                              const std::vector<MapMarkerPose>& map_markers, const Layout& layout,
                              const ViewModel& view, const RelocaliseOptions& options,
                              const PoseGate& gate);

// The verdict on `result.candidates` (best first): no match when the best explains fewer than
// min_matched markers, ambiguous when another scores within min_margin of it. Relocalise ends
// with it; callers that drop candidates (for contradicting earlier evidence) decide again.
void Decide(Relocalisation& result, const RelocaliseOptions& options);

// The robot pose and the markers matched at it, for any pose (a known or predicted one): the
// scoring Relocalise applies to each candidate, without the search. Used after every stop.
Candidate ScorePose(const geometry::Pose2& pose, const std::vector<SeenMarker>& seen,
                    const std::vector<MapMarkerPose>& map_markers, const Layout& layout,
                    const ViewModel& view, const RelocaliseOptions& options);

}  // namespace otslam::navigate
