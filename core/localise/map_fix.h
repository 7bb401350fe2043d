// Localising against the whole map built so far (beyond the thesis). The thesis localises from
// the origin marker (eq. 3.4) or by chaining through a marker of the previous photo (3.5-3.6),
// and takes that one marker's pose as the camera's. Far away that is poor: a marker's facing is
// read to a few degrees at 2-3 m, and the camera's position swings sideways by range times that
// (the L-shaped room's 4 m arm: fixes 20 cm apart from one stop to the next). Here every marker
// of the photo that pairs with a confirmed map marker of its ID, near where dead reckoning puts
// it, takes part: their positions in the robot's frame (bearing and range, read well) and their
// facings (read worse the farther), weighted by range, with dead reckoning's pose and its
// uncertainty as a prior, in one small least-squares fit of the planar pose. The association
// gate grows with dead reckoning's uncertainty, so a robot whose chain of photos broke is found
// again by any known marker it sees, up to half the wall markers' spacing.
#pragma once

#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/geometry/pose2.h"
#include "core/localise/localise.h"
#include "core/markers/detection.h"

namespace otslam::localise {

// A planar robot pose with one sigma of its position (metres, in any direction) and heading.
struct PoseBelief {
  geometry::Pose2 pose;
  double position_sd_m = 0.0;
  double yaw_sd_rad = 0.0;
};

// A confirmed marker of the map: its key, ID and pose in the map frame M.
struct KnownMarker {
  int key = 0;
  int id = 0;
  Eigen::Isometry3d T_map_marker = Eigen::Isometry3d::Identity();
};

struct MapFixOptions {
  // One sigma of a sighting's floor position against its map marker's: the map's own error
  // plus the detector's range error, which grows with the square of the range.
  double position_sd_m = 0.03;
  double position_sd_per_m2 = 0.005;
  // One sigma of the facing a sighting reads, growing with range.
  double facing_sd_rad = 2.0 * M_PI / 180.0;
  double facing_sd_per_m_rad = 1.5 * M_PI / 180.0;
  // A view whose two planar poses fit about as well (MarkerDetection::ambiguity above this:
  // far markers seen face on) says little of the facing: at least this sigma.
  double ambiguous_above = 0.5;
  double ambiguous_facing_sd_rad = 20.0 * M_PI / 180.0;
  // A sighting pairs with the known marker of its ID that, taken alone, puts the robot nearest
  // to the prior's position: the robot's heading from the marker's facing and the prior's,
  // weighted by their sigmas, its position from the marker's place and that heading. Within
  // gate_sigmas times the prior's position sigma plus the range times that heading's sigma,
  // clamped to [min_gate_m, max_gate_m] (keep the largest under half the spacing of same-ID
  // markers), the facing's heading within facing_gate_rad of the prior's.
  double gate_sigmas = 3.0;
  double min_gate_m = 0.15;
  double max_gate_m = 0.35;
  double facing_gate_rad = 45.0 * M_PI / 180.0;
  // After the fit, a sighting whose residual (position and facing, in sigmas, root of the sum
  // of squares) exceeds this is taken for a wrong pairing and left out, the worst first.
  double max_residual_sigmas = 4.0;
  bool IsValid(std::string* error) const;
};

struct MapFix {
  PoseBelief belief;                            // after the fit
  std::vector<std::pair<size_t, int>> matches;  // (index into detections, known marker key)
};

// The robot's pose from the photo's detections (camera at `pan_rad` on `mount`) paired with
// `known` markers, fused with `prior`. Nothing when no detection pairs. Precondition:
// options.IsValid(), prior's sigmas positive.
std::optional<MapFix> FixAgainstMap(const PoseBelief& prior,
                                    const std::vector<markers::MarkerDetection>& detections,
                                    const CameraMount& mount, double pan_rad,
                                    const std::vector<KnownMarker>& known,
                                    const MapFixOptions& options);

}  // namespace otslam::localise
