// The client's exploration (thesis sections 3.5.3, 3.7 and 4.1): the states of states.h driven
// on a hal::Robot. At every stop it takes a photo, picks a reference marker, localises the
// camera in the map frame, hands the photo to the map, and decides the next timed motion:
// orientation adjust, lateral adjust, advance or evasion. It sees only the HAL, the detector
// and the map (through the photo sink); never ground truth, so the same loop runs on the robot.
#pragma once

#include <deque>
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "core/explore/advance_drift.h"
#include "core/explore/box_clearance.h"
#include "core/explore/explore_options.h"
#include "core/explore/loop_area.h"
#include "core/explore/states.h"
#include "core/geometry/pose2.h"
#include "core/localise/map_fix.h"
#include "core/markers/detection.h"
#include "hal/robot.h"

namespace otslam::explore {

// How a photo's camera pose was found.
enum class PoseSource {
  kNone,       // not localised (no marker to go by, or the photo led to an adjust first)
  kOrigin,     // the origin marker in view: eq. 3.4 (or a map fix the origin took part in)
  kChained,    // through a marker also seen in the previous localised photo: eq. 3.5-3.6
  kMapped,     // ours: against the map's confirmed markers in view, fused with dead reckoning
  kSameStop,   // the robot has not moved since the last localised photo (only the pan changed)
  kPredicted,  // from the motion tables or G (eq. 3.7-3.8): no marker matched
};
const char* PoseSourceName(PoseSource source);

struct PhotoRecord {
  int number = 0;           // 1, 2, ... across the run (continues after a resume)
  double stamp_s = 0.0;     // robot clock
  double pan_rad = 0.0;     // commanded camera pan
  State state = State::kA;  // the state that took it (C_a, or C_m for the look before a turn)
  std::vector<markers::MarkerDetection> detections;
  std::optional<size_t> reference;  // index into detections
  // The detection that became the map's origin, on the photo that founded the map: the
  // reference, or (the reference beyond ExploreOptions::origin_max_range_m) the squarest wall
  // marker within that range.
  std::optional<size_t> origin;
  int evasions = 0;  // evasions done before the photo (the node's "turns")
  // Drive motions made before the photo: photos with the same stop were taken from one robot
  // pose, only the camera pan differing (the joint optimisation gives them one pose).
  int stop = 0;
  PoseSource source = PoseSource::kNone;
  Eigen::Isometry3d T_map_camera = Eigen::Isometry3d::Identity();  // valid when localised
  geometry::Pose2 base;                                            // robot pose in the map
  // The pose goes back to a marker fix (the origin, or a chain of markers) with no dead
  // reckoning in between; a predicted pose, and a chain from one, carry the motion's error.
  bool anchored = false;
  // Dead reckoning's or the fix's one sigma of the robot's position and heading at the photo.
  double position_sd_m = 0.0;
  double yaw_sd_rad = 0.0;
  // When the pose came from the origin marker (source kOrigin): its floor range in the photo.
  double origin_range_m = std::numeric_limits<double>::infinity();
  bool localised() const { return source != PoseSource::kNone; }
};

struct ExploreSummary {
  bool completed = false;  // the loop was closed (not a budget or an error)
  std::string end_reason;
  int photos = 0;
  int evasions = 0;
  double seconds = 0.0;                           // robot clock at the end
  std::optional<Eigen::Isometry3d> T_map_origin;  // the anchor, once the origin was chosen
};

class Explorer {
 public:
  using Detector = std::function<std::vector<markers::MarkerDetection>(const cv::Mat& image)>;
  // Receives every photo once its processing ends (localised or not); the map adds the
  // localised ones and saves itself. It answers which of the photo's detections are markers
  // seen for the first time, which the explorer then verifies with a second photo, the camera
  // panned toward them (section 3.7.6), so that they can be confirmed.
  using PhotoSink = std::function<std::vector<size_t>(const PhotoRecord& photo)>;
  // The map's confirmed markers as they stand, for localising against the whole map
  // (ExploreOptions::against_map). Without one, only the origin and chaining localise.
  using KnownMarkers = std::function<std::vector<localise::KnownMarker>()>;

  // Precondition: options.IsValid().
  Explorer(hal::Robot& robot, Detector detect, PhotoSink sink, ExploreOptions options);

  // Photos are numbered from first_photo_number (a resumed run continues the numbering).
  void SetFirstPhotoNumber(int number) { next_photo_number_ = number; }
  // A resumed run keeps the saved map's origin instead of choosing one.
  void SetOrigin(const Eigen::Isometry3d& T_map_origin) { T_map_origin_ = T_map_origin; }
  void SetKnownMarkers(KnownMarkers known) { known_markers_ = std::move(known); }
  // Observer of state changes, for progress displays and tests.
  void SetStateObserver(std::function<void(State from, State to)> observer) {
    observer_ = std::move(observer);
  }

  // Runs from C_in to C_fin. On a HAL error the motors are stopped and the summary says why.
  ExploreSummary Run();

 private:
  // One step per state; each fills in the facts Next() reads and returns false on a HAL error.
  bool CheckRobot(Facts& facts);
  bool TakePhoto(Facts& facts);
  bool CheckRange(Facts& facts);
  void PickReference();
  void CheckOrientation(Facts& facts);
  void CheckLateral(Facts& facts);
  // Ours (ExploreOptions::lateral_mapped_box_side_m): the least gap between the robot's sides
  // (left, right) and the boxes behind the map's obstacle markers, over the evasion distance
  // ahead of dead reckoning's pose; infinity where none is.
  std::array<double, 2> MappedBoxGaps() const;
  // keep_stop_pose: a robot that has not moved since an anchored photo keeps that photo's pose
  // (what localise.against_map does for every photo).
  void Localise(PhotoRecord& photo, bool keep_stop_pose = false);
  bool UpdateMap();
  bool CheckAhead(Facts& facts);
  bool OrientationAdjust();
  bool LateralAdjust();
  bool Advance();
  bool Evade();

  // `retake_empty`: a photo that shows no marker is taken once more, if the options say so.
  bool Capture(State state, double pan_rad, PhotoRecord& photo, bool retake_empty = true);
  // Which detections' squares have edges wider than ExploreOptions::blur_max_edge_px.
  std::vector<bool> Blurred(const cv::Mat& image,
                            const std::vector<markers::MarkerDetection>& detections) const;
  bool Drive(hal::Motion motion, double seconds);
  bool Fail(const std::string& what, const hal::Status& status);
  std::vector<size_t> Emit(const PhotoRecord& photo);
  bool Verify(const PhotoRecord& photo, const std::vector<size_t>& detections);
  bool SideLook(const PhotoRecord& photo);
  bool PanTo(double angle_rad, const char* why);
  std::optional<std::string> EndReason() const;
  // C_a's end check, and ours in C_c and C_k, before a move: true (and the facts and error_ set)
  // when the run is over. The thesis checks only before a photo, so a run whose loop had closed
  // (or whose budget was spent) drove one more motion before it ended.
  bool CheckEnd(Facts& facts);
  Eigen::Vector3d InBase(const markers::MarkerDetection& detection) const;
  std::optional<Eigen::Isometry3d> PredictedCamera(double pan_rad) const;
  std::optional<double> Miss(const Eigen::Isometry3d& T_map_camera, double pan_rad) const;
  bool FindOrigin(PhotoRecord& photo) const;
  bool FindChain(PhotoRecord& photo, bool anchored) const;
  bool FixOnMap(PhotoRecord& photo) const;
  // Dead reckoning's uncertainty after a motion: `advance_m` driven (either way) after turning
  // by `turn_rad` in place.
  void GrowUncertainty(double turn_rad, double advance_m);
  // Dead reckoning of a straight motion of `signed_m` (negative backward), curved by the drift
  // learned so far.
  geometry::Pose2 Straight(double signed_m) const;
  // One adjust turn's angle toward `sign` (+1 left), as last measured, else Table 3.3's.
  double AdjustTurnRad(int sign) const;
  bool MeasureRange(const char* why, std::optional<double>* distance_m);
  bool BackOff();
  void MeasureEvasion(double heading_error_rad);

  hal::Robot& robot_;
  Detector detect_;
  PhotoSink sink_;
  ExploreOptions options_;
  std::function<void(State, State)> observer_;
  KnownMarkers known_markers_;

  int next_photo_number_ = 1;
  int photos_ = 0;
  int evasions_ = 0;
  int motions_ = 0;     // drive motions so far (PhotoRecord::stop)
  LoopArea loop_area_;  // enclosed by the localised path
  bool loop_closed_ = false;
  bool moved_since_localised_ = true;
  std::string error_;
  std::optional<double> range_m_;  // the last ultrasonic reading at this stop

  PhotoRecord photo_;  // the photo being processed
  bool photo_emitted_ = false;
  std::deque<PhotoRecord> recent_;                 // the last localised photos, newest at the back
  std::optional<geometry::Pose2> predicted_base_;  // dead reckoning since the last localisation
  double predicted_position_sd_m_ = 0.0;           // its one sigma
  double predicted_yaw_sd_rad_ = 0.0;
  std::optional<Eigen::Isometry3d> T_map_origin_;
  int lateral_turn_sign_ = 0;        // +1: step to the left, -1: to the right
  bool lateral_blocked_ = false;     // the ultrasonic left no room for the last step
  double evasion_arc_scale_ = 1.0;   // arc time over the config's, from measured turns
  bool evasion_unmeasured_ = false;  // the last evasion's turn is still to be measured
  int orientation_turn_sign_ = 0;    // +1: turn left, -1: turn right
  // The facing error the adjust answers, when its reference measures turns
  // (ExploreOptions::turn_measure_max_range_m), and the same right after the adjust, until the
  // next motion.
  std::optional<double> pending_error_;
  std::optional<double> error_before_adjust_;
  // What one adjust turn did, last measured, right and left: a dragging side turns less
  // toward itself.
  std::optional<double> measured_turn_rad_[2];
  AdvanceDrift advance_drift_;
  // The facing error of the last photo that measured one (straight ahead, a reference in
  // view), the signed distance driven straight since, the turns made against the drift since,
  // and whether nothing else was done since (then the next facing error is a sample for
  // advance_drift_).
  std::optional<double> facing_before_straight_;
  double straight_since_facing_m_ = 0.0;
  double turned_since_facing_rad_ = 0.0;
  bool only_straight_since_facing_ = true;
  std::optional<geometry::Pose2> side_look_base_;  // where the last side look was taken
  int side_look_evasions_ = 0;                     // evasions done before it
};

}  // namespace otslam::explore
