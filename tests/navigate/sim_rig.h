// The simulated K0073 in a world file for the navigation tests: the sim robot behind the HAL
// (its camera rendered by the simulator's OSMesa renderer), the world's own markers and layout
// as the map, and the detector.
#pragma once

#include <filesystem>

#include "core/markers/detector.h"
#include "core/navigate/look_around.h"
#include "sim/nav_layout.h"
#include "sim/sim_robot.h"
#include "sim/world_loader.h"

namespace otslam::testing {

inline sim::SimOptions SimStart(const geometry::Pose2& start, std::uint64_t seed) {
  sim::SimOptions options;
  options.start = start;
  options.seed = seed;
  return options;
}

class SimRig {
 public:
  explicit SimRig(const std::filesystem::path& world_file, const geometry::Pose2& start = {},
                  std::uint64_t seed = 1)
      : sim_(sim::LoadWorld(world_file),
             sim::LoadRobotModel(std::filesystem::path(OTSLAM_SOURCE_DIR) / "robots/k0073.yaml"),
             SimStart(start, seed)) {}

  sim::SimRobot& robot() { return sim_; }
  const sim::GroundTruth& truth() const { return sim_.ground_truth(); }
  navigate::MapView TrueMap() const {
    navigate::MapView map;
    map.markers = sim::MarkersOfWorld(truth().world);
    map.layout = sim::LayoutOfWorld(truth().world);
    map.camera = sim_.camera_model();
    map.mount.forward_m = map.mount.pan_axis_forward_m = sim_.model().camera.forward_m;
    map.mount.height_m = sim_.model().camera.height_m;
    return map;
  }
  navigate::Detector Detector() const {
    const camera::CameraModel camera = sim_.camera_model();
    return [camera](const cv::Mat& image) {
      return markers::DetectMarkers(image, camera, markers::DefaultDetectorOptions());
    };
  }

 private:
  sim::SimRobot sim_;
};

}  // namespace otslam::testing
