#include "tools/otslam/scenario_run.h"

#include <unistd.h>

#include <chrono>
#include <cstdio>

#include "core/camera/camera_model.h"
#include "core/explore/explorer.h"
#include "core/io/atomic_file.h"
#include "core/localise/localise.h"
#include "core/map/map.h"
#include "core/map/map_file.h"
#include "core/markers/detector.h"
#include "core/mission/report.h"
#include "core/mission/scenario.h"
#include "core/util/log.h"
#include "tools/otslam/commands.h"
#include "tools/otslam/run_truth.h"

namespace otslam::cli {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

double SecondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// One line on stderr, redrawn in place, when a person is watching.
class ProgressBar {
 public:
  ProgressBar(bool enabled, int goal) : enabled_(enabled && isatty(STDERR_FILENO)), goal_(goal) {}
  ~ProgressBar() {
    if (drawn_) std::fprintf(stderr, "\n");
  }
  void Show(int evasions, int photos, double robot_s, const char* what) {
    if (!enabled_) return;
    constexpr int kWidth = 24;
    const int filled = std::min(kWidth, evasions * kWidth / std::max(1, goal_));
    std::fprintf(stderr, "\r[%.*s%.*s] turns %d/%d, photo %d, %.0f s robot time, %-12s", filled,
                 "########################", kWidth - filled, "------------------------", evasions,
                 goal_, photos, robot_s, what);
    drawn_ = true;
  }

 private:
  bool enabled_;
  int goal_;
  bool drawn_ = false;
};

map::MapOptions MapOptionsFor(const mission::Scenario& scenario) {
  map::MapOptions options;
  options.mount.height_m = scenario.explore.camera_mount.height_m;
  options.mount.forward_m = scenario.explore.camera_mount.forward_m;
  return options;
}

std::vector<mission::MarkerPose> MapMarkers(const map::MarkerMap& the_map) {
  std::vector<mission::MarkerPose> markers;
  for (const map::MarkerNode& node : the_map.Nodes())
    markers.push_back({node.id, node.T_map_marker});
  return markers;
}

std::vector<mission::StampedPose> Trajectory(const std::vector<explore::PhotoRecord>& photos) {
  std::vector<mission::StampedPose> poses;
  for (const explore::PhotoRecord& p : photos) {
    if (p.localised()) poses.push_back({p.stamp_s, p.base});
  }
  return poses;
}

std::vector<mission::StampedPose> InWorld(const std::vector<mission::StampedPose>& poses,
                                          const Eigen::Isometry3d& T_world_map) {
  const geometry::Pose2 world_from_map = geometry::Pose2::FromIsometry3(T_world_map);
  std::vector<mission::StampedPose> out;
  for (const mission::StampedPose& p : poses) out.push_back({p.t, world_from_map * p.pose});
  return out;
}

// The map frame in the world: through the true pose of the marker the run took as its origin,
// identified by where the photo that chose it saw it from the robot's true pose.
std::optional<Eigen::Isometry3d> WorldFromMap(const GroundTruth& truth,
                                              const map::MarkerMap& the_map,
                                              const std::vector<explore::PhotoRecord>& photos) {
  if (!the_map.HasOrigin() || truth.trajectory.empty()) return std::nullopt;
  const map::Observation& first = the_map.Origin().observations.front();
  const auto photo = std::find_if(photos.begin(), photos.end(), [&](const explore::PhotoRecord& p) {
    return p.number == first.photo;
  });
  if (photo == photos.end()) return std::nullopt;  // chosen before a resume: not in this run
  const geometry::Pose2 robot = mission::Interpolate(truth.trajectory, photo->stamp_s);
  const Eigen::Isometry3d camera =
      localise::CameraPose(robot, the_map.options().mount, photo->pan_rad);
  const std::optional<size_t> origin = mission::IdentifyOrigin(truth.markers, the_map.Origin().id,
                                                               camera, first.T_camera_marker, 0.3);
  if (!origin) return std::nullopt;
  return mission::WorldFromMap(truth.markers[*origin].pose, the_map.Origin().T_map_marker);
}

}  // namespace

int RunScenario(const RunRequest& request, const hal::BackendRegistry& backends) {
  const Clock::time_point wall_start = Clock::now();
  const mission::Scenario scenario = mission::LoadScenario(request.scenario);
  const fs::path out = request.out.empty() ? fs::path("out") / scenario.name : request.out;
  fs::create_directories(out);
  const camera::CameraModel camera =
      scenario.camera ? camera::LoadCameraModel(*scenario.camera) : camera::ThesisCamera();

  hal::BackendOptions backend_options;
  backend_options.config = request.scenario;
  if (request.seed) backend_options.settings["seed"] = std::to_string(*request.seed);
  hal::Result<std::unique_ptr<hal::Robot>> opened = backends.Open(request.backend, backend_options);
  if (!opened.ok()) {
    std::fprintf(stderr, "otslam: run: %s\n", opened.status().ToString().c_str());
    return kExitBadInput;
  }
  hal::Robot& robot = **opened;

  const fs::path map_file = out / "map.json";
  const bool resumed = request.resume && fs::exists(map_file);
  map::MarkerMap the_map =
      resumed ? map::LoadMap(map_file) : map::MarkerMap(MapOptionsFor(scenario));
  std::vector<explore::PhotoRecord> photos;
  ProgressBar progress(request.progress, scenario.explore.loop_evasions);

  const markers::DetectorOptions detector_options = markers::DefaultDetectorOptions();
  explore::Explorer explorer(
      robot,
      [&](const cv::Mat& image) { return markers::DetectMarkers(image, camera, detector_options); },
      [&](const explore::PhotoRecord& p) {
        photos.push_back(p);
        std::vector<map::Association> associations;
        if (p.localised()) {
          map::PhotoRecord record;
          record.number = p.number;
          record.robot = p.base;
          record.pan_rad = p.pan_rad;
          record.turns = p.evasions;
          record.detections = p.detections;
          if (the_map.HasOrigin()) {
            associations = the_map.AddPhoto(std::move(record));
          } else if (p.reference) {
            associations = the_map.AddFirstPhoto(std::move(record), static_cast<int>(*p.reference));
          }
        }
        the_map.set_client_state(
            {{"scenario", scenario.name}, {"last_photo", p.number}, {"evasions", p.evasions}});
        map::SaveMap(map_file, the_map);
        progress.Show(p.evasions, p.number, p.stamp_s, explore::PoseSourceName(p.source));
        std::vector<size_t> first_seen;
        for (const map::Association& a : associations) {
          if (a.kind == map::Association::Kind::kCandidate) first_seen.push_back(a.detection);
        }
        return first_seen;
      },
      scenario.explore);
  if (resumed && the_map.HasOrigin()) {
    explorer.SetOrigin(the_map.Origin().T_map_marker);
    if (!the_map.Photos().empty()) explorer.SetFirstPhotoNumber(the_map.Photos().back().number + 1);
  }
  const explore::ExploreSummary summary = explorer.Run();

  mission::RunReport report;
  report.scenario = scenario.name;
  report.backend = robot.BackendName();
  report.seed = request.seed ? static_cast<int>(*request.seed) : 0;
  report.resumed = resumed;
  report.completed = summary.completed;
  report.end_reason = summary.end_reason;
  report.images = photos.empty() ? 0 : photos.back().number;  // numbering spans a resume
  report.markers_mapped = static_cast<int>(the_map.Nodes().size());
  report.robot_seconds = summary.seconds;

  // Evaluation, after the mission.
  const std::optional<GroundTruth> truth = GroundTruthOf(robot);
  std::optional<Eigen::Isometry3d> T_world_map;
  std::vector<mission::StampedPose> estimate = Trajectory(photos);
  if (truth) {
    report.markers_true = static_cast<int>(truth->markers.size());
    report.collisions = truth->collisions;
    T_world_map = WorldFromMap(*truth, the_map, photos);
    if (!T_world_map) LOG_WARNING("run: the origin marker has no true counterpart; no evaluation");
  }
  // TODO(mission): optimisations land with core/optimise.
  const auto evaluate = [&](const std::vector<mission::MarkerPose>& markers,
                            const std::vector<mission::StampedPose>& poses) {
    return mission::Evaluate(markers, poses, *T_world_map, truth->markers, truth->trajectory);
  };
  if (T_world_map) {
    report.joint.truth = evaluate(MapMarkers(the_map), estimate);
  }

  // Files.
  io::WriteFileAtomically(
      out / "trajectory_est.tum",
      mission::TumTrajectory(T_world_map ? InWorld(estimate, *T_world_map) : estimate));
  report.files.push_back("trajectory_est.tum");
  if (truth) {
    io::WriteFileAtomically(out / "trajectory_true.tum", mission::TumTrajectory(truth->trajectory));
    report.files.push_back("trajectory_true.tum");
  }
  io::WriteFileAtomically(out / "detections.tsv", mission::DetectionsTable(photos));
  io::WriteFileAtomically(out / "lista.dat", map::DetectionTable(the_map));
  io::WriteFileAtomically(out / "Mapa.dat", map::NodeTable(the_map));
  for (const char* f : {"map.json", "detections.tsv", "lista.dat", "Mapa.dat"})
    report.files.push_back(f);
  report.wall_seconds = SecondsSince(wall_start);
  mission::CheckExpectations(scenario.expect, T_world_map.has_value(), report);
  report.files.push_back("report.md");
  report.files.push_back("report.json");
  io::WriteFileAtomically(out / "report.json", mission::ReportJson(report).dump(2) + "\n");
  io::WriteFileAtomically(out / "report.md", mission::ReportMarkdown(report));

  std::printf("%s: %s, %d markers mapped, %d photos, %d collisions; expectations %s\n",
              scenario.name.c_str(), summary.end_reason.c_str(), report.markers_mapped,
              report.images, report.collisions, report.failures.empty() ? "met" : "NOT met");
  for (const std::string& f : report.failures) std::printf("  - %s\n", f.c_str());
  std::printf("report: %s\n", (out / "report.md").c_str());
  return report.failures.empty() ? kExitOk : kExitFailed;
}

}  // namespace otslam::cli
