// Broken files through the real program, the way a user meets them: every one must end the
// command with exit code 2 and one line naming the file, the line or field, and what was
// expected. One table row per kind of mistake (issue 9): missing keys, wrong types, negative
// sizes, NaN, markers off their walls, overlapping boxes, unknown IDs, empty worlds, a
// calibration of the wrong image size, a truncated map, a map of a newer version, and more.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "tests/run_otslam.h"

namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

std::string Read(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// A repository file with one piece of it replaced (the piece must be there).
std::string Edited(const std::string& repo_file, const std::string& from, const std::string& to) {
  std::string text = Read(fs::path(OTSLAM_SOURCE_DIR) / repo_file);
  const size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << repo_file << " has no '" << from << "'";
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

// The 1-based line of a repository file where `text` first appears.
int LineOf(const std::string& repo_file, const std::string& text) {
  const std::string all = Read(fs::path(OTSLAM_SOURCE_DIR) / repo_file);
  return 1 + static_cast<int>(std::count(all.begin(), all.begin() + all.find(text), '\n'));
}

std::string Replace(std::string text, const std::string& from, const std::string& to) {
  for (size_t at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size()))
    text.replace(at, from.size(), to);
  return text;
}

struct File {
  std::string name;  // in the case's folder
  std::string text;  // {src}: the repository, {dir}: the case's folder
};

struct BrokenCase {
  std::string name;
  std::vector<File> files;
  std::string args;  // otslam's arguments, with {src} and {dir}
  // The message names this file (in the case's folder) ...
  std::string file;
  // ... and says these (the line or field, what was expected).
  std::vector<std::string> says;
};

// A valid scenario around a `sim:` and `mission:` section of the case's own.
std::string Scenario(const std::string& sim, const std::string& mission = "") {
  return "name: broken\nsim:\n" + sim + "mission:\n  type: explore\n" + mission;
}
const std::string kSim =
    "  world: {src}/worlds/thesis-arena.yaml\n  robot: {src}/robots/k0073.yaml\n"
    "  start: {x: 0.35, y: 0.30, yaw_deg: 0}\n";

// A world around walls and markers of the case's own.
std::string World(const std::string& rest) {
  return "name: broken\nwalls:\n  outline: [[0, 0], [1, 0], [1, 1], [0, 1]]\n  height: 0.3\n" +
         rest;
}
const std::string kOneMarker = "markers:\n  - {id: 1, wall: 0, along: 0.5, height: 0.13}\n";

const std::string kCamera =
    "%YAML:1.0\n---\nimage_width: 640\nimage_height: 480\n"
    "camera_matrix: !!opencv-matrix\n   rows: 3\n   cols: 3\n   dt: d\n"
    "   data: [ 595.03, 0., 311.2, 0., 599.44, 237.44, 0., 0., 1. ]\n"
    "distortion_coefficients: !!opencv-matrix\n   rows: 1\n   cols: 5\n   dt: d\n"
    "   data: [ 0.03866, 0.2162, -0.00378, -0.00045, -1.03014 ]\n";

const std::string kRender = "render --world {dir}/world.yaml --pose 0.3,0.3,0 --out {dir}/p.png";
const std::string kRenderRobot =
    "render --world {src}/worlds/thesis-arena.yaml --robot {dir}/robot.yaml --pose 0.3,0.3,0 "
    "--out {dir}/p.png";
const std::string kRun = "run {dir}/scenario.yaml --out {dir}/out --no-progress";
const std::string kResume = "run {dir}/scenario.yaml --out {dir}/out --resume --no-progress";
const std::string kDetect = "detect --calib {dir}/camera.yaml {dir}/photo.png";
const std::string kRobotd =
    "robotd --backend pi --config {dir}/pi.yaml --control-port 0 "
    "--vision-port 0";

// A map as a run saves it, with one photo of marker 1 taken as the origin.
const std::string kMap = R"({"format": "otslam-map", "format_version": 1,
 "options": {"association_gate_m": 0.15, "sightings_to_confirm": 2, "marker_side_m": 0.1,
   "mount": {"forward_m": 0.09, "left_m": 0, "height_m": 0.14, "pan_axis_forward_m": 0,
             "tilt_rad": 0}},
 "origin_height_m": 0.13, "next_key": 1,
 "photos": [{"number": 1, "robot": [0, 0, 0], "pan_rad": 0, "turns": 0, "detections": [
   {"id": 1, "index_in_photo": 0,
    "points": [[300, 200], [340, 200], [320, 205], [315, 212], [340, 240], [300, 240]],
    "T_camera_marker": {"R": [1, 0, 0, 0, 1, 0, 0, 0, 1], "t": [0, 0, 0.8]},
    "rms_px": 0.1, "ambiguity": 0.2}]}],
 "nodes": [{"key": 0, "id": 1,
   "T_map_marker": {"R": [1, 0, 0, 0, 1, 0, 0, 0, 1], "t": [0, 0, 0]},
   "sum_xy": [0, 0], "turns": 0,
   "observations": [{"photo": 1, "detection": 0,
     "T_map_marker": {"R": [1, 0, 0, 0, 1, 0, 0, 0, 1], "t": [0, 0, 0]}}]}],
 "candidates": [], "client_state": {}}
)";

std::vector<BrokenCase> Cases() {
  const std::string robot = "robots/k0073.yaml";
  // Errors in the chassis section point at its first line.
  const std::string chassis_line = "robot.yaml:" + std::to_string(LineOf(robot, "  length_m:"));
  return {
      // Worlds.
      {"world-missing-walls",
       {{"world.yaml", "name: broken\n" + kOneMarker}},
       kRender,
       "world.yaml",
       {"field 'walls'", "missing (it is required)"}},
      {"world-height-wrong-type",
       {{"world.yaml", Replace(World(kOneMarker), "height: 0.3", "height: tall")}},
       kRender,
       "world.yaml:4",
       {"field 'walls.height'", "expected a number, got 'tall'"}},
      {"world-negative-box-size",
       {{"world.yaml",
         World("boxes:\n  - {name: a, size: [-0.2, 0.2, 0.2], pose: [0.5, 0.5, 0]}\n" +
               kOneMarker)}},
       kRender,
       "world.yaml:6",
       {"field 'boxes[0].size'", "expected three positive sizes"}},
      {"world-nan-marker-height",
       {{"world.yaml", World("markers:\n  - {id: 1, wall: 0, along: 0.5, height: .nan}\n")}},
       kRender,
       "world.yaml:6",
       {"field 'markers[0].height'", "expected a finite number, got '.nan'"}},
      {"world-marker-off-its-wall",
       {{"world.yaml", World("markers:\n  - {id: 1, wall: 0, along: 0.95, height: 0.13}\n")}},
       kRender,
       "world.yaml:6",
       {"field 'markers[0].along'", "runs off wall 0", "expected along from 0.075 to 0.925"}},
      {"world-marker-above-its-wall",
       {{"world.yaml", World("markers:\n  - {id: 1, wall: 0, along: 0.5, height: 0.29}\n")}},
       kRender,
       "world.yaml:6",
       {"field 'markers[0].height'", "expected height from 0.075 to 0.225"}},
      {"world-overlapping-boxes",
       {{"world.yaml", World("boxes:\n  - {name: a, size: [0.2, 0.2, 0.2], pose: [0.5, 0.5, 0]}\n"
                             "  - {name: b, size: [0.2, 0.2, 0.2], pose: [0.6, 0.5, 0]}\n" +
                             kOneMarker)}},
       kRender,
       "world.yaml:7",
       {"field 'boxes[1].pose'", "box 'b' overlaps box 'a'"}},
      {"world-unknown-marker-id",
       {{"world.yaml", World("markers:\n  - {id: 7, wall: 0, along: 0.5, height: 0.13}\n")}},
       kRender,
       "world.yaml:6",
       {"field 'markers[0].id'", "unknown marker ID 7", "1 to 4"}},
      {"world-unknown-box",
       {{"world.yaml", World("markers:\n  - {id: 1, box: crate, face: +x, height: 0.1}\n")}},
       kRender,
       "world.yaml:6",
       {"field 'markers[0].box'", "no box named 'crate'"}},
      {"world-no-markers",
       {{"world.yaml", World("markers: []\n")}},
       kRender,
       "world.yaml:5",
       {"field 'markers'", "the world has no markers"}},
      {"world-list-as-a-key",  // yaml-cpp's own exception ended the program (SIGABRT)
       {{"world.yaml", "name: broken\n? [walls, boxes]\n: 1\n"}},
       kRender,
       "world.yaml:2",
       {"expected a plain name as a key, got a list or a map"}},
      {"world-empty-file", {{"world.yaml", ""}}, kRender, "world.yaml", {"the file is empty"}},
      {"world-not-yaml",
       {{"world.yaml", "name: [unclosed\n"}},
       kRender,
       "world.yaml:2",
       {"not valid YAML"}},
      {"world-misspelt-key",
       {{"world.yaml", World("markrs: []\n")}},
       kRender,
       "world.yaml:5",
       {"field 'markrs'", "unknown key (expected one of: name, walls"}},

      // Robot models.
      {"robot-missing-key",
       {{"robot.yaml", Edited(robot, "  mass_kg: 1.1\n", "")}},
       kRenderRobot,
       chassis_line,
       {"field 'chassis.mass_kg'", "missing (it is required)"}},
      {"robot-rays-wrong-type",
       {{"robot.yaml", Edited(robot, "rays: 7", "rays: many")}},
       kRenderRobot,
       "robot.yaml:",
       {"field 'ultrasonic.rays'", "expected an integer, got 'many'"}},
      {"robot-negative-length",
       {{"robot.yaml", Edited(robot, "length_m: 0.23", "length_m: -0.23")}},
       kRenderRobot,
       chassis_line,
       {"field 'chassis.length_m'", "expected a positive number, got -0.23"}},

      // Scenarios and their sim section.
      {"scenario-missing-mission",
       {{"scenario.yaml", "name: broken\nsim:\n" + kSim}},
       kRun,
       "scenario.yaml",
       {"field 'mission'", "missing (it is required)"}},
      {"scenario-misspelt-expectation",
       {{"scenario.yaml", Scenario(kSim) + "expect: {min_marker: 3}\n"}},
       kRun,
       "scenario.yaml:8",
       {"field 'expect.min_marker'", "unknown key", "min_markers"}},
      {"scenario-completed-wrong-type",
       {{"scenario.yaml", Scenario(kSim) + "expect: {completed: yes}\n"}},
       kRun,
       "scenario.yaml:8",
       {"field 'expect.completed'", "expected true or false, got 'yes'"}},
      {"scenario-negative-evasion-distance",
       {{"scenario.yaml", Scenario(kSim, "  explore:\n    evasion: {distance_m: -0.35}\n")}},
       kRun,
       "scenario.yaml:9",
       {"field 'mission.explore.evasion.distance_m'", "expected a positive number, got -0.35"}},
      {"scenario-missing-config-file",
       {{"scenario.yaml", Scenario(kSim, "  config: nowhere.yaml\n")}},
       kRun,
       "nowhere.yaml",
       {"cannot open the file"}},
      {"sim-start-outside-the-walls",
       {{"scenario.yaml",
         Scenario("  world: {src}/worlds/thesis-arena.yaml\n  robot: {src}/robots/k0073.yaml\n"
                  "  start: {x: 3.0, y: 0.30, yaw_deg: 0}\n")}},
       kRun,
       "scenario.yaml:5",
       {"field 'sim.start'", "the start position lies outside the world's walls"}},
      {"sim-missing-world",
       {{"scenario.yaml",
         Scenario("  robot: {src}/robots/k0073.yaml\n  start: {x: 0.35, y: 0.3, yaw_deg: 0}\n")}},
       kRun,
       "scenario.yaml:3",
       {"field 'sim.world'", "missing (it is required)"}},
      {"sim-yaw-out-of-range",
       {{"scenario.yaml", Replace(Scenario(kSim), "yaw_deg: 0", "yaw_deg: 720")}},
       kRun,
       "scenario.yaml:5",
       {"field 'sim.start.yaw_deg'", "expected a number from -360 to 360, got 720"}},
      {"sim-unknown-battery-level",
       {{"scenario.yaml", Scenario(kSim + "  battery: half\n")}},
       kRun,
       "scenario.yaml:6",
       {"field 'sim.battery'", "half", "full, nominal, low"}},
      {"faults-naming-a-marker-the-world-has-not",
       {{"scenario.yaml", Scenario(kSim, "faults:\n  lighting: {glare_markers: [P3, P42]}\n")}},
       kRun,
       "scenario.yaml:9",
       {"field 'faults'", "no marker named 'P42' (for glare)", "thesis-arena.yaml"}},

      // Camera calibrations.
      {"calibration-of-another-image-size",
       {{"camera.yaml", Replace(kCamera, "image_width: 640", "image_width: 800")}},
       kDetect,
       "camera.yaml",
       {"field 'image_width'", "800x480", "photo.png is 640x480"}},
      {"scenario-calibration-of-another-image-size",  // ended the run with SIGABRT
       {{"scenario.yaml", Scenario(kSim, "  camera: camera.yaml\n")},
        {"camera.yaml", Replace(kCamera, "image_width: 640", "image_width: 800")}},
       kRun,
       "camera.yaml",
       {"field 'image_width'", "expected a calibration of the robot's camera",
        "image 640x480 has another aspect ratio than the camera model's 800x480"}},
      {"calibration-missing-camera-matrix",
       {{"camera.yaml", kCamera.substr(0, kCamera.find("camera_matrix")) +
                            kCamera.substr(kCamera.find("distortion_coefficients"))}},
       kDetect,
       "camera.yaml",
       {"field 'camera_matrix'", "missing (it is required)"}},
      {"calibration-negative-focal-length",
       {{"camera.yaml", Replace(kCamera, "595.03", "-595.03")}},
       kDetect,
       "camera.yaml",
       {"field 'camera_matrix'", "focal lengths must be positive"}},
      {"calibration-not-a-calibration",
       {{"camera.yaml", "just some text\n"}},
       kDetect,
       "camera.yaml",
       {"expected a map with image_width, image_height, camera_matrix and "
        "distortion_coefficients"}},

      // Maps, read back by a resumed run.
      {"map-truncated",
       {{"scenario.yaml", Scenario(kSim)}, {"out/map.json", kMap.substr(0, kMap.size() / 2)}},
       kResume,
       "out/map.json:",
       {"not valid JSON (a truncated file?)"}},
      {"map-of-a-newer-version",
       {{"scenario.yaml", Scenario(kSim)},
        {"out/map.json", Replace(kMap, "\"format_version\": 1", "\"format_version\": 2")}},
       kResume,
       "out/map.json",
       {"field 'format_version'", "version 2 is newer than this program reads (1)"}},
      {"map-node-of-an-unknown-id",
       {{"scenario.yaml", Scenario(kSim)},
        {"out/map.json", Replace(kMap, "\"key\": 0, \"id\": 1", "\"key\": 0, \"id\": 9")}},
       kResume,
       "out/map.json",
       {"field 'nodes[0].id'", "expected an integer in 1..4"}},

      // The Pi's pin config.
      {"pi-line-used-twice",
       {{"pi.yaml", "pan: {line: 21}\n"}},
       kRobotd,
       "pi.yaml:1",
       {"field 'pan.line'", "line 21 is already used by drive.latch"}},
      {"pi-misspelt-key",
       {{"pi.yaml", "ultrasonic: {trigger: 26, echo: 23, readngs: 3}\n"}},
       kRobotd,
       "pi.yaml:1",
       {"field 'ultrasonic.readngs'", "unknown key"}},
  };
}

// ctest lists each case by its name, not its bytes.
void PrintTo(const BrokenCase& c, std::ostream* out) { *out << c.name; }

// A build without the simulator (the Pi's) has no `render`, and its `run` cannot open a
// simulated world: the cases through them are the simulator's.
std::vector<BrokenCase> CasesForThisBuild() {
  std::vector<BrokenCase> cases = Cases();
  if (OTSLAM_TEST_WITH_SIM) return cases;
  std::erase_if(cases, [](const BrokenCase& c) {
    return c.args.starts_with("render ") || c.args.starts_with("run ");
  });
  return cases;
}

class BrokenFile : public ::testing::TestWithParam<BrokenCase> {};

TEST_P(BrokenFile, ExitsTwoWithOneMessageNamingFileFieldAndExpectation) {
  const BrokenCase& c = GetParam();
  const fs::path dir = otslam::cli_testing::MakeUniqueTempDir("otslam-broken-" + c.name + "-");
  auto expand = [&](const std::string& text) {
    return Replace(Replace(text, "{src}", OTSLAM_SOURCE_DIR), "{dir}", dir.string());
  };
  for (const File& f : c.files) {
    fs::create_directories((dir / f.name).parent_path());
    std::ofstream(dir / f.name) << expand(f.text);
  }
  cv::imwrite((dir / "photo.png").string(), cv::Mat(480, 640, CV_8UC1, cv::Scalar(128)));

  const auto out = otslam::cli_testing::RunOtslam(expand(c.args));
  EXPECT_EQ(out.exit_code, 2) << out.output;
  std::string message = out.output;
  ASSERT_FALSE(message.empty());
  if (message.back() == '\n') message.pop_back();
  EXPECT_EQ(message.find('\n'), std::string::npos) << "more than one line:\n" << out.output;
  EXPECT_THAT(message, HasSubstr((dir / c.file).string()));
  for (const std::string& s : c.says) EXPECT_THAT(message, HasSubstr(s));
  fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(Table, BrokenFile, ::testing::ValuesIn(CasesForThisBuild()),
                         [](const ::testing::TestParamInfo<BrokenCase>& param) {
                           std::string name = param.param.name;
                           for (char& ch : name) ch = std::isalnum(ch) ? ch : '_';
                           return name;
                         });

}  // namespace
