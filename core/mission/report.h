// The files a run leaves for people and tools: the report (Markdown and JSON: Table 4.1's rows
// for both optimisations beside the thesis's figures, plus the ground-truth figures only a
// simulator has), trajectories in TUM format (readable by evo: `t x y z qx qy qz qw`) and the
// detection list as a tab-separated table.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "core/explore/explorer.h"
#include "core/mission/evaluate.h"
#include "core/mission/scenario.h"

namespace otslam::mission {

// One optimisation's row of Table 4.1 (optimise::OptimisationSummary, as the report shows it).
struct OptimisationFigures {
  bool ran = false;
  int markers = 0;       // markers placed
  int images = 0;        // photos whose views were used
  int observations = 0;  // marker views used
  int outliers = 0;      // views left out as not explained by the solution (joint only)
  int merged = 0;        // nodes found to be a marker mapped twice and merged (joint only)
  int iterations = 0;
  double rms_initial_px = 0.0;
  double rms_final_px = 0.0;
  double rms_final_map_px = 0.0;  // the final map through the final robot poses
  // Largest marker position uncertainty (1 sigma) along the thesis's map axes: X along the
  // origin's wall (= y_M), Z away from it (= -x_M).
  double max_sigma_thesis_x_m = 0.0;
  double max_sigma_thesis_z_m = 0.0;
  double seconds = 0.0;             // wall time of the optimisation
  std::string termination;          // the solver's words
  std::optional<Evaluation> truth;  // when ground truth is there
};

struct RunReport {
  std::string scenario;
  std::string backend;
  std::optional<long long> seed;  // --seed; none: the scenario file's own
  bool resumed = false;
  int markers_mapped = 0;
  int markers_true = 0;  // 0 without ground truth
  int images = 0;
  int collisions = 0;
  bool completed = false;
  std::string end_reason;
  double robot_seconds = 0.0;
  double wall_seconds = 0.0;
  std::optional<Evaluation> mapped_truth;  // the map as built, before any optimisation
  OptimisationFigures thesis;
  OptimisationFigures joint;
  std::vector<std::string> failures;  // unmet expectations, in words
  std::vector<std::string> files;     // what the run wrote, relative to its folder
};

// Fills report.failures from the expectations (the joint optimisation's figures are judged).
void CheckExpectations(const Expectations& expect, bool have_truth, RunReport& report);

std::string ReportMarkdown(const RunReport& report);
nlohmann::json ReportJson(const RunReport& report);

// TUM trajectory: one line per pose, `t x y z qx qy qz qw`, z = 0 and the yaw as a quaternion.
std::string TumTrajectory(const std::vector<StampedPose>& poses);
// One row per detection: photo, stamp, pan, pose source, ID, index in photo, the 12 pixel
// coordinates, centroid, t (m), rotation vector (rad), reprojection RMS, ambiguity.
std::string DetectionsTable(const std::vector<explore::PhotoRecord>& photos);

}  // namespace otslam::mission
