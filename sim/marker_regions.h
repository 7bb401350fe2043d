// Where the markers are in a photo, before it is drawn: the renderer supersamples only these
// rectangles (the detector reads markers; the floor and walls around them are filtered
// textures, which one sample per pixel draws well) and so draws a photo for about the cost of
// one sample per pixel.
//
// A region covers a marker's black square, its quiet zone (unless the options leave it out) and a
// margin, as the lens shows them. Markers facing away from the camera get none. A marker crossing
// the camera's plane would project without bound: then the whole photo is the region.
#pragma once

#include <Eigen/Geometry>
#include <opencv2/core.hpp>
#include <span>
#include <vector>

#include "core/camera/camera_model.h"
#include "sim/world.h"

namespace otslam::sim {

struct MarkerRegionOptions {
  int margin_px = 4;  // beyond the quiet zone, pixels of the photo
  // Regions closer than this (pixels) are merged into their bounding rectangle, which draws
  // their shared surroundings once.
  int merge_gap_px = 8;
  // Whether a region holds the quiet zone; without it, the black square and the margin only.
  bool quiet_zone = true;
};

// Rectangles of `camera`'s image (disjoint, inside the image) holding every marker of `markers`
// (poses in the world frame) that faces the camera at `T_world_camera`. `pinhole` is the
// undistorted view the photo is drawn through (camera_warp.h): it bounds the rays a region can
// hold.
// The regions the renderer draws at 2x2 (RendererOptions::supersample_markers_only): each
// marker's black square and 4 px around it, where the detector reads its edges (its profiles
// reach 2 px out, their bilinear reads 3, the blur 1-2 more). The quiet zone beyond is plain
// paper, which one sample draws as well: without it the regions take a third less to draw, and
// render_bench --accuracy reads the same figures.
inline constexpr MarkerRegionOptions kSupersampledRegionOptions{
    .margin_px = 4, .merge_gap_px = 8, .quiet_zone = false};

std::vector<cv::Rect> MarkerRegions(const Eigen::Isometry3d& T_world_camera,
                                    const camera::CameraModel& camera,
                                    const camera::CameraModel& pinhole,
                                    std::span<const PlacedMarker> markers,
                                    const MarkerRegionOptions& options = {});

}  // namespace otslam::sim
