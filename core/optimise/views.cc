#include "core/optimise/views.h"

#include <cmath>
#include <numeric>
#include <set>

namespace otslam::optimise {

std::array<double, 6> ToPoseBlock(const Eigen::Isometry3d& pose) {
  const Eigen::AngleAxisd aa(pose.linear());
  const Eigen::Vector3d r = aa.angle() * aa.axis();
  const Eigen::Vector3d& t = pose.translation();
  return {r.x(), r.y(), r.z(), t.x(), t.y(), t.z()};
}

Eigen::Isometry3d FromPoseBlock(const double block[6]) {
  const Eigen::Vector3d r(block[0], block[1], block[2]);
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  const double angle = r.norm();
  if (angle > 0.0) pose.linear() = Eigen::AngleAxisd(angle, r / angle).toRotationMatrix();
  pose.translation() = Eigen::Vector3d(block[3], block[4], block[5]);
  return pose;
}

const OptimisedMarker* OptimisedMap::Find(int key) const {
  for (const OptimisedMarker& m : markers) {
    if (m.key == key) return &m;
  }
  return nullptr;
}

std::vector<map::MapMarker> OptimisedMap::AsMapMarkers() const {
  std::vector<map::MapMarker> out;
  for (const OptimisedMarker& m : markers) out.push_back({m.key, m.id, m.T_map_marker});
  return out;
}

std::vector<View> CollectViews(const map::MarkerMap& map, double max_ambiguity, int* dropped) {
  std::vector<View> views;
  int left_out = 0;
  std::unordered_map<int, int> photo_index;
  for (size_t i = 0; i < map.Photos().size(); ++i) {
    photo_index[map.Photos()[i].number] = static_cast<int>(i);
  }
  for (size_t n = 0; n < map.Nodes().size(); ++n) {
    for (const map::Observation& o : map.Nodes()[n].observations) {
      if (o.ambiguity > max_ambiguity) {
        ++left_out;
        continue;
      }
      views.push_back({photo_index.at(o.photo), static_cast<int>(n), &o});
    }
  }
  if (dropped) *dropped = left_out;
  return views;
}

std::vector<int> StopOfPhoto(const map::MarkerMap& map, int* stops) {
  const std::vector<map::PhotoRecord>& photos = map.Photos();
  std::vector<int> stop_of_photo(photos.size());
  int count = 0;
  for (size_t p = 0; p < photos.size(); ++p) {
    const bool same = p > 0 && photos[p].stop >= 0 && photos[p].stop == photos[p - 1].stop;
    stop_of_photo[p] = same ? stop_of_photo[p - 1] : count++;
  }
  *stops = count;
  return stop_of_photo;
}

std::vector<bool> LinkedToOrigin(const std::vector<View>& views, int nodes,
                                 const std::vector<int>& stop_of_photo, int stops) {
  // Union-find over nodes [0, nodes) and stops [nodes, nodes + stops).
  std::vector<int> parent(nodes + stops);
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](int a) {
    while (parent[a] != a) a = parent[a] = parent[parent[a]];
    return a;
  };
  for (const View& v : views) parent[find(v.node)] = find(nodes + stop_of_photo[v.photo]);
  std::vector<bool> linked(nodes, false);
  std::set<int> seen;
  for (const View& v : views) seen.insert(v.node);
  if (nodes == 0) return linked;
  const int root = find(0);
  for (int n = 0; n < nodes; ++n) linked[n] = seen.count(n) && find(n) == root;
  return linked;
}

double ReprojectionRms(const std::vector<View>& views, const camera::CameraModel& camera,
                       const std::vector<MarkerPoints>& points_of_node,
                       const std::function<Eigen::Isometry3d(const View&)>& camera_from_marker) {
  double sum = 0.0;
  int count = 0;
  for (const View& v : views) {
    const Eigen::Isometry3d pose = camera_from_marker(v);
    for (int j = 0; j < markers::kPointsPerMarker; ++j) {
      const Eigen::Vector3d p = pose * points_of_node[v.node][j];
      // A point behind the camera has no pixel; count it as far off as the image is wide.
      const double error = p.z() > 1e-6
                               ? (camera.Project(p) - v.observation->points[j]).squaredNorm()
                               : static_cast<double>(camera.width) * camera.width;
      sum += error;
      ++count;
    }
  }
  return count ? std::sqrt(sum / count) : 0.0;
}

std::vector<MarkerPoints> NodePoints(const map::MarkerMap& map) {
  std::vector<MarkerPoints> out;
  for (const map::MarkerNode& n : map.Nodes()) {
    out.push_back(markers::MarkerFramePoints(n.id, map.options().marker_side_m));
  }
  return out;
}

OptimisedMap StartResult(const map::MarkerMap& map, const std::string& method,
                         const std::vector<View>& views) {
  OptimisedMap result;
  result.summary.method = method;
  for (const map::PhotoRecord& p : map.Photos()) result.robot.push_back(p.robot);
  std::set<int> photos;
  for (const View& v : views) photos.insert(v.photo);
  result.summary.images = static_cast<int>(photos.size());
  result.summary.observations = static_cast<int>(views.size());
  if (!map.HasOrigin()) {
    result.summary.termination = "nothing to optimise: the map has no origin";
  } else if (views.empty()) {
    result.summary.termination = "nothing to optimise: no observations";
  }
  return result;
}

void FinishSigmas(OptimisationSummary& summary, const std::vector<OptimisedMarker>& markers) {
  summary.markers = static_cast<int>(markers.size());
  for (const OptimisedMarker& m : markers) {
    // Thesis x runs along y_M, thesis z along -x_M.
    summary.max_sigma_thesis_x_m = std::max(summary.max_sigma_thesis_x_m, m.sigma_xy_m.y());
    summary.max_sigma_thesis_z_m = std::max(summary.max_sigma_thesis_z_m, m.sigma_xy_m.x());
  }
}

}  // namespace otslam::optimise
