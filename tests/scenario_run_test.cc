// End to end with the real simulator, detector, map and optimisers: `otslam run` on the thesis
// arena for a few seeds (the full 20-seed sweep is bench/mission_sweep, see the README), bad
// scenario files, and a run killed with SIGKILL at several points and resumed.
#include <fcntl.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>
#include <vector>

#include "core/map/map_file.h"

namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

const fs::path kSource = OTSLAM_SOURCE_DIR;

std::vector<fs::path>& ScratchFolders() {
  static std::vector<fs::path> folders;
  return folders;
}

// The runs' output folders are kept for a look when a test fails, removed when all passed.
class RemoveScratchFoldersWhenPassed : public ::testing::Environment {
 public:
  void TearDown() override {
    if (!::testing::UnitTest::GetInstance()->Passed()) return;
    for (const fs::path& folder : ScratchFolders()) fs::remove_all(folder);
  }
};
::testing::Environment* const kScratchCleanup =
    ::testing::AddGlobalTestEnvironment(new RemoveScratchFoldersWhenPassed);

fs::path Scratch(const std::string& name) {
  // One folder per process: other checkouts on the machine may run the same test at once.
  const fs::path dir =
      fs::temp_directory_path() / ("otslam_scenario_test_" + name + "_" + std::to_string(getpid()));
  fs::remove_all(dir);
  ScratchFolders().push_back(dir);
  return dir;
}

struct Outcome {
  int exit_code;
  std::string output;
};

Outcome RunOtslam(const std::string& args) {
  const std::string command = std::string(OTSLAM_BINARY) + " run " + args + " --no-progress 2>&1";
  FILE* pipe = popen(command.c_str(), "r");
  std::string output;
  char buffer[4096];
  while (size_t n = fread(buffer, 1, sizeof buffer, pipe)) output.append(buffer, n);
  const int status = pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, output};
}

nlohmann::json Report(const fs::path& dir) {
  std::ifstream in(dir / "report.json");
  return nlohmann::json::parse(in);
}

// What every seed must do: explore to the end (loop closed) with no collision, end both
// optimisations below 1 px, exit with the code the report's verdict gives, leave every file
// the report lists, with a loadable map, and no gross failure: no map marker far from every true
// marker of its ID, the joint map within 5 cm RMS and 10 cm largest error. The bars (2 cm
// RMS, 5 cm largest, extent within 2 %) are a rate over seeds, not a property of every seed:
// bench/mission_sweep measures it (README; 6 and 7 of 10 seeds of thesis-test1 and -test2 meet
// them today), and a single seed's pass or fail flips with any change to the exploration.
// Returns the run's report.
nlohmann::json ExpectAWholeRun(const std::string& scenario, int seed) {
  const fs::path out = Scratch(scenario + "_seed" + std::to_string(seed));
  const Outcome run = RunOtslam((kSource / "scenarios" / (scenario + ".yaml")).string() +
                                " --out " + out.string() + " --seed " + std::to_string(seed));
  const nlohmann::json r = Report(out);
  EXPECT_EQ(run.exit_code, r["expectations_met"].get<bool>() ? 0 : 1) << run.output;
  EXPECT_TRUE(r["completed"].get<bool>()) << r["end_reason"];
  EXPECT_EQ(r["collisions"].get<int>(), 0);
  EXPECT_LT(r["thesis"]["rms_final_px"].get<double>(), 1.0);
  EXPECT_LT(r["joint"]["rms_final_px"].get<double>(), 1.0);
  const nlohmann::json& joint = r["joint"];
  EXPECT_EQ(joint["markers_spurious"].get<int>(), 0);
  EXPECT_LE(joint["marker_error_rms_m"].get<double>(), 0.05);
  EXPECT_LE(joint["marker_error_max_m"].get<double>(), 0.10);
  for (const nlohmann::json& file : r["files"]) {
    EXPECT_TRUE(fs::exists(out / file.get<std::string>())) << file;
  }
  for (const char* file : {"map.json", "map_joint.json", "trajectory_est.tum",
                           "trajectory_true.tum", "map_joint.png", "report.md"}) {
    EXPECT_TRUE(fs::exists(out / file)) << file;
  }
  EXPECT_NO_THROW(otslam::map::LoadMap(out / "map.json"));
  return r;
}

// The scenario's own seed (the README's demo) and another; and the second start pose.
TEST(ThesisTest1, TwoSeedsExploreToTheEnd) {
  for (int seed : {1, 2}) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    ExpectAWholeRun("thesis-test1", seed);
  }
}

TEST(ThesisTest2, ItsSeedExploresToTheEnd) { ExpectAWholeRun("thesis-test2", 1); }

// The L-shaped room's loop turns at corners where two wall markers sit the same distance from
// the corner: a sighting of one fits the other a quarter turn away. Localisation must not take
// it (the heading gate), or the estimate leaves the true path for the rest of the run (it did:
// 3.1 m trajectory error, 27 of 29 markers misplaced). Its own seed, as the thesis scenarios' tests
// run theirs: the whole-run checks above (gross failure only) and the trajectory and marker count
// the heading gate keeps. The bars are a rate over seeds (bench/mission_sweep: 19 of seeds
// 1-20 meet every expectation since session 13, seed 13 ending at 2.2 / 5.1 cm;
// docs/scenario-runs.md has every seed), and the count moves with changes outside the room (other
// noise draws alone once took 7 of 10 to 4).
TEST(LRoomLoop, TheEstimateFollowsTheTruthRoundTheCorners) {
  const nlohmann::json r = ExpectAWholeRun("l-room-loop", 1);
  EXPECT_LT(r["mapped"]["ate_m"].get<double>(), 0.25);
  EXPECT_GE(r["mapped"]["markers_matched"].get<int>(), 10);
}

// The L-shaped room's start faces the east wall's P5 3.5 m away, beyond the 2 m within which
// the scenario takes its origin; the south wall's P1 is 0.75 m away, beside the robot. Until
// session 13 the map was founded only once P5 came within 2 m (photo 20 on seed 14), every
// photo before it unmapped, and the loop closed only on a view of P5 from as near (seed 14 ran
// out of photos 2.1 m from it). Now the nearby wall marker founds it on the first photo.
TEST(LRoomLoop, TheFirstPhotoFoundsTheMapOnAWallMarkerNearEnough) {
  const fs::path out = Scratch("l_room_origin");
  RunOtslam((kSource / "scenarios/l-room-loop.yaml").string() + " --out " + out.string() +
            " --seed 14");
  const otslam::map::MarkerMap map = otslam::map::LoadMap(out / "map.json");
  ASSERT_TRUE(map.HasOrigin());
  EXPECT_EQ(map.Origin().observations.front().photo, 1);
  EXPECT_EQ(map.Photos().front().number, 1);
  // Seen from within the 2 m (camera frame: x right, z ahead).
  const Eigen::Vector3d t = map.Origin().observations.front().T_camera_marker.translation();
  EXPECT_LE(std::hypot(t.x(), t.z()), 2.0);
}

// Seed 13: the loop's drift had put the robot 30 cm off when it looked east along the south
// wall before its last evasion and saw the origin from 0.84 m; the stop kept its pose and the
// origin was mapped a second time 31 cm from its node. A view of the origin that near now fixes
// the standing robot afresh. Markers of one ID are 0.42 m apart at the least (across a corner).
TEST(LRoomLoop, TheOriginSeenNearBeforeTheLastEvasionIsMappedOnce) {
  const fs::path out = Scratch("l_room_near_origin");
  RunOtslam((kSource / "scenarios/l-room-loop.yaml").string() + " --out " + out.string() +
            " --seed 13");
  const otslam::map::MarkerMap map = otslam::map::LoadMap(out / "map.json");
  const std::vector<otslam::map::MarkerNode>& nodes = map.Nodes();
  for (size_t i = 0; i < nodes.size(); ++i) {
    for (size_t j = i + 1; j < nodes.size(); ++j) {
      if (nodes[i].id != nodes[j].id) continue;
      EXPECT_GT((nodes[i].xy() - nodes[j].xy()).norm(), 0.35)
          << "nodes " << nodes[i].key << " and " << nodes[j].key;
    }
  }
}

TEST(ScenarioRun, BadScenarioIsExitCodeTwoNamingTheField) {
  const fs::path dir = Scratch("bad");
  fs::create_directories(dir);
  std::ofstream(dir / "bad.yaml") << "sim: {world: x.yaml}\nmission: {type: wander}\n";
  const Outcome run = RunOtslam((dir / "bad.yaml").string() + " --out " + (dir / "out").string());
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_THAT(run.output, HasSubstr("mission.type"));
}

// Starts `otslam run` and SIGKILLs it once map.json holds at least `photos` photos.
bool RunAndKill(const fs::path& scenario, const fs::path& out, int photos) {
  const pid_t child = fork();
  if (child == 0) {
    const int null = open("/dev/null", O_WRONLY);
    dup2(null, 1);
    dup2(null, 2);
    execl(OTSLAM_BINARY, OTSLAM_BINARY, "run", scenario.c_str(), "--out", out.c_str(),
          "--no-progress", static_cast<char*>(nullptr));
    _exit(127);
  }
  const fs::path map = out / "map.json";
  for (;;) {
    int status = 0;
    if (waitpid(child, &status, WNOHANG) == child) return false;  // finished before the kill
    if (fs::exists(map)) {
      try {
        if (static_cast<int>(otslam::map::LoadMap(map).Photos().size()) >= photos) break;
      } catch (const std::exception&) {
        ADD_FAILURE() << "a half-written map.json";
      }
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  kill(child, SIGKILL);
  int status = 0;
  waitpid(child, &status, 0);
  return true;
}

TEST(ScenarioRun, AKilledRunLeavesALoadableMapAndResumes) {
  const fs::path scenario = kSource / "scenarios/thesis-test1.yaml";
  for (int photos : {1, 7, 20}) {
    const fs::path out = Scratch("kill" + std::to_string(photos));
    if (!RunAndKill(scenario, out, photos)) {
      ADD_FAILURE() << "the run ended before " << photos << " photos";
      continue;
    }
    const otslam::map::MarkerMap killed = otslam::map::LoadMap(out / "map.json");
    EXPECT_GE(static_cast<int>(killed.Photos().size()), photos);
    const Outcome resumed = RunOtslam(scenario.string() + " --out " + out.string() + " --resume");
    const nlohmann::json r = Report(out);
    EXPECT_TRUE(r["resumed"].get<bool>());
    EXPECT_TRUE(r["completed"].get<bool>()) << r["end_reason"] << "\n" << resumed.output;
    EXPECT_GE(otslam::map::LoadMap(out / "map.json").Photos().size(), killed.Photos().size());
  }
}

}  // namespace
