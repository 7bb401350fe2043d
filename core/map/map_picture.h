// The map as a person looks at it, PNG and SVG from one drawing (cairo): the map as built
// against the optimised one (thesis Fig. 4.2), and the final drawn map (Fig. 4.3: a wall line
// along each wall marker's face, a box of known size behind each obstacle marker, the bounds
// from the markers' min/max). Both are drawn in the thesis's x-z plane, in centimetres: x along
// the origin's wall (= y_M), z up the page (= -x_M), so the origin's wall is at the top and the
// room below it. Ground truth (simulator) and trajectories are optional overlays.
#pragma once

#include <Eigen/Geometry>
#include <filesystem>
#include <string>
#include <vector>

#include "core/geometry/pose2.h"
#include "core/map/map.h"

namespace otslam::map {

struct MapMarker {
  int key = 0;  // node key, or any label number for ground truth
  int id = 1;   // 1: wall marker; 2..4: obstacle markers
  Eigen::Isometry3d T_map_marker = Eigen::Isometry3d::Identity();
};
// The map's confirmed nodes.
std::vector<MapMarker> MapMarkers(const MarkerMap& map);

struct PictureOverlay {
  std::vector<MapMarker> truth;                  // true marker poses in M; empty: none
  std::vector<geometry::Pose2> trajectory;       // estimated robot poses, in order
  std::vector<geometry::Pose2> true_trajectory;  // true robot poses in M
};

struct PictureOptions {
  int width_px = 1200;        // the PNG's width (SVG: the same in points); height follows
  double box_side_m = 0.16;   // obstacle boxes drawn at obstacle markers (Fig. 4.3)
  double wall_line_m = 0.60;  // length of the wall line through each wall marker
  std::string title;          // above the plot; empty for the default
  bool IsValid(std::string* error) const;
};

// Either path may be empty (that format is skipped). Files are written atomically; throws
// std::system_error when one cannot be written. Precondition: options.IsValid().
void WriteComparisonPicture(const std::vector<MapMarker>& initial,
                            const std::vector<MapMarker>& optimised, const PictureOverlay& overlay,
                            const PictureOptions& options, const std::filesystem::path& png,
                            const std::filesystem::path& svg);
void WriteFinalMapPicture(const std::vector<MapMarker>& markers, const PictureOverlay& overlay,
                          const PictureOptions& options, const std::filesystem::path& png,
                          const std::filesystem::path& svg);

// An obstacle box of the final map, seen from above in the thesis plane (x, z), metres: a
// square with one side along `axis` (a unit vector).
struct ObstacleBox {
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  Eigen::Vector2d axis = Eigen::Vector2d::UnitX();
  int markers = 0;  // obstacle markers on it
};
// A box of side `side_m` behind each obstacle marker (ID other than 1), its front face centred
// on the marker. Markers whose boxes lie within half a side of each other are faces of one box:
// it is drawn once, at the mean of their centres and headings (a heading counts modulo 90
// degrees: any face may carry the marker).
std::vector<ObstacleBox> ObstacleBoxes(const std::vector<MapMarker>& markers, double side_m);

// The extent of a map as Fig. 4.3 bounds it: max - min of the markers' thesis x and z, metres.
Eigen::Vector2d MapExtent(const std::vector<MapMarker>& markers);

}  // namespace otslam::map
