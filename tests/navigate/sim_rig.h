// The simulated K0073 in a world file, with photos: the sim robot behind the HAL, its camera
// rendered by the simulator's OSMesa renderer at the robot's true camera pose (what SimRobot's
// own camera does once it is wired to the renderer; until then this adapter does it), and the
// detector. For the navigation tests.
#pragma once

#include <filesystem>
#include <memory>
#include <random>

#include "core/markers/detector.h"
#include "core/navigate/look_around.h"
#include "sim/nav_layout.h"
#include "sim/renderer.h"
#include "sim/sim_robot.h"
#include "sim/world_loader.h"

namespace otslam::testing {

class SimRig : public hal::Robot, hal::Camera {
 public:
  explicit SimRig(const std::filesystem::path& world_file, const geometry::Pose2& start = {},
                  std::uint64_t seed = 1)
      : world_(sim::LoadWorld(world_file)),
        sim_(world_, sim::LoadRobotModel(std::filesystem::path(OTSLAM_SOURCE_DIR) /
                                         "robots/k0073.yaml"),
             Options(start, seed)),
        renderer_(world_),
        rng_(seed) {}

  std::string BackendName() const override { return "sim+renderer"; }
  hal::Clock& clock() override { return sim_.clock(); }
  hal::Drive& drive() override { return sim_.drive(); }
  hal::PanServo& pan() override { return sim_.pan(); }
  hal::Camera& camera() override { return *this; }
  hal::RangeSensor& range() override { return sim_.range(); }

  hal::Result<hal::Photo> Capture() override {
    const hal::Timestamp start = sim_.clock().Now();
    hal::Photo photo;
    photo.image = renderer_.RenderCamera(sim_.CameraPose(), sim_.camera_model(), rng_);
    const hal::Status waited =
        sim_.clock().WaitFor(hal::Seconds(sim_.model().camera.photo_time_s));
    if (!waited.ok()) return waited;
    photo.stamp = start + (sim_.clock().Now() - start) / 2;
    photo.number = ++photos_;
    return photo;
  }

  sim::SimRobot& sim() { return sim_; }
  const sim::World& world() const { return world_; }
  navigate::MapView TrueMap() const {
    navigate::MapView map;
    map.markers = sim::MarkersOfWorld(world_);
    map.layout = sim::LayoutOfWorld(world_);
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
  static sim::SimOptions Options(const geometry::Pose2& start, std::uint64_t seed) {
    sim::SimOptions options;
    options.start = start;
    options.seed = seed;
    return options;
  }
  sim::World world_;
  sim::SimRobot sim_;
  sim::Renderer renderer_;
  std::mt19937_64 rng_;
  int photos_ = 0;
};

}  // namespace otslam::testing
