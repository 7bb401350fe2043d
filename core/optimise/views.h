// What both optimisations read from a map: every view (one observation of a confirmed node) with
// the indices of its photo and node, which nodes a chain of shared photos links to the origin,
// and the reprojection RMS of a set of views under given poses. Internal to core/optimise.
#pragma once

#include <Eigen/Geometry>
#include <functional>
#include <vector>

#include "core/camera/camera_model.h"
#include "core/map/map.h"
#include "core/optimise/optimise.h"
#include "core/optimise/reprojection.h"

namespace otslam::optimise {

struct View {
  int photo = 0;  // index into map.Photos()
  int node = 0;   // index into map.Nodes()
  const map::Observation* observation = nullptr;
};

// Views of confirmed nodes whose ambiguity is at most `max_ambiguity`; `dropped` counts the rest.
std::vector<View> CollectViews(const map::MarkerMap& map, double max_ambiguity, int* dropped);

// The stop of each photo (index into map.Photos()), numbered 0 .. *stops - 1: consecutive photos
// of one robot stop (map::PhotoRecord::stop) were taken from one robot pose, only the pan
// differing, so the joint optimisation gives them one pose. That also links the markers seen
// before a pan to those seen after it.
std::vector<int> StopOfPhoto(const map::MarkerMap& map, int* stops);

// For each node: true when its views link it to the origin (node 0) through shared stops.
std::vector<bool> LinkedToOrigin(const std::vector<View>& views, int nodes,
                                 const std::vector<int>& stop_of_photo, int stops);

// RMS over the six points of every view, pixels, with the view's camera <- marker pose given.
double ReprojectionRms(const std::vector<View>& views, const camera::CameraModel& camera,
                       const std::vector<MarkerPoints>& points_of_node,
                       const std::function<Eigen::Isometry3d(const View&)>& camera_from_marker);

// The six marker-frame points of each node (by node index), for the map's marker side.
std::vector<MarkerPoints> NodePoints(const map::MarkerMap& map);

// The parts of an OptimisedMap both methods fill the same way: an empty result for a map with
// nothing to optimise, the counts, and the robot poses as the map has them.
OptimisedMap StartResult(const map::MarkerMap& map, const std::string& method,
                         const std::vector<View>& views);
void FinishSigmas(OptimisationSummary& summary, const std::vector<OptimisedMarker>& markers);

}  // namespace otslam::optimise
