#include "core/map/synthetic_scene.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <opencv2/calib3d.hpp>
#include <opencv2/core/eigen.hpp>
#include <random>

#include "core/markers/marker_model.h"

namespace otslam::map {

namespace {

// An upright marker at `centre` (world floor frame, z up) facing `normal` (into the room).
Eigen::Isometry3d WallMarkerInWorld(const Eigen::Vector3d& centre, const Eigen::Vector2d& normal) {
  const Eigen::Vector3d z(-normal.x(), -normal.y(), 0.0);  // into the surface
  const Eigen::Vector3d y(0.0, 0.0, -1.0);                 // down, as printed
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear().col(0) = y.cross(z);
  pose.linear().col(1) = y;
  pose.linear().col(2) = z;
  pose.translation() = centre;
  return pose;
}

struct WorldMarker {
  int id;
  Eigen::Isometry3d T_world_marker;
};

std::vector<WorldMarker> PlaceMarkers(const SceneOptions& o) {
  std::vector<WorldMarker> out;
  const double h = o.marker_height_m;
  const double lx = o.arena_m.x(), ly = o.arena_m.y();
  // The origin first: the middle marker of the wall at y = 0.
  auto wall = [&](Eigen::Vector2d from, Eigen::Vector2d to, Eigen::Vector2d normal) {
    const double length = (to - from).norm();
    const int n = std::max(1, static_cast<int>(std::floor(length / o.wall_marker_spacing_m)));
    for (int i = 0; i < n; ++i) {
      const Eigen::Vector2d p = from + (to - from) * ((i + 0.5) / n);
      out.push_back({1, WallMarkerInWorld({p.x(), p.y(), h}, normal)});
    }
  };
  wall({0, 0}, {lx, 0}, {0, 1});
  // Rotate the first wall's list so its middle marker is the origin.
  std::rotate(out.begin(), out.begin() + static_cast<long>(out.size() / 2), out.end());
  wall({lx, 0}, {lx, ly}, {-1, 0});
  wall({lx, ly}, {0, ly}, {0, -1});
  wall({0, ly}, {0, 0}, {1, 0});
  if (o.boxes) {
    const double half = 0.08;
    const Eigen::Vector2d centre(lx / 2, ly / 2);
    out.push_back({2, WallMarkerInWorld({centre.x() - 0.3 - half, centre.y(), h}, {-1, 0})});
    out.push_back({3, WallMarkerInWorld({centre.x() + 0.3 + half, centre.y(), h}, {1, 0})});
  }
  return out;
}

// The robot's loop: a rectangle `offset` inside the walls, counter-clockwise, starting in the
// middle of the bottom side heading +x (the origin on its right).
geometry::Pose2 PathPose(const SceneOptions& o, double s) {
  const double x0 = o.path_offset_m, y0 = o.path_offset_m;
  const double w = o.arena_m.x() - 2 * o.path_offset_m, hgt = o.arena_m.y() - 2 * o.path_offset_m;
  const double perimeter = 2 * (w + hgt);
  double d = std::fmod(s * perimeter + w / 2, perimeter);
  if (d < w) return {x0 + d, y0, 0.0};
  d -= w;
  if (d < hgt) return {x0 + w, y0 + d, M_PI / 2};
  d -= hgt;
  if (d < w) return {x0 + w - d, y0 + hgt, M_PI};
  d -= w;
  return {x0, y0 + hgt - d, -M_PI / 2};
}

bool Visible(const SceneOptions& o, const Eigen::Isometry3d& T_camera_marker,
             const std::array<Eigen::Vector3d, markers::kPointsPerMarker>& points) {
  const Eigen::Vector3d t = T_camera_marker.translation();
  const double distance = t.norm();
  if (distance < o.min_distance_m || distance > o.max_distance_m) return false;
  // The face must turn towards the camera by at least 20 degrees from edge-on.
  const Eigen::Vector3d facing = -T_camera_marker.linear().col(2);
  if (facing.dot(-t.normalized()) < std::cos(70.0 * M_PI / 180.0)) return false;
  constexpr double kMargin = 10.0;
  for (const Eigen::Vector3d& p : points) {
    const Eigen::Vector3d q = T_camera_marker * p;
    if (q.z() < 0.05) return false;
    const Eigen::Vector2d px = o.camera.Project(q);
    if (px.x() < kMargin || px.y() < kMargin || px.x() > o.camera.width - 1 - kMargin ||
        px.y() > o.camera.height - 1 - kMargin) {
      return false;
    }
  }
  return true;
}

markers::MarkerDetection Detect(const SceneOptions& o, int id, int index,
                                const Eigen::Isometry3d& T_camera_marker, std::mt19937& rng) {
  std::normal_distribution<double> noise(0.0, o.pixel_noise_px);
  const auto points = markers::MarkerFramePoints(id, o.map.marker_side_m);
  markers::MarkerDetection d;
  d.id = id;
  d.index_in_photo = index;
  std::vector<cv::Point3d> object;
  std::vector<cv::Point2d> image;
  for (int j = 0; j < markers::kPointsPerMarker; ++j) {
    // Drawn in separate statements: the order of a call's arguments is unspecified (gcc draws
    // them right to left on x86-64 and left to right on arm), and the scene must not depend on
    // the compiler. y first is the order the published figures were measured with.
    const double noise_y = noise(rng);
    const double noise_x = noise(rng);
    d.points[j] = o.camera.Project(T_camera_marker * points[j]) + Eigen::Vector2d(noise_x, noise_y);
    d.centroid += d.points[j] / markers::kPointsPerMarker;
    object.emplace_back(points[j].x(), points[j].y(), points[j].z());
    image.emplace_back(d.points[j].x(), d.points[j].y());
  }
  // R|t from the noisy pixels, as the detector's pose step would give it.
  cv::Mat rvec, tvec;
  cv::Mat r;
  cv::eigen2cv(Eigen::Matrix3d(T_camera_marker.linear()), r);
  cv::Rodrigues(r, rvec);
  cv::eigen2cv(Eigen::Vector3d(T_camera_marker.translation()), tvec);
  cv::solvePnP(object, image, o.camera.K(), o.camera.DistortionCoefficients(), rvec, tvec, true,
               cv::SOLVEPNP_ITERATIVE);
  cv::Rodrigues(rvec, r);
  Eigen::Matrix3d rotation;
  Eigen::Vector3d translation;
  cv::cv2eigen(r, rotation);
  cv::cv2eigen(tvec, translation);
  d.T_camera_marker.linear() = rotation;
  d.T_camera_marker.translation() = translation;
  double sum = 0.0;
  for (int j = 0; j < markers::kPointsPerMarker; ++j) {
    sum += (o.camera.Project(d.T_camera_marker * points[j]) - d.points[j]).squaredNorm();
  }
  d.rms_px = std::sqrt(sum / markers::kPointsPerMarker);
  d.ambiguity = 0.3;
  return d;
}

}  // namespace

int SyntheticScene::observations() const {
  int n = 0;
  for (const PhotoRecord& p : photos) n += static_cast<int>(p.detections.size());
  return n;
}

SyntheticScene MakeScene(const SceneOptions& options) {
  assert(options.photos >= 2);
  SyntheticScene scene;
  scene.options = options;
  const std::vector<WorldMarker> world = PlaceMarkers(options);
  const Eigen::Isometry3d T_map_world =
      MapFromOriginMarker(options.marker_height_m) * world.front().T_world_marker.inverse();
  const geometry::Pose2 map_from_world = geometry::Pose2::FromIsometry3(T_map_world);
  for (const WorldMarker& m : world)
    scene.markers.push_back({m.id, T_map_world * m.T_world_marker});

  std::mt19937 rng(options.seed);
  std::normal_distribution<double> unit(0.0, 1.0);
  const MapOptions& mo = options.map;
  geometry::Pose2 drift;  // estimate = truth * drift
  for (int k = 0; k < options.photos; ++k) {
    const double s = options.loops * k / (options.photos - 1);
    const geometry::Pose2 robot = map_from_world * PathPose(options, s);
    // The pan that sees the most markers (ties: the smaller turn); the first photo, and the last
    // when the loop ends where it began, look right at the origin marker.
    const bool at_origin =
        k == 0 || (k == options.photos - 1 && options.loops == std::round(options.loops));
    std::vector<int> best_seen;
    double best_pan = 0.0;
    for (int step : {0, -1, 1, -2, 2, -3, 3}) {
      const double pan = step * M_PI / 6;
      if (at_origin && step != -3) continue;
      std::vector<int> seen;
      for (int m = 0; m < static_cast<int>(scene.markers.size()); ++m) {
        const Eigen::Isometry3d T_camera_marker =
            localise::CameraPose(robot, mo.mount, pan).inverse() * scene.markers[m].T_map_marker;
        if (Visible(options, T_camera_marker,
                    markers::MarkerFramePoints(scene.markers[m].id, mo.marker_side_m))) {
          seen.push_back(m);
        }
      }
      if (seen.size() > best_seen.size()) {
        best_seen = seen;
        best_pan = pan;
      }
    }
    assert(k > 0 || (!best_seen.empty() && best_seen.front() == 0));

    PhotoRecord photo;
    photo.number = k + 1;
    photo.pan_rad = best_pan;
    std::vector<int> per_id(markers::kNumMarkerIds + 1, 0);
    for (int m : best_seen) {
      const int id = scene.markers[m].id;
      const Eigen::Isometry3d T_camera_marker =
          localise::CameraPose(robot, mo.mount, best_pan).inverse() * scene.markers[m].T_map_marker;
      photo.detections.push_back(Detect(options, id, per_id[id]++, T_camera_marker, rng));
    }
    const bool sees_origin = std::find(best_seen.begin(), best_seen.end(), 0) != best_seen.end();
    if (k > 0) {
      drift =
          drift * geometry::Pose2{options.drift_xy_m * unit(rng), options.drift_xy_m * unit(rng),
                                  options.drift_yaw_rad * unit(rng)};
    }
    photo.robot = robot * drift;
    // Drawn only when asked for, so scenes without it keep their random sequence.
    if (options.pose_noise_xy_m > 0.0 || options.pose_noise_yaw_rad > 0.0) {
      photo.robot = photo.robot * geometry::Pose2{options.pose_noise_xy_m * unit(rng),
                                                  options.pose_noise_xy_m * unit(rng),
                                                  options.pose_noise_yaw_rad * unit(rng)};
    }
    if (sees_origin && options.reset_at_origin) {
      const int index =
          static_cast<int>(std::find(best_seen.begin(), best_seen.end(), 0) - best_seen.begin());
      photo.robot = RobotFromMarker(MapFromOriginMarker(options.marker_height_m), mo.mount,
                                    best_pan, photo.detections[index].T_camera_marker);
      drift = robot.Inverse() * photo.robot;
    }
    scene.true_robot.push_back(robot);
    scene.photos.push_back(std::move(photo));
    scene.truth.push_back(best_seen);
  }
  return scene;
}

MarkerMap BuildMap(const SyntheticScene& scene) {
  MarkerMap map(scene.options.map);
  for (size_t k = 0; k < scene.photos.size(); ++k) {
    if (k == 0) {
      map.AddFirstPhoto(scene.photos[0], 0);
    } else {
      map.AddPhoto(scene.photos[k]);
    }
  }
  return map;
}

int TrueMarkerOf(const SyntheticScene& scene, const MarkerNode& node) {
  const Observation& first = node.observations.front();
  return scene.truth[first.photo - 1][first.detection];
}

}  // namespace otslam::map
