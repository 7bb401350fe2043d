#include "tools/otslam/scenario_run.h"

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <stdexcept>
#include <unordered_map>

#include "core/camera/camera_model.h"
#include "core/explore/explorer.h"
#include "core/io/atomic_file.h"
#include "core/io/input_error.h"
#include "core/localise/localise.h"
#include "core/map/map.h"
#include "core/map/map_file.h"
#include "core/map/map_picture.h"
#include "core/markers/detector.h"
#include "core/mission/report.h"
#include "core/mission/scenario.h"
#include "core/optimise/optimise.h"
#include "core/optimise/optimised_file.h"
#include "core/util/log.h"
#include "tools/otslam/commands.h"
#include "tools/otslam/navigate_run.h"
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
  options.mount = scenario.explore.camera_mount;
  options.association_gate_per_m2 = scenario.explore.association_gate_per_m2;
  options.new_marker_min_gates = scenario.explore.new_marker_min_gates;
  return options;
}

std::vector<mission::MarkerPose> AsMarkerPoses(const std::vector<map::MapMarker>& markers) {
  std::vector<mission::MarkerPose> out;
  for (const map::MapMarker& m : markers) out.push_back({m.id, m.T_map_marker, m.key});
  return out;
}

// Every mapped marker as an optimisation left it: placed where it placed it, the nodes it could
// not place where the map has them, so that each method is judged on the whole map.
std::vector<map::MapMarker> MarkersAfter(const optimise::OptimisedMap& result,
                                         const map::MarkerMap& the_map) {
  std::vector<map::MapMarker> markers = result.AsMapMarkers();
  for (const int key : result.unplaced_keys) {
    const map::MarkerNode* node = the_map.FindNode(key);
    markers.push_back({node->key, node->id, node->T_map_marker});
  }
  return markers;
}

// One robot pose per map photo, stamped with the photo's robot time. Photos taken before a
// resume have no stamp in this run and are left out.
std::vector<mission::StampedPose> Stamped(const std::vector<geometry::Pose2>& pose_of_map_photo,
                                          const map::MarkerMap& the_map,
                                          const std::vector<explore::PhotoRecord>& photos) {
  std::unordered_map<int, double> stamp_of;
  for (const explore::PhotoRecord& p : photos) stamp_of[p.number] = p.stamp_s;
  std::vector<mission::StampedPose> poses;
  for (size_t i = 0; i < pose_of_map_photo.size(); ++i) {
    const auto stamp = stamp_of.find(the_map.Photos()[i].number);
    if (stamp != stamp_of.end()) poses.push_back({stamp->second, pose_of_map_photo[i]});
  }
  return poses;
}

std::vector<geometry::Pose2> MapRobotPoses(const map::MarkerMap& the_map) {
  std::vector<geometry::Pose2> poses;
  for (const map::PhotoRecord& p : the_map.Photos()) poses.push_back(p.robot);
  return poses;
}

std::vector<geometry::Pose2> PosesOnly(const std::vector<mission::StampedPose>& poses) {
  std::vector<geometry::Pose2> out;
  for (const mission::StampedPose& p : poses) out.push_back(p.pose);
  return out;
}

mission::OptimisationFigures FiguresOf(const optimise::OptimisationSummary& s) {
  mission::OptimisationFigures f;
  f.ran = true;
  f.markers = s.markers;
  f.images = s.images;
  f.observations = s.observations;
  f.outliers = s.dropped_outliers;
  f.merged = s.merged_nodes;
  f.iterations = s.iterations;
  f.rms_initial_px = s.rms_initial_px;
  f.rms_final_px = s.rms_final_px;
  f.rms_final_map_px = s.rms_final_map_px;
  f.max_sigma_thesis_x_m = s.max_sigma_thesis_x_m;
  f.max_sigma_thesis_z_m = s.max_sigma_thesis_z_m;
  f.seconds = s.seconds;
  f.termination = s.termination;
  return f;
}

// Ground truth in the map frame, for the pictures.
map::PictureOverlay TruthOverlay(const GroundTruth& truth, const Eigen::Isometry3d& T_world_map) {
  const Eigen::Isometry3d T_map_world = T_world_map.inverse();
  const geometry::Pose2 map_from_world = geometry::Pose2::FromIsometry3(T_map_world);
  map::PictureOverlay overlay;
  for (const mission::MarkerPose& m : truth.markers) {
    overlay.truth.push_back({static_cast<int>(overlay.truth.size()), m.id, T_map_world * m.pose});
  }
  for (const mission::StampedPose& p : truth.trajectory)
    overlay.true_trajectory.push_back(map_from_world * p.pose);
  return overlay;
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

hal::BackendOptions BackendOptionsOf(const RunRequest& request) {
  hal::BackendOptions options;
  options.config = request.scenario;
  if (request.seed) options.settings["seed"] = std::to_string(*request.seed);
  if (!request.robot_host.empty()) options.settings["host"] = request.robot_host;
  if (request.control_port) options.settings["control_port"] = std::to_string(request.control_port);
  if (request.vision_port) options.settings["vision_port"] = std::to_string(request.vision_port);
  if (request.reply_timeout_s > 0) {
    options.settings["reply_timeout_s"] = std::to_string(request.reply_timeout_s);
  }
  return options;
}

int RunScenario(const RunRequest& request, const hal::BackendRegistry& backends) {
  const Clock::time_point wall_start = Clock::now();
  const mission::Scenario scenario = mission::LoadScenario(request.scenario);
  if (scenario.mission != "explore") return RunNavigationScenario(request, scenario, backends);
  const fs::path out = request.out.empty() ? fs::path("out") / scenario.name : request.out;
  fs::create_directories(out);
  const camera::CameraModel camera =
      scenario.camera ? camera::LoadCameraModel(*scenario.camera) : camera::ThesisCamera();

  const fs::path map_file = out / "map.json";
  const bool resumed = request.resume && fs::exists(map_file);
  map::MarkerMap the_map =
      resumed ? map::LoadMap(map_file) : map::MarkerMap(MapOptionsFor(scenario));
  // A simulated run is made again from its seed: its saves need survive only a crash or kill.
  map::MapSaver map_saver(map_file, request.backend == "sim" ? io::Durability::kProcessCrash
                                                             : io::Durability::kPowerCut);
  std::vector<explore::PhotoRecord> photos;
  // A resumed explorer counts its motions from zero again: its stops follow the map's.
  const int stop_offset =
      resumed && !the_map.Photos().empty() ? the_map.Photos().back().stop + 1 : 0;
  ProgressBar progress(request.progress, scenario.explore.loop_evasions);

  // The robot lives only for the exploration: its ground truth is copied out and it is closed
  // before the optimisation and the pictures, so that a simulated robot's renderer
  // (framebuffers, textures, lens maps, noise table, tens of MB) is freed and what follows
  // reuses that memory instead of touching new pages.
  mission::RunReport report;
  explore::ExploreSummary summary;
  std::optional<GroundTruth> truth;
  {
    hal::Result<std::unique_ptr<hal::Robot>> opened =
        backends.Open(request.backend, BackendOptionsOf(request));
    if (!opened.ok()) {
      std::fprintf(stderr, "otslam: run: %s\n", opened.status().ToString().c_str());
      return kExitBadInput;
    }
    hal::Robot& robot = **opened;
    const markers::DetectorOptions detector_options = markers::DefaultDetectorOptions();
    explore::Explorer explorer(
        robot,
        [&](const cv::Mat& image) {
          try {
            return markers::DetectMarkers(image, camera, detector_options);
          } catch (const std::invalid_argument& e) {  // photos of another shape than the camera's
            throw io::InputError(
                scenario.camera.value_or(scenario.file), 0,
                scenario.camera ? "image_width" : "mission.camera",
                std::string("expected a calibration of the robot's camera: ") + e.what());
          }
        },
        [&](const explore::PhotoRecord& p) {
          photos.push_back(p);
          std::vector<map::Association> associations;
          if (p.localised()) {
            map::PhotoRecord record;
            record.number = p.number;
            record.robot = p.base;
            record.pan_rad = p.pan_rad;
            record.turns = p.evasions;
            record.stop = stop_offset + p.stop;
            record.detections = p.detections;
            if (the_map.HasOrigin()) {
              associations = the_map.AddPhoto(std::move(record));
            } else if (p.origin) {
              associations = the_map.AddFirstPhoto(std::move(record), static_cast<int>(*p.origin));
            }
          }
          the_map.set_client_state(
              {{"scenario", scenario.name}, {"last_photo", p.number}, {"evasions", p.evasions}});
          map_saver.Save(the_map);
          progress.Show(p.evasions, p.number, p.stamp_s, explore::PoseSourceName(p.source));
          std::vector<size_t> first_seen;
          for (const map::Association& a : associations) {
            if (a.kind == map::Association::Kind::kCandidate) first_seen.push_back(a.detection);
          }
          return first_seen;
        },
        scenario.explore);
    explorer.SetKnownMarkers([&] {
      std::vector<localise::KnownMarker> known;
      for (const map::MarkerNode& node : the_map.Nodes()) {
        known.push_back({node.key, node.id, node.T_map_marker});
      }
      return known;
    });
    // Saved before the first photo: a run whose camera never answers still leaves a loadable
    // (empty) map, as a run killed at any moment does.
    if (!resumed) map_saver.Save(the_map);
    if (resumed && the_map.HasOrigin()) {
      explorer.SetOrigin(the_map.Origin().T_map_marker);
      if (!the_map.Photos().empty())
        explorer.SetFirstPhotoNumber(the_map.Photos().back().number + 1);
    }
    summary = explorer.Run();
    report.backend = robot.BackendName();
    truth = GroundTruthOf(robot);
  }

  report.scenario = scenario.name;
  report.seed = request.seed;
  report.resumed = resumed;
  report.completed = summary.completed;
  report.end_reason = summary.end_reason;
  report.images = photos.empty() ? 0 : photos.back().number;  // numbering spans a resume
  report.markers_mapped = static_cast<int>(the_map.Nodes().size());
  report.robot_seconds = summary.seconds;

  // Optimisation, after the mission.
  const optimise::OptimisedMap thesis = optimise::OptimiseThesis(the_map, camera);
  // Every view, the ambiguous ones too: their pixels are as good as any, the markers start from
  // the map's averages, and a stop seen only through an ambiguous view (a far marker face on)
  // would otherwise drop out with every marker only it saw (thesis-test1: 1.8 cm RMS kept, 2.4 cm
  // left out).
  optimise::JointOptions joint_options;
  joint_options.max_ambiguity = 1.0;
  const optimise::OptimisedMap joint = optimise::OptimiseJoint(the_map, camera, joint_options);
  report.thesis = FiguresOf(thesis.summary);
  report.joint = FiguresOf(joint.summary);
  const std::vector<map::MapMarker> mapped_markers = map::MapMarkers(the_map);
  const std::vector<map::MapMarker> thesis_markers = MarkersAfter(thesis, the_map);
  const std::vector<map::MapMarker> joint_markers = MarkersAfter(joint, the_map);
  const std::vector<mission::StampedPose> mapped_path =
      Stamped(MapRobotPoses(the_map), the_map, photos);
  const std::vector<mission::StampedPose> thesis_path = Stamped(thesis.robot, the_map, photos);
  const std::vector<mission::StampedPose> joint_path = Stamped(joint.robot, the_map, photos);

  // Evaluation against ground truth, when the backend has it.
  std::optional<Eigen::Isometry3d> T_world_map;
  if (truth) {
    report.markers_true = static_cast<int>(truth->markers.size());
    report.collisions = truth->collisions;
    T_world_map = WorldFromMap(*truth, the_map, photos);
    if (!T_world_map && the_map.HasOrigin()) {
      LOG_WARNING("run: the origin marker has no true counterpart; no evaluation");
    }
  }
  if (T_world_map) {
    const auto evaluate = [&](const std::vector<map::MapMarker>& markers,
                              const std::vector<mission::StampedPose>& poses) {
      return mission::Evaluate(AsMarkerPoses(markers), poses, *T_world_map, truth->markers,
                               truth->trajectory);
    };
    report.mapped_truth = evaluate(mapped_markers, mapped_path);
    report.thesis.truth = evaluate(thesis_markers, thesis_path);
    report.joint.truth = evaluate(joint_markers, joint_path);
  }

  // Pictures: each map with the true markers and both trajectories (thesis Fig. 4.3), and the
  // map as built against each optimised one (Fig. 4.2).
  const map::PictureOverlay truth_overlay =
      T_world_map ? TruthOverlay(*truth, *T_world_map) : map::PictureOverlay{};
  const std::string seed_text = request.seed ? ", seed " + std::to_string(*request.seed) : "";
  const auto picture = [&](const std::string& stem, const std::string& title,
                           const std::vector<map::MapMarker>* initial,
                           const std::vector<map::MapMarker>& markers,
                           const std::vector<mission::StampedPose>& path) {
    map::PictureOverlay overlay = truth_overlay;
    overlay.trajectory = PosesOnly(path);
    map::PictureOptions options;
    options.title = scenario.name + seed_text + ": " + title;
    const fs::path png = out / (stem + ".png"), svg = out / (stem + ".svg");
    if (initial) {
      map::WriteComparisonPicture(*initial, markers, overlay, options, png, svg);
    } else {
      map::WriteFinalMapPicture(markers, overlay, options, png, svg);
    }
    report.files.push_back(stem + ".png");
    report.files.push_back(stem + ".svg");
  };
  picture("map_mapped", "map as built (Fig. 4.3)", nullptr, mapped_markers, mapped_path);
  picture("map_thesis", "after the thesis's optimisation (Fig. 4.3)", nullptr, thesis_markers,
          thesis_path);
  picture("map_joint", "after the joint bundle adjustment (Fig. 4.3)", nullptr, joint_markers,
          joint_path);
  picture("compare_thesis", "as built against the thesis's optimisation (Fig. 4.2)",
          &mapped_markers, thesis_markers, thesis_path);
  picture("compare_joint", "as built against the joint bundle adjustment (Fig. 4.2)",
          &mapped_markers, joint_markers, joint_path);

  // Files.
  // Trajectories in the world frame when it is known (so evo can compare them with the truth).
  const auto tum = [&](const std::string& name, const std::vector<mission::StampedPose>& path) {
    io::WriteFileAtomically(
        out / name, mission::TumTrajectory(T_world_map ? InWorld(path, *T_world_map) : path));
    report.files.push_back(name);
  };
  tum("trajectory_est.tum", mapped_path);
  tum("trajectory_joint.tum", joint_path);
  if (truth) {
    io::WriteFileAtomically(out / "trajectory_true.tum", mission::TumTrajectory(truth->trajectory));
    report.files.push_back("trajectory_true.tum");
  }
  io::WriteFileAtomically(out / "detections.tsv", mission::DetectionsTable(photos));
  io::WriteFileAtomically(out / "lista.dat", map::DetectionTable(the_map));
  io::WriteFileAtomically(out / "Mapa.dat", map::NodeTable(the_map));
  optimise::SaveOptimisedMap(out / "map_thesis.json", thesis, the_map);
  optimise::SaveOptimisedMap(out / "map_joint.json", joint, the_map);
  for (const char* f :
       {"map.json", "map_thesis.json", "map_joint.json", "detections.tsv", "lista.dat", "Mapa.dat"})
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
  if (report.joint.truth) {
    const auto cm = [](const std::optional<mission::Evaluation>& e) {
      return std::pair{e->marker_error_rms_m * 100.0, e->marker_error_max_m * 100.0};
    };
    const auto [mapped_rms, mapped_max] = cm(report.mapped_truth);
    const auto [thesis_rms, thesis_max] = cm(report.thesis.truth);
    const auto [joint_rms, joint_max] = cm(report.joint.truth);
    std::printf(
        "  marker error RMS / max: as mapped %.1f / %.1f cm, thesis method %.1f / %.1f cm, "
        "joint BA %.1f / %.1f cm\n",
        mapped_rms, mapped_max, thesis_rms, thesis_max, joint_rms, joint_max);
  }
  for (const std::string& f : report.failures) std::printf("  - %s\n", f.c_str());
  std::printf("report: %s\n", (out / "report.md").c_str());
  return report.failures.empty() ? kExitOk : kExitFailed;
}

}  // namespace otslam::cli
