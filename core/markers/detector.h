// Finds order-type markers in a photo (thesis sections 2.2 and 3.4, made robust and fast). The
// pipeline is a short list of named stages, each timed:
//   grey       8-bit grey from BGR
//   decimate   the image shrunk by `decimate` (area average) for the candidate search only
//   threshold  a local threshold: the mid-grey of each tile's 3x3-tile neighbourhood where that
//              neighbourhood has contrast, spread into flat tiles from their nearest contrasty
//              neighbour, so uneven lighting and large black squares both segment correctly
//   contours   outer borders of the dark regions and their holes' areas (region_borders.h:
//              the borders cv::findContours follows, without its memory per border)
//   quads      dark convex quadrilaterals with four corners inside the image and a light hole
//   refine     at full resolution: each side of the square is a line fitted (principal
//              component, weighted by contrast) to the sub-pixel mid-grey crossings of grey-level
//              profiles across it, in undistorted coordinates; the corners are the lines'
//              intersections. The triangle is then found on the square's interior resampled in
//              model coordinates (square_interior.h), its vertex nearest the centre on the centre
//   identify   order type of the six points -> ID 1..4 (or 5) and the model labels; a known
//              marker's triangle must match the model's (vertices and area), and its two label
//              points are then the model's through the homography of the square's corners; an
//              unknown one's triangle must show straight sides of its own
//   pose       homography, both planar solutions, Levenberg-Marquardt with lens distortion
#pragma once

#include <map>
#include <string>
#include <utility>
#include <vector>

#include "core/camera/camera_model.h"
#include "core/markers/detection.h"
#include "core/markers/pose.h"

namespace otslam::markers {

struct DetectorOptions {
  // Candidate search runs on the image shrunk by this factor (1: full resolution). Vertices are
  // always refined on the full-resolution image.
  int decimate = 2;
  // Threshold tiles, in pixels of the search image; each threshold looks at 3x3 tiles.
  int tile_px = 4;
  // Grey levels (0..255) a tile neighbourhood must span to set its own threshold; flatter tiles
  // take the threshold of their nearest neighbour that has it. Ink on paper spans about 90 grey
  // levels even at 40 % light; 40 keeps most of a textured floor's speckle out of the contour
  // search (which it slowed by half at 24) while a marker at a sixth of full light still passes.
  int min_contrast = 40;
  // Shortest side of the black square, full-resolution pixels.
  double min_side_px = 12.0;
  // Square corners must lie at least this far inside the image, full-resolution pixels.
  double border_px = 3.0;
  // Each vertex of the triangle found inside the square may miss the model's (for the third
  // vertex: the square's centre) by this fraction of the side, measured in the square's own
  // (model) coordinates.
  double max_vertex_offset = 0.06;
  // Half-length of the grey-level profiles across an edge, full-resolution pixels; also bounds
  // how far the coarse outline may sit from the true edge.
  double edge_search_px = 2.5;
  // The edges' second pass by pixel sums (EdgeFitOptions::pixel_sums; docs/detector.md, "Edges
  // by pixel sums"): off, as on the simulator's 2x2 photos it reads near-frontal distant markers'
  // facing worse than the area profiles.
  bool edge_pixel_sums = false;

  // Black square side in metres for the pose, per ID where given, else marker_side_m.
  double marker_side_m = 0.10;
  std::map<int, double> marker_side_m_by_id;

  PoseOptions pose;

  double SideForId(int id) const;
  bool IsValid(std::string* error) const;
};
DetectorOptions DefaultDetectorOptions();

// Wall-clock milliseconds spent in each stage of one DetectMarkers call (steady_clock).
struct DetectorStageTimes {
  double grey_ms = 0.0;
  double decimate_ms = 0.0;
  double threshold_ms = 0.0;
  double contours_ms = 0.0;
  double quads_ms = 0.0;
  double refine_ms = 0.0;
  double identify_ms = 0.0;
  double pose_ms = 0.0;
  int candidates = 0;  // quads that reached the refine stage

  double TotalMs() const;
  // (stage name, milliseconds) in pipeline order, for printing.
  std::vector<std::pair<std::string, double>> Stages() const;
};

// Every marker in `image` (8-bit grey or BGR). If the image size differs from the camera
// model's, the model is scaled to it (same lens, see CameraModel::ScaledTo); a different aspect
// ratio throws std::invalid_argument, as does another pixel type or invalid options.
// Detections are sorted by centroid x; index_in_photo counts them per ID in that order. For
// kUnknownMarkerId the points follow the canonical order-type labelling and the pose comes from
// the square's corners alone (its rotation about the normal is then arbitrary).
std::vector<MarkerDetection> DetectMarkers(const cv::Mat& image, const camera::CameraModel& camera,
                                           const DetectorOptions& options,
                                           DetectorStageTimes* times = nullptr);

}  // namespace otslam::markers
