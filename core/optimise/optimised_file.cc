#include "core/optimise/optimised_file.h"

#include <cassert>

#include "core/io/atomic_file.h"
#include "core/map/map_file.h"

namespace otslam::optimise {

using nlohmann::json;

json OptimisedMapToJson(const OptimisedMap& result, const map::MarkerMap& map) {
  assert(result.robot.empty() || result.robot.size() == map.Photos().size());
  const OptimisationSummary& s = result.summary;
  json markers = json::array();
  for (const OptimisedMarker& m : result.markers) {
    markers.push_back({{"key", m.key},
                       {"id", m.id},
                       {"T_map_marker", map::PoseToJson(m.T_map_marker)},
                       {"sigma_xy_m", {m.sigma_xy_m.x(), m.sigma_xy_m.y()}}});
  }
  json robot = json::array();
  for (size_t i = 0; i < result.robot.size(); ++i) {
    robot.push_back(
        {{"photo", map.Photos()[i].number}, {"robot", map::Pose2ToJson(result.robot[i])}});
  }
  const json summary = {{"markers", s.markers},
                        {"images", s.images},
                        {"observations", s.observations},
                        {"dropped_ambiguous", s.dropped_ambiguous},
                        {"dropped_outliers", s.dropped_outliers},
                        {"merged_nodes", s.merged_nodes},
                        {"iterations", s.iterations},
                        {"rms_initial_px", s.rms_initial_px},
                        {"rms_final_px", s.rms_final_px},
                        {"rms_final_map_px", s.rms_final_map_px},
                        {"max_sigma_thesis_x_m", s.max_sigma_thesis_x_m},
                        {"max_sigma_thesis_z_m", s.max_sigma_thesis_z_m},
                        {"seconds", s.seconds},
                        {"converged", s.converged},
                        {"termination", s.termination}};
  return {{"format", "otslam-optimised-map"},
          {"format_version", kOptimisedMapFormatVersion},
          {"method", s.method},
          {"summary", summary},
          {"markers", markers},
          {"unplaced_keys", result.unplaced_keys},
          {"merged_keys", result.merged_keys},
          {"robot", robot}};
}

void SaveOptimisedMap(const std::filesystem::path& file, const OptimisedMap& result,
                      const map::MarkerMap& map) {
  io::WriteFileAtomically(file, OptimisedMapToJson(result, map).dump(1) + "\n");
}

}  // namespace otslam::optimise
