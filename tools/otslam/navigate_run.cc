#include "tools/otslam/navigate_run.h"

#include <cstdio>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>

#include "core/camera/camera_model.h"
#include "core/io/atomic_file.h"
#include "core/map/frames.h"
#include "core/map/map_file.h"
#include "core/markers/detector.h"
#include "core/navigate/change_detection.h"
#include "core/navigate/look_around.h"
#include "core/navigate/route_follower.h"
#include "core/navigate/route_picture.h"
#include "core/util/log.h"
#include "tools/otslam/commands.h"

#ifdef OTSLAM_HAVE_SIM
#include "sim/nav_layout.h"
#include "sim/sim_robot.h"
#endif

namespace otslam::cli {

#ifndef OTSLAM_HAVE_SIM
int RunNavigationScenario(const RunRequest&, const mission::Scenario& scenario,
                          const hal::BackendRegistry&) {
  std::fprintf(stderr, "otslam: run: %s: navigation missions need the simulator (not built)\n",
               scenario.name.c_str());
  return kExitBadInput;
}
#else
namespace {

namespace fs = std::filesystem;
using navigate::Candidate;

Eigen::Vector2d XY(const geometry::Pose2& p) { return {p.x, p.y}; }

bool Correct(const geometry::Pose2& a, const geometry::Pose2& b) {
  return std::hypot(a.x - b.x, a.y - b.y) < 0.05 &&
         std::abs(geometry::WrapAngle(a.yaw - b.yaw)) < 5.0 * M_PI / 180.0;
}

// Where the map frame lies in the world, for evaluation only: the map's markers matched as a
// constellation to the world's (the relocalisation's own matcher, map nodes as the "seen"
// markers), taking of its candidates the one that matches the most obstacle markers (their IDs
// are unique; the arena's walls alone are symmetric under a half turn). Identity when the map is
// the world's own.
std::optional<geometry::Pose2> WorldFromMap(const std::vector<navigate::MapMarkerPose>& map,
                                            const std::vector<navigate::MapMarkerPose>& world,
                                            double* residual_m) {
  std::vector<navigate::SeenMarker> seen;
  for (const navigate::MapMarkerPose& m : map) seen.push_back({m.id, 0, 0.0, 0.0, m.T_map_marker});
  navigate::RelocaliseOptions options;
  options.match_gate_m = 0.25;
  const navigate::Relocalisation r =
      navigate::Relocalise(seen, world, navigate::Layout{}, navigate::ViewModel{}, options);
  const Candidate* best = nullptr;
  int best_obstacles = -1;
  for (const Candidate& c : r.candidates) {
    int obstacles = 0;
    for (const auto& [s, key] : c.matches) obstacles += r.seen[s].id != 1;
    if (c.matched >= options.min_matched && obstacles > best_obstacles) {
      best = &c;
      best_obstacles = obstacles;
    }
  }
  if (best == nullptr) return std::nullopt;
  *residual_m = best->residual_m;
  return best->pose;
}

struct Setup {
  sim::SimRobot* sim = nullptr;
  navigate::MapView map;
  geometry::Pose2 world_from_map;  // evaluation only
  double alignment_residual_m = 0.0;
  navigate::Detector detect;
};

std::optional<Setup> Prepare(const mission::Scenario& scenario, hal::Robot& robot) {
  Setup s;
  s.sim = dynamic_cast<sim::SimRobot*>(&robot);
  if (s.sim == nullptr) {
    std::fprintf(stderr,
                 "otslam: run: navigation missions are evaluated on the sim backend only\n");
    return std::nullopt;
  }
  const navigate::NavigateMission& m = scenario.navigate;
  const std::vector<navigate::MapMarkerPose> world =
      sim::MarkersOfWorld(s.sim->ground_truth().world);
  if (m.map.empty()) {
    s.map.markers = world;
  } else {
    s.map.markers = navigate::MarkersOf(map::LoadMap(m.map));
    const std::optional<geometry::Pose2> aligned =
        WorldFromMap(s.map.markers, world, &s.alignment_residual_m);
    if (!aligned) {
      std::fprintf(stderr, "otslam: run: %s: the map's markers do not match the world's\n",
                   m.map.c_str());
      return std::nullopt;
    }
    s.world_from_map = *aligned;
  }
  s.map.layout = navigate::LayoutFromMarkers(s.map.markers, m.options.layout);
  s.map.camera =
      scenario.camera ? camera::LoadCameraModel(*scenario.camera) : camera::ThesisCamera();
  s.map.mount = m.options.camera_mount;
  const camera::CameraModel camera = s.map.camera;
  s.detect = [camera](const cv::Mat& image) {
    return markers::DetectMarkers(image, camera, markers::DefaultDetectorOptions());
  };
  return s;
}

int Finish(const fs::path& out, const std::string& markdown, const nlohmann::json& json,
           const std::vector<std::string>& failures) {
  io::WriteFileAtomically(out / "report.md", markdown);
  io::WriteFileAtomically(out / "report.json", json.dump(2) + "\n");
  std::printf("expectations %s\n", failures.empty() ? "met" : "NOT met");
  for (const std::string& f : failures) std::printf("  - %s\n", f.c_str());
  std::printf("report: %s\n", (out / "report.md").c_str());
  return failures.empty() ? kExitOk : kExitFailed;
}

int RunRelocalise(const mission::Scenario& scenario, Setup& s, const fs::path& out) {
  const navigate::NavigateMission& m = scenario.navigate;
  const navigate::OccupancyGrid grid(sim::LayoutOfWorld(s.sim->ground_truth().world),
                                     m.options.grid);
  std::mt19937_64 pick(m.poses_seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const Eigen::Vector2d lo = grid.origin();
  const Eigen::Vector2d span(grid.width() * grid.options().cell_m,
                             grid.height() * grid.options().cell_m);
  std::ostringstream md;
  md << "# " << scenario.name << "\n\n"
     << scenario.description << "\n\n"
     << "Relocalisation from " << m.poses << " random poses (seed " << m.poses_seed
     << "): correct is within 5 cm and 5 degrees of the truth.\n\n"
     << "| # | true pose (world) | found (world) | photos | half turns | moves | verdict |\n"
     << "|---|---|---|---|---|---|---|\n";
  nlohmann::json trials = nlohmann::json::array();
  int correct = 0, wrong = 0, refused = 0;
  const size_t collisions_before = s.sim->ground_truth().collisions.size();
  for (int k = 0; k < m.poses; ++k) {
    geometry::Pose2 start;
    do {
      start = {lo.x() + span.x() * unit(pick), lo.y() + span.y() * unit(pick),
               M_PI * (2 * unit(pick) - 1)};
    } while (!grid.SafeAt({start.x, start.y}));
    s.sim->PlaceRobot(start);
    const navigate::LookResult look =
        navigate::LookAndRelocalise(*s.sim, s.detect, s.map, m.options.follow.look);
    const geometry::Pose2 truth = s.sim->ground_truth().pose;
    std::string verdict = navigate::VerdictName(look.decision.verdict);
    std::string found = "-";
    if (const Candidate* c = look.decision.chosen()) {
      const geometry::Pose2 world = s.world_from_map * c->pose;
      found = navigate::PoseText(world);
      if (Correct(world, truth)) {
        ++correct;
        verdict = "correct";
      } else {
        ++wrong;
        verdict = "WRONG";
      }
    } else {
      ++refused;
    }
    std::printf("pose %d %s: %s (%d photos)\n", k + 1, navigate::PoseText(truth).c_str(),
                verdict.c_str(), look.photos);
    md << "| " << k + 1 << " | " << navigate::PoseText(truth) << " | " << found << " | "
       << look.photos << " | " << look.half_turns << " | " << look.moves << " | " << verdict
       << " |\n";
    trials.push_back({{"truth", {truth.x, truth.y, truth.yaw}},
                      {"verdict", verdict},
                      {"photos", look.photos},
                      {"why", look.decision.why},
                      {"log", look.log}});
  }
  const int collisions =
      static_cast<int>(s.sim->ground_truth().collisions.size() - collisions_before);
  md << "\nCorrect " << correct << ", refused (ambiguous or no match) " << refused
     << ", confidently wrong " << wrong << " of " << m.poses << "; collisions " << collisions
     << ".\n";
  std::vector<std::string> failures;
  if (wrong > 0) failures.push_back(std::to_string(wrong) + " confident wrong answers");
  if (scenario.expect.min_relocalised && correct < *scenario.expect.min_relocalised)
    failures.push_back("relocalised " + std::to_string(correct) + ", expected at least " +
                       std::to_string(*scenario.expect.min_relocalised));
  if (scenario.expect.no_collision && collisions > 0)
    failures.push_back(std::to_string(collisions) + " collisions");
  std::printf("%s: %d correct, %d refused, %d wrong of %d; %d collisions\n", scenario.name.c_str(),
              correct, refused, wrong, m.poses, collisions);
  const nlohmann::json json = {
      {"scenario", scenario.name}, {"correct", correct}, {"refused", refused},  {"wrong", wrong},
      {"collisions", collisions},  {"trials", trials},   {"failures", failures}};
  return Finish(out, md.str(), json, failures);
}

nlohmann::json MarkersJson(const std::vector<navigate::MapMarkerPose>& markers) {
  nlohmann::json list = nlohmann::json::array();
  for (const navigate::MapMarkerPose& m : markers) {
    const Eigen::Vector3d t = m.T_map_marker.translation();
    list.push_back({{"key", m.key},
                    {"id", m.id},
                    {"xyz_m", {t.x(), t.y(), t.z()}},
                    {"facing_deg", map::MarkerFacingYaw(m.T_map_marker) * 180 / M_PI}});
  }
  return list;
}

int RunNavigate(const mission::Scenario& scenario, Setup& s, const fs::path& out) {
  const navigate::NavigateMission& m = scenario.navigate;
  const navigate::MapView saved = s.map;
  navigate::OccupancyGrid grid(s.map.layout, m.options.grid);
  const geometry::Pose2 map_from_world = s.world_from_map.Inverse();
  std::optional<Eigen::Vector2d> goal_map;
  if (m.goal) goal_map = map_from_world * *m.goal;
  std::vector<Eigen::Vector2d> route_map;
  for (const Eigen::Vector2d& w : m.route) route_map.push_back(map_from_world * w);
  const Eigen::Vector2d final_world_target = m.goal ? *m.goal : m.route.back();
  if (goal_map) {
    std::printf("goal (%.1f, %.1f) cm in the world is (%.1f, %.1f) cm in the map\n",
                100 * m.goal->x(), 100 * m.goal->y(), 100 * goal_map->x(), 100 * goal_map->y());
  }
  const geometry::Pose2 start = s.sim->ground_truth().pose;

  std::ostringstream md;
  md << "# " << scenario.name << "\n\n" << scenario.description << "\n\n";
  if (!m.map.empty()) {
    char text[160];
    std::snprintf(text, sizeof text, "%.1f cm", 100 * s.alignment_residual_m);
    md << "Map: `" << m.map.filename().string() << "` (" << s.map.markers.size()
       << " markers; aligned with the world for evaluation only, residual " << text << ").\n\n";
  }
  md << "| advance | reached | motions | advances | turns | photos | replans | robot time (s) | "
        "final error (cm) | worst waypoint error (cm) | worst stop estimate error (cm) | "
        "collisions |\n|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  std::ostringstream below;  // the pictures and changes, under the table
  nlohmann::json runs = nlohmann::json::array();
  std::vector<std::string> failures;
  for (size_t k = 0; k < m.compare.size(); ++k) {
    const navigate::AdvanceMode mode = m.compare[k];
    const char* name = navigate::AdvanceModeName(mode);
    if (k > 0) s.sim->PlaceRobot(start);  // put back by hand, as between the thesis's runs
    s.map = saved;                        // each run starts from the saved map
    grid = navigate::OccupancyGrid(s.map.layout, m.options.grid);
    navigate::ChangeDetector changes(navigate::ChangeOptions{});
    std::vector<std::string> change_log;
    // The true pose (map frame) where the route began and at every stop, for the report only.
    std::vector<geometry::Pose2> truth_at_stops;
    const size_t collisions_before = s.sim->ground_truth().collisions.size();
    const size_t truth_before = s.sim->ground_truth().trajectory.size();
    const navigate::LookResult look =
        navigate::LookAndRelocalise(*s.sim, s.detect, s.map, m.options.follow.look);
    std::printf("%s: %s\n", name, look.decision.why.c_str());
    navigate::FollowResult result;
    if (const Candidate* c = look.decision.chosen()) {
      navigate::FollowOptions follow = m.options.follow;
      follow.advance = mode;
      navigate::RouteFollower follower(*s.sim, s.detect, s.map, &grid, follow);
      // Change detection at every stop: a confirmed change makes a new version of the map (the
      // saved map file is left as it was), a new layout and grid, and a new plan.
      follower.SetStopObserver([&](const navigate::StopView& stop) {
        truth_at_stops.push_back(map_from_world * s.sim->ground_truth().pose);
        const geometry::Pose2& there = truth_at_stops.back();
        LOG_INFO(name << " stop " << truth_at_stops.size() - 1 << ": truth "
                      << navigate::PoseText(there) << ", the estimate "
                      << std::lround(100 * std::hypot(stop.pose.x - there.x, stop.pose.y - there.y))
                      << " cm off");
        const navigate::ViewModel view{s.map.camera, s.map.mount, stop.pans_rad};
        const std::vector<navigate::MapChange> found =
            changes.Observe(stop.pose, stop.sightings, s.map.markers, s.map.layout, view,
                            m.options.follow.look.relocalise);
        if (found.empty()) return false;
        for (const navigate::MapChange& change : found) {
          std::printf("%s advance: change: %s; the route is replanned\n", name,
                      change.Describe().c_str());
          change_log.push_back(change.Describe());
        }
        s.map.layout =
            navigate::LayoutFromMarkers(changes.ObstacleMarkers(s.map.markers), m.options.layout);
        grid = navigate::OccupancyGrid(s.map.layout, m.options.grid);
        const std::string file =
            std::string("map-") + name + "-v" + std::to_string(changes.changes().size()) + ".json";
        io::WriteFileAtomically(
            out / file,
            nlohmann::json({{"changes", change_log}, {"markers", MarkersJson(s.map.markers)}})
                    .dump(2) +
                "\n");
        return true;
      });
      truth_at_stops.push_back(map_from_world * s.sim->ground_truth().pose);
      result = follower.Follow(c->pose, route_map, goal_map);
    } else {
      result.why = "not relocalised, so it did not move: " + look.decision.why;
    }
    const sim::GroundTruth& truth = s.sim->ground_truth();
    const double error = (Eigen::Vector2d(truth.pose.x, truth.pose.y) - final_world_target).norm();
    const int collisions = static_cast<int>(truth.collisions.size() - collisions_before);
    for (size_t c = collisions_before; c < truth.collisions.size(); ++c) {
      const Eigen::Vector2d at = map_from_world * truth.collisions[c].point;
      LOG_INFO(name << " collision at " << hal::ToSeconds(truth.collisions[c].time) << " s with "
                    << truth.collisions[c].what << " at (" << std::lround(100 * at.x()) << ", "
                    << std::lround(100 * at.y()) << ") cm (map)");
    }
    const int motions = static_cast<int>(result.steps.size());
    // How far the truth was from each waypoint where the robot believed itself there, and from
    // the estimate at the worst stop.
    double worst_waypoint = 0.0, worst_stop = 0.0;
    nlohmann::json arrivals = nlohmann::json::array(), stop_errors = nlohmann::json::array();
    for (const navigate::Arrival& a : result.arrivals) {
      const Eigen::Vector2d there = XY(truth_at_stops[a.steps]);
      const Eigen::Vector2d believed = XY(result.trajectory[a.steps]);
      worst_waypoint = std::max(worst_waypoint, (there - a.waypoint).norm());
      arrivals.push_back({{"steps", a.steps},
                          {"estimate_distance_m", (believed - a.waypoint).norm()},
                          {"true_distance_m", (there - a.waypoint).norm()},
                          {"estimate_error_m", (believed - there).norm()}});
    }
    for (size_t t = 0; t < std::min(truth_at_stops.size(), result.trajectory.size()); ++t) {
      const double off = (XY(result.trajectory[t]) - XY(truth_at_stops[t])).norm();
      worst_stop = std::max(worst_stop, off);
      stop_errors.push_back(off);
    }
    std::printf("%s advance: %s; final error %.1f cm, %d motions, %.1f s, %d collisions\n", name,
                result.why.c_str(), 100 * error, motions, result.robot_seconds, collisions);
    char row[256];
    std::snprintf(row, sizeof row,
                  "| %s | %s | %d | %d | %d | %d | %d | %.1f | %.1f | %.1f | %.1f | %d |\n", name,
                  result.reached ? "yes" : "no", motions, result.advances, result.turns,
                  result.photos + look.photos, result.replans, result.robot_seconds, 100 * error,
                  100 * worst_waypoint, 100 * worst_stop, collisions);
    md << row;
    // The picture: map frame, the true trajectory taken there.
    navigate::RoutePicture picture;
    picture.title = scenario.name + ": " + name + " advance, " + std::to_string(motions) +
                    " motions, final error " +
                    std::to_string(static_cast<int>(std::lround(100 * error))) + " cm";
    picture.markers = s.map.markers;
    picture.paths = result.paths;
    picture.waypoints = result.routes;
    if (picture.paths.empty() && !route_map.empty()) {
      std::vector<Eigen::Vector2d> path{{result.trajectory.front().x, result.trajectory.front().y}};
      path.insert(path.end(), route_map.begin(), route_map.end());
      picture.paths.push_back(path);
    }
    picture.estimated = result.trajectory;
    for (size_t t = truth_before; t < truth.trajectory.size(); ++t)
      picture.truth.push_back(map_from_world * truth.trajectory[t].pose);
    picture.goal = goal_map ? goal_map : std::optional<Eigen::Vector2d>(route_map.back());
    const std::string file = std::string("route-") + name + ".png";
    navigate::WriteRoutePicture(grid, picture, out / file);
    below << "\n![" << name << "](" << file << ")\n\n";
    for (const std::string& change : change_log)
      below << "- change (" << name << "): " << change << "\n";
    runs.push_back({{"advance", name},
                    {"reached", result.reached},
                    {"why", result.why},
                    {"motions", motions},
                    {"advances", result.advances},
                    {"turns", result.turns},
                    {"photos", result.photos + look.photos},
                    {"replans", result.replans},
                    {"robot_seconds", result.robot_seconds},
                    {"final_error_m", error},
                    {"waypoints_reached", result.arrivals.size()},
                    {"worst_waypoint_error_m", worst_waypoint},
                    {"worst_stop_error_m", worst_stop},
                    {"arrivals", arrivals},
                    {"stop_errors_m", stop_errors},
                    {"collisions", collisions},
                    {"relocalisation", look.log},
                    {"changes", change_log},
                    {"picture", file}});
    if (!result.reached) failures.push_back(std::string(name) + ": " + result.why);
    if (scenario.expect.goal_within_m && error > *scenario.expect.goal_within_m) {
      failures.push_back(std::string(name) + ": ended " +
                         std::to_string(static_cast<int>(std::lround(100 * error))) +
                         " cm from the goal");
    }
    if (scenario.expect.no_collision && collisions > 0)
      failures.push_back(std::string(name) + ": " + std::to_string(collisions) + " collisions");
  }
  md << below.str();
  const nlohmann::json json = {{"scenario", scenario.name}, {"runs", runs}, {"failures", failures}};
  return Finish(out, md.str(), json, failures);
}

}  // namespace

int RunNavigationScenario(const RunRequest& request, const mission::Scenario& scenario,
                          const hal::BackendRegistry& backends) {
  const fs::path out = request.out.empty() ? fs::path("out") / scenario.name : request.out;
  fs::create_directories(out);
  hal::Result<std::unique_ptr<hal::Robot> > opened =
      backends.Open(request.backend, BackendOptionsOf(request));
  if (!opened.ok()) {
    std::fprintf(stderr, "otslam: run: %s\n", opened.status().ToString().c_str());
    return kExitBadInput;
  }
  std::optional<Setup> setup = Prepare(scenario, **opened);
  if (!setup) return kExitBadInput;
  return scenario.mission == "relocalise" ? RunRelocalise(scenario, *setup, out)
                                          : RunNavigate(scenario, *setup, out);
}
#endif

}  // namespace otslam::cli
