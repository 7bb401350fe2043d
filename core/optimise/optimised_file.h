// An optimised map on disk (map_thesis.json, map_joint.json beside a run's map.json), so that the
// result of each optimisation can be read back and compared without rerunning it. A plain JSON
// document (docs/map-format.md, "Optimised maps"): the method's Table 4.1 row, the placed markers
// with their uncertainty, the nodes that could not be placed, and one robot pose per map photo.
// It is a result, not a resumable map: the run goes on from map.json.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>

#include "core/map/map.h"
#include "core/optimise/optimise.h"

namespace otslam::optimise {

constexpr int kOptimisedMapFormatVersion = 1;

// `map` is the map that was optimised (for the photo numbers of `result.robot`).
nlohmann::json OptimisedMapToJson(const OptimisedMap& result, const map::MarkerMap& map);
// Written with io::WriteFileAtomically; throws std::system_error when it cannot be written.
void SaveOptimisedMap(const std::filesystem::path& file, const OptimisedMap& result,
                      const map::MarkerMap& map);

}  // namespace otslam::optimise
