// The map on disk: a JSON document (docs/map-format.md) holding everything a run needs to go on
// after a stop: options, the photo log with every detection, nodes, candidates and the caller's
// own state. It is rewritten atomically after every photo, so a killed run leaves the previous
// complete file. Also the thesis's two plain-text tables (lista.dat and Mapa.dat), in its units
// (centimetres, degrees) and its x-z plane.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "core/io/atomic_file.h"
#include "core/map/map.h"

namespace otslam::map {

constexpr int kMapFormatVersion = 1;

std::string MapToJson(const MarkerMap& map);
// Throws io::InputError (naming `origin` and the field) for malformed, truncated or
// inconsistent text, or a format_version newer than kMapFormatVersion.
MarkerMap MapFromJson(const std::string& text, const std::filesystem::path& origin);

// The file's pose encodings (docs/map-format.md, "Poses"), for other files that hold map poses.
nlohmann::json PoseToJson(const Eigen::Isometry3d& pose);
nlohmann::json Pose2ToJson(const geometry::Pose2& pose);  // [x, y, yaw]

// Written with io::WriteFileAtomically.
void SaveMap(const std::filesystem::path& file, const MarkerMap& map);
// SaveMap of one growing map again and again (a run saves it after every photo), the same bytes,
// each photo encoded once: its text is kept for the next save, since photos are only appended
// (encoding the whole photo log at every save made a run's saving quadratic in its photos).
class MapSaver {
 public:
  explicit MapSaver(std::filesystem::path file,
                    io::Durability durability = io::Durability::kPowerCut)
      : file_(std::move(file)), durability_(durability) {}
  void Save(const MarkerMap& map);

 private:
  std::filesystem::path file_;
  io::Durability durability_;
  std::vector<std::string> photo_texts_;  // of the map's first photos, as they stand in the file
  int last_number_ = 0;                   // the number of the last of those photos
  std::string text_;                      // the file's text, its buffer kept for the next save
};
// Throws io::InputError when the file cannot be read or is not a valid map.
MarkerMap LoadMap(const std::filesystem::path& file);

// The thesis's detection list: one row per detection of every photo (photo, ID, index, the 12
// pixel coordinates, R|t in cm, robot pose in the thesis's x-z plane). Tab-separated, '#' header.
std::string DetectionTable(const MarkerMap& map);
// The thesis's map: one row per confirmed node (key, ID, x, y, z in cm of the thesis's frame,
// orientation in degrees, times seen, turns).
std::string NodeTable(const MarkerMap& map);

}  // namespace otslam::map
