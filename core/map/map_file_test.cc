#include "core/map/map_file.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/io/input_error.h"
#include "core/map/synthetic_scene.h"

namespace otslam::map {
namespace {

using ::testing::HasSubstr;

std::string ErrorOf(const std::string& text) {
  try {
    MapFromJson(text, "map.json");
  } catch (const io::InputError& e) {
    return std::string(e.what()) + " | field: " + e.field();
  }
  return "no error";
}

TEST(MapFile, TextIsTheJsonLibrarysOwnLayoutOfIt) {
  // The photo log is spliced in as text: the whole must still be json::dump(1) of the document.
  MarkerMap map = BuildMap(MakeScene(SceneOptions{}));
  map.set_client_state({{"photos", nlohmann::json::array()}, {"state", "C_a"}});
  const std::string text = MapToJson(map);
  EXPECT_EQ(nlohmann::json::parse(text).dump(1) + "\n", text);
  const MarkerMap empty(map.options());
  EXPECT_EQ(nlohmann::json::parse(MapToJson(empty)).dump(1) + "\n", MapToJson(empty));
}

std::string FileText(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST(MapFile, SaverWritesWhatSaveMapWritesAfterEveryPhoto) {
  const SyntheticScene scene = MakeScene(SceneOptions{});
  const std::filesystem::path file = std::filesystem::path(::testing::TempDir()) /
                                     ("otslam_map_saver." + std::to_string(getpid()) + ".json");
  MapSaver saver(file);
  MarkerMap map(scene.options.map);
  saver.Save(map);
  EXPECT_EQ(FileText(file), MapToJson(map));
  map.AddFirstPhoto(scene.photos[0], 0);
  for (size_t k = 0; k < scene.photos.size(); ++k) {
    if (k > 0) map.AddPhoto(scene.photos[k]);
    map.set_client_state({{"last_photo", static_cast<int>(k)}});
    saver.Save(map);
    ASSERT_EQ(FileText(file), MapToJson(map)) << "after photo " << k;
  }
  // Another map, with fewer photos, or as many but others: its own photos are written.
  MarkerMap fewer(scene.options.map);
  fewer.AddFirstPhoto(scene.photos[0], 0);
  saver.Save(fewer);
  EXPECT_EQ(FileText(file), MapToJson(fewer));
  MarkerMap other(scene.options.map);
  other.AddFirstPhoto(scene.photos[1], 0);
  saver.Save(other);
  EXPECT_EQ(FileText(file), MapToJson(other));
  std::filesystem::remove(file);
}

TEST(MapFile, RoundTripKeepsEverything) {
  MarkerMap map = BuildMap(MakeScene(SceneOptions{}));
  map.set_client_state({{"state", "C_a"}, {"photo", 44}});
  const std::string text = MapToJson(map);
  const MarkerMap back = MapFromJson(text, "map.json");
  EXPECT_EQ(MapToJson(back), text);
  EXPECT_EQ(back.Nodes().size(), map.Nodes().size());
  EXPECT_EQ(back.client_state()["state"], "C_a");
  // Observations are rebuilt from the photo log.
  const MarkerNode& node = back.Nodes().back();
  const Observation& o = node.observations.front();
  EXPECT_EQ(o.points[3], back.FindPhoto(o.photo)->detections[o.detection].points[3]);
}

// The robot's stop is kept; files written before it existed read as "not known".
TEST(MapFile, StopsRoundTripAndDefaultToUnknown) {
  SyntheticScene scene = MakeScene(SceneOptions{});
  for (size_t k = 0; k < scene.photos.size(); ++k) scene.photos[k].stop = static_cast<int>(k / 2);
  const std::string text = MapToJson(BuildMap(scene));
  const MarkerMap back = MapFromJson(text, "map.json");
  EXPECT_EQ(back.Photos()[3].stop, 1);
  EXPECT_EQ(MapToJson(back), text);
  nlohmann::json old = nlohmann::json::parse(text);
  for (nlohmann::json& photo : old["photos"]) photo.erase("stop");
  EXPECT_EQ(MapFromJson(old.dump(), "map.json").Photos()[3].stop, -1);
}

TEST(MapFile, ResumedMapEndsAsTheUninterruptedOne) {
  const SyntheticScene scene = MakeScene(SceneOptions{});
  const MarkerMap whole = BuildMap(scene);

  const std::filesystem::path file = std::filesystem::path(::testing::TempDir()) /
                                     ("otslam_map_resume." + std::to_string(getpid()) + ".json");
  MarkerMap first(scene.options.map);
  first.AddFirstPhoto(scene.photos[0], 0);
  for (int k = 1; k < 20; ++k) first.AddPhoto(scene.photos[k]);
  SaveMap(file, first);

  MarkerMap resumed = LoadMap(file);
  for (size_t k = 20; k < scene.photos.size(); ++k) resumed.AddPhoto(scene.photos[k]);
  EXPECT_EQ(MapToJson(resumed), MapToJson(whole));
  std::filesystem::remove(file);
}

TEST(MapFile, KeepsTheGrowingGateAndReadsOlderFilesWithout) {
  MapOptions options;
  options.association_gate_per_m2 = 0.005;
  const MarkerMap with(options);
  EXPECT_EQ(MapFromJson(MapToJson(with), "map.json").options().association_gate_per_m2, 0.005);
  nlohmann::json doc = nlohmann::json::parse(MapToJson(with));
  doc["options"].erase("association_gate_per_m2");
  EXPECT_EQ(MapFromJson(doc.dump(), "map.json").options().association_gate_per_m2, 0.0);
}

TEST(MapFile, KeepsTheNewMarkerBandAndReadsOlderFilesWithout) {
  MapOptions options;
  options.new_marker_min_gates = 2.0;
  const MarkerMap with(options);
  EXPECT_EQ(MapFromJson(MapToJson(with), "map.json").options().new_marker_min_gates, 2.0);
  nlohmann::json doc = nlohmann::json::parse(MapToJson(with));
  doc["options"].erase("new_marker_min_gates");
  EXPECT_EQ(MapFromJson(doc.dump(), "map.json").options().new_marker_min_gates, 1.0);
  doc["options"]["new_marker_min_gates"] = 0.5;
  EXPECT_THROW(MapFromJson(doc.dump(), "map.json"), std::exception);
}

TEST(MapFile, RejectsTruncatedNewerAndInconsistentFiles) {
  const std::string text = MapToJson(BuildMap(MakeScene(SceneOptions{})));
  EXPECT_THAT(ErrorOf(text.substr(0, text.size() / 2)), HasSubstr("not valid JSON"));
  EXPECT_THAT(ErrorOf(""), HasSubstr("not valid JSON"));

  nlohmann::json doc = nlohmann::json::parse(text);
  doc["format_version"] = kMapFormatVersion + 1;
  EXPECT_THAT(ErrorOf(doc.dump()), HasSubstr("newer than this program reads"));
  EXPECT_THAT(ErrorOf(doc.dump()), HasSubstr("field: format_version"));

  doc = nlohmann::json::parse(text);
  doc["photos"][2]["detections"][0]["points"].erase(0);
  EXPECT_THAT(ErrorOf(doc.dump()), HasSubstr("field: photos[2].detections[0].points"));

  doc = nlohmann::json::parse(text);
  doc["nodes"][1]["T_map_marker"]["R"][0] = 3.0;
  EXPECT_THAT(ErrorOf(doc.dump()), HasSubstr("rotation matrix"));

  doc = nlohmann::json::parse(text);
  doc["nodes"][1]["observations"][0]["photo"] = 999;
  EXPECT_THAT(ErrorOf(doc.dump()), HasSubstr("no photo with this number"));

  doc = nlohmann::json::parse(text);
  doc["options"].erase("mount");
  EXPECT_THAT(ErrorOf(doc.dump()), HasSubstr("field: options.mount"));

  doc = nlohmann::json::parse(text);
  doc["format"] = "something else";
  EXPECT_THAT(ErrorOf(doc.dump()), HasSubstr("otslam-map"));

  EXPECT_THROW(LoadMap("/nonexistent/map.json"), io::InputError);
}

TEST(MapFile, ThesisTablesUseCentimetresInTheOriginsFrame) {
  const MarkerMap map = BuildMap(MakeScene(SceneOptions{}));
  const std::string nodes = NodeTable(map);
  std::istringstream lines(nodes);
  std::string line;
  int rows = 0;
  std::string origin_row;
  while (std::getline(lines, line)) {
    if (line.empty() || line[0] == '#' || line.rfind("key", 0) == 0) continue;
    if (rows++ == 0) origin_row = line;
  }
  EXPECT_EQ(rows, static_cast<int>(map.Nodes().size()));
  EXPECT_EQ(origin_row.substr(0, 4), "0\t1\t");
  EXPECT_THAT(origin_row, HasSubstr("0.00\t0.00\t0.00\t0.00"));

  const std::string detections = DetectionTable(map);
  int detection_rows = 0;
  std::istringstream dl(detections);
  while (std::getline(dl, line)) detection_rows += !line.empty() && line[0] != '#';
  int expected = 1;  // the header row
  for (const PhotoRecord& p : map.Photos()) expected += static_cast<int>(p.detections.size());
  EXPECT_EQ(detection_rows, expected);
}

}  // namespace
}  // namespace otslam::map
