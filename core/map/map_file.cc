#include "core/map/map_file.h"

#include <cmath>
#include <fstream>
#include <iomanip>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string_view>
#include <utility>

#include "core/io/atomic_file.h"
#include "core/io/input_error.h"

namespace otslam::map {

using nlohmann::json;

json PoseToJson(const Eigen::Isometry3d& pose) {
  json r = json::array();
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) r.push_back(pose.linear()(i, j));
  }
  const Eigen::Vector3d& t = pose.translation();
  return {{"R", std::move(r)}, {"t", {t.x(), t.y(), t.z()}}};
}

json Pose2ToJson(const geometry::Pose2& p) { return {p.x, p.y, p.yaw}; }

namespace {

json DetectionToJson(const markers::MarkerDetection& d) {
  json points = json::array();
  for (const Eigen::Vector2d& p : d.points) points.push_back({p.x(), p.y()});
  json out = {{"id", d.id},
              {"index_in_photo", d.index_in_photo},
              {"points", std::move(points)},
              {"T_camera_marker", PoseToJson(d.T_camera_marker)},
              {"rms_px", d.rms_px},
              {"ambiguity", d.ambiguity}};
  if (d.alternative) out["alternative"] = PoseToJson(*d.alternative);
  return out;
}

json NodeToJson(const MarkerNode& node) {
  json observations = json::array();
  for (const Observation& o : node.observations) {
    observations.push_back({{"photo", o.photo},
                            {"detection", o.detection},
                            {"T_map_marker", PoseToJson(o.T_map_marker)}});
  }
  return {{"key", node.key},
          {"id", node.id},
          {"T_map_marker", PoseToJson(node.T_map_marker)},
          {"sum_xy", {node.sum_xy.x(), node.sum_xy.y()}},
          {"turns", node.turns},
          {"observations", std::move(observations)}};
}

// A JSON value that knows its path ("photos[3].robot") so every rejection names the field.
class Field {
 public:
  Field(const json& value, std::string path, const std::filesystem::path& file)
      : value_(value), path_(std::move(path)), file_(file) {}

  [[noreturn]] void Fail(const std::string& problem) const {
    throw io::InputError(file_, 0, path_, problem);
  }
  Field operator[](const char* key) const {
    if (!value_.is_object()) Fail("expected an object");
    auto it = value_.find(key);
    const std::string child = path_.empty() ? key : path_ + "." + key;
    if (it == value_.end()) throw io::InputError(file_, 0, child, "missing");
    return Field(*it, child, file_);
  }
  bool Has(const char* key) const { return value_.is_object() && value_.contains(key); }
  std::vector<Field> Elements(size_t expected = 0) const {
    if (!value_.is_array()) Fail("expected an array");
    if (expected && value_.size() != expected) {
      Fail("expected " + std::to_string(expected) + " elements, found " +
           std::to_string(value_.size()));
    }
    std::vector<Field> out;
    for (size_t i = 0; i < value_.size(); ++i) {
      out.emplace_back(value_[i], path_ + "[" + std::to_string(i) + "]", file_);
    }
    return out;
  }
  double Number() const {
    if (!value_.is_number()) Fail("expected a number");
    const double v = value_.get<double>();
    if (!std::isfinite(v)) Fail("expected a finite number");
    return v;
  }
  int Int(int min, int max) const {
    if (!value_.is_number_integer()) Fail("expected an integer");
    const long long v = value_.get<long long>();
    if (v < min || v > max) {
      Fail("expected an integer in " + std::to_string(min) + ".." + std::to_string(max));
    }
    return static_cast<int>(v);
  }
  std::string String() const {
    if (!value_.is_string()) Fail("expected a string");
    return value_.get<std::string>();
  }
  Eigen::Vector2d Vector2() const {
    const auto e = Elements(2);
    return {e[0].Number(), e[1].Number()};
  }
  geometry::Pose2 Pose2() const {
    const auto e = Elements(3);
    return {e[0].Number(), e[1].Number(), e[2].Number()};
  }
  Eigen::Isometry3d Pose() const {
    const auto r = (*this)["R"].Elements(9);
    const auto t = (*this)["t"].Elements(3);
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    for (int i = 0; i < 9; ++i) pose.linear()(i / 3, i % 3) = r[i].Number();
    for (int i = 0; i < 3; ++i) pose.translation()(i) = t[i].Number();
    const Eigen::Matrix3d error =
        pose.linear().transpose() * pose.linear() - Eigen::Matrix3d::Identity();
    if (error.norm() > 1e-6 || pose.linear().determinant() < 0.0) {
      (*this)["R"].Fail("expected a rotation matrix (orthonormal, determinant +1)");
    }
    return pose;
  }
  const json& value() const { return value_; }

 private:
  const json& value_;
  std::string path_;
  const std::filesystem::path& file_;
};

constexpr int kMaxInt = 1 << 30;

markers::MarkerDetection DetectionFromJson(const Field& f) {
  markers::MarkerDetection d;
  d.id = f["id"].Int(1, markers::kUnknownMarkerId);
  d.index_in_photo = f["index_in_photo"].Int(0, kMaxInt);
  const auto points = f["points"].Elements(markers::kPointsPerMarker);
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  for (int i = 0; i < markers::kPointsPerMarker; ++i) {
    d.points[i] = points[i].Vector2();
    sum += d.points[i];
  }
  d.centroid = sum / markers::kPointsPerMarker;
  d.T_camera_marker = f["T_camera_marker"].Pose();
  d.rms_px = f["rms_px"].Number();
  d.ambiguity = f["ambiguity"].Number();
  if (f.Has("alternative")) d.alternative = f["alternative"].Pose();
  return d;
}

}  // namespace

// Rebuilds a MarkerMap's private state from a parsed file (a friend of MarkerMap).
class MapFileReader {
 public:
  static MarkerMap Read(const json& document, const std::filesystem::path& file) {
    const Field root(document, "", file);
    if (!document.is_object()) root.Fail("expected a JSON object (an otslam map)");
    if (root["format"].String() != "otslam-map") root["format"].Fail("expected \"otslam-map\"");
    const int version = root["format_version"].Int(1, kMaxInt);
    if (version > kMapFormatVersion) {
      root["format_version"].Fail("version " + std::to_string(version) +
                                  " is newer than this program reads (" +
                                  std::to_string(kMapFormatVersion) + "); update otslam");
    }
    const Field o = root["options"];
    MapOptions options;
    options.association_gate_m = o["association_gate_m"].Number();
    // Maps written before the growing gate have none.
    if (o.Has("association_gate_per_m2")) {
      options.association_gate_per_m2 = o["association_gate_per_m2"].Number();
    }
    if (o.Has("new_marker_min_gates")) {
      options.new_marker_min_gates = o["new_marker_min_gates"].Number();
    }
    options.sightings_to_confirm = o["sightings_to_confirm"].Int(1, kMaxInt);
    options.marker_side_m = o["marker_side_m"].Number();
    const Field mount = o["mount"];
    options.mount.forward_m = mount["forward_m"].Number();
    options.mount.left_m = mount["left_m"].Number();
    options.mount.height_m = mount["height_m"].Number();
    options.mount.pan_axis_forward_m = mount["pan_axis_forward_m"].Number();
    options.mount.tilt_rad = mount["tilt_rad"].Number();
    if (std::string why; !options.IsValid(&why)) o.Fail(why);

    MarkerMap map(options);
    map.origin_height_m_ = root["origin_height_m"].Number();
    map.next_key_ = root["next_key"].Int(0, kMaxInt);
    for (const Field& p : root["photos"].Elements()) {
      PhotoRecord photo;
      photo.number = p["number"].Int(0, kMaxInt);
      if (!map.photos_.empty() && photo.number <= map.photos_.back().number) {
        p["number"].Fail("photo numbers must increase");
      }
      photo.robot = p["robot"].Pose2();
      photo.pan_rad = p["pan_rad"].Number();
      photo.turns = p["turns"].Int(0, kMaxInt);
      photo.stop = p.Has("stop") ? p["stop"].Int(-1, kMaxInt) : -1;
      for (const Field& d : p["detections"].Elements()) {
        photo.detections.push_back(DetectionFromJson(d));
      }
      map.photos_.push_back(std::move(photo));
    }
    map.IndexAll();  // photo_index_, needed to resolve observations

    std::set<int> keys;
    auto read_nodes = [&](const Field& list, std::vector<MarkerNode>& out) {
      for (const Field& n : list.Elements()) {
        MarkerNode node;
        node.key = n["key"].Int(0, map.next_key_ - 1);
        if (!keys.insert(node.key).second) n["key"].Fail("key used twice");
        node.id = n["id"].Int(1, markers::kNumMarkerIds);
        node.T_map_marker = n["T_map_marker"].Pose();
        node.sum_xy = n["sum_xy"].Vector2();
        node.turns = n["turns"].Int(0, kMaxInt);
        for (const Field& ob : n["observations"].Elements()) {
          Observation obs;
          obs.photo = ob["photo"].Int(0, kMaxInt);
          const PhotoRecord* photo = map.FindPhoto(obs.photo);
          if (!photo) ob["photo"].Fail("no photo with this number in \"photos\"");
          obs.detection = ob["detection"].Int(0, static_cast<int>(photo->detections.size()) - 1);
          const markers::MarkerDetection& d = photo->detections[obs.detection];
          if (d.id != node.id) ob["detection"].Fail("that detection has another marker ID");
          obs.T_camera_marker = d.T_camera_marker;
          obs.robot = photo->robot;
          obs.pan_rad = photo->pan_rad;
          obs.T_map_marker = ob["T_map_marker"].Pose();
          obs.points = d.points;
          obs.ambiguity = d.ambiguity;
          obs.turns = photo->turns;
          node.observations.push_back(obs);
        }
        if (node.observations.empty()) n["observations"].Fail("a node needs an observation");
        out.push_back(std::move(node));
      }
    };
    read_nodes(root["nodes"], map.nodes_);
    read_nodes(root["candidates"], map.candidates_);
    if (!map.nodes_.empty() && map.nodes_.front().key != 0) {
      root["nodes"].Fail("the first node must be the origin (key 0)");
    }
    if (map.nodes_.empty() && (!map.candidates_.empty() || !map.photos_.empty())) {
      root["nodes"].Fail("photos or candidates without an origin node");
    }
    for (const MarkerNode& c : map.candidates_) {
      if (c.times_seen() >= options.sightings_to_confirm) {
        root["candidates"].Fail("candidate " + std::to_string(c.key) +
                                " has enough sightings to be a node");
      }
    }
    const Field state = root["client_state"];
    if (!state.value().is_object()) state.Fail("expected an object");
    map.client_state_ = state.value();
    map.IndexAll();
    return map;
  }
};

namespace {

// A photo's object as it stands in the file's photo array: dump(1) at the array's depth (two),
// so each of its lines, the first included, is indented two spaces more. JSON strings hold no
// raw newline: every newline is a line break of the layout.
std::string PhotoText(const PhotoRecord& p) {
  json detections = json::array();
  for (const auto& d : p.detections) detections.push_back(DetectionToJson(d));
  const json photo = {{"number", p.number},   {"robot", Pose2ToJson(p.robot)},
                      {"pan_rad", p.pan_rad}, {"turns", p.turns},
                      {"stop", p.stop},       {"detections", std::move(detections)}};
  std::string text = "  ";
  for (const char c : photo.dump(1)) {
    text += c;
    if (c == '\n') text += "  ";
  }
  return text;
}

// The whole file into `text`, `photo_texts` being PhotoText of each of map.Photos(): what
// json::dump(1) gives for the document with the photos in it, the photos' array spliced in as
// text (the document's keys are sorted, so "photos" is its last, at depth one). `text` is
// assigned, its capacity kept: a saver writes the file again after every photo into one buffer
// (freeing a buffer that size made glibc consolidate its free lists at every save).
void MapText(const MarkerMap& map, const std::vector<std::string>& photo_texts, std::string& text) {
  const MapOptions& o = map.options();
  json nodes = json::array(), candidates = json::array();
  for (const MarkerNode& n : map.Nodes()) nodes.push_back(NodeToJson(n));
  for (const MarkerNode& n : map.Candidates()) candidates.push_back(NodeToJson(n));
  // Keys are never given back, so the next one follows the largest in use.
  int next_key = 0;
  for (const auto* list : {&map.Nodes(), &map.Candidates()}) {
    for (const MarkerNode& n : *list) next_key = std::max(next_key, n.key + 1);
  }
  const json document = {{"format", "otslam-map"},
                         {"format_version", kMapFormatVersion},
                         {"options",
                          {{"association_gate_m", o.association_gate_m},
                           {"association_gate_per_m2", o.association_gate_per_m2},
                           {"new_marker_min_gates", o.new_marker_min_gates},
                           {"sightings_to_confirm", o.sightings_to_confirm},
                           {"marker_side_m", o.marker_side_m},
                           {"mount",
                            {{"forward_m", o.mount.forward_m},
                             {"left_m", o.mount.left_m},
                             {"height_m", o.mount.height_m},
                             {"pan_axis_forward_m", o.mount.pan_axis_forward_m},
                             {"tilt_rad", o.mount.tilt_rad}}}}},
                         {"origin_height_m", map.origin_height_m()},
                         {"next_key", next_key},
                         {"photos", json::array()},
                         {"nodes", std::move(nodes)},
                         {"candidates", std::move(candidates)},
                         {"client_state", map.client_state()}};
  const std::string head = document.dump(1);
  constexpr std::string_view kEmptyPhotos = "\n \"photos\": []\n}";
  if (!head.ends_with(kEmptyPhotos)) throw std::logic_error("map file: \"photos\" is not last");
  if (photo_texts.empty()) {
    text.assign(head).append("\n");
    return;
  }
  constexpr std::string_view kOpen = "[\n", kBetween = ",\n", kClose = "\n ]\n}\n";
  size_t size = head.size() - 4 + kOpen.size() + kClose.size();
  for (const std::string& p : photo_texts) size += p.size() + kBetween.size();
  text.clear();
  text.reserve(size);
  text.append(head, 0, head.size() - 4);  // less the empty array's "[]\n}"
  text += kOpen;
  for (size_t i = 0; i < photo_texts.size(); ++i) {
    if (i > 0) text += kBetween;
    text += photo_texts[i];
  }
  text += kClose;
}

}  // namespace

std::string MapToJson(const MarkerMap& map) {
  std::vector<std::string> photo_texts;
  for (const PhotoRecord& p : map.Photos()) photo_texts.push_back(PhotoText(p));
  std::string text;
  MapText(map, photo_texts, text);
  return text;
}

MarkerMap MapFromJson(const std::string& text, const std::filesystem::path& origin) {
  json document;
  try {
    document = json::parse(text);
  } catch (const json::parse_error& e) {
    // Byte offset to a line number, so a truncated or hand-edited file is easy to find.
    const size_t upto = std::min(static_cast<size_t>(e.byte), text.size());
    const int line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + upto, '\n'));
    throw io::InputError(origin, line, "",
                         std::string("not valid JSON (a truncated file?): ") + e.what());
  } catch (const json::exception& e) {  // a number too large for a double ("1e400")
    throw io::InputError(origin, 0, "", std::string("not a valid map: ") + e.what());
  }
  return MapFileReader::Read(document, origin);
}

void SaveMap(const std::filesystem::path& file, const MarkerMap& map) {
  io::WriteFileAtomically(file, MapToJson(map));
}

void MapSaver::Save(const MarkerMap& map) {
  const std::vector<PhotoRecord>& photos = map.Photos();
  // Photos are only ever appended to a map: the texts kept are those of its first photos, unless
  // this is another map (fewer photos, or another photo where the last kept one was).
  if (photo_texts_.size() > photos.size() ||
      (!photo_texts_.empty() && photos[photo_texts_.size() - 1].number != last_number_)) {
    photo_texts_.clear();
  }
  for (size_t i = photo_texts_.size(); i < photos.size(); ++i) {
    photo_texts_.push_back(PhotoText(photos[i]));
  }
  if (!photos.empty()) last_number_ = photos.back().number;
  MapText(map, photo_texts_, text_);
  io::WriteFileAtomically(file_, text_, durability_);
}

MarkerMap LoadMap(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw io::InputError(file, 0, "", "cannot open the map file");
  std::ostringstream text;
  text << in.rdbuf();
  return MapFromJson(text.str(), file);
}

namespace {

constexpr double kCm = 100.0;
constexpr double kDeg = 180.0 / M_PI;

// The thesis's frame is the origin marker's: points of M are taken through its inverse.
Eigen::Vector3d ToOriginFrame(const MarkerMap& map, const Eigen::Vector3d& p_map) {
  return MapFromOriginMarker(map.origin_height_m()).inverse() * p_map;
}

}  // namespace

std::string DetectionTable(const MarkerMap& map) {
  std::ostringstream out;
  out << std::fixed << std::setprecision(3);
  out << "# otslam detection list (the thesis's lista.dat). Pixels: OpenCV centres. t: camera\n"
         "# frame, cm. R: row-major. Robot: thesis x-z plane of the origin marker, cm, and its\n"
         "# heading about the thesis's y axis, degrees (docs/map-format.md).\n";
  out << "photo\tid\tindex";
  for (int i = 1; i <= markers::kPointsPerMarker; ++i) out << "\tu" << i << "\tv" << i;
  out << "\ttx_cm\tty_cm\ttz_cm";
  for (int i = 1; i <= 3; ++i) {
    for (int j = 1; j <= 3; ++j) out << "\tr" << i << j;
  }
  out << "\trms_px\tambiguity\trobot_x_cm\trobot_z_cm\trobot_heading_deg\tpan_deg\tturns\n";
  for (const PhotoRecord& p : map.Photos()) {
    const Eigen::Vector3d robot = ToOriginFrame(map, Eigen::Vector3d(p.robot.x, p.robot.y, 0.0));
    for (const markers::MarkerDetection& d : p.detections) {
      out << p.number << '\t' << d.id << '\t' << d.index_in_photo;
      for (const Eigen::Vector2d& q : d.points) out << '\t' << q.x() << '\t' << q.y();
      const Eigen::Vector3d t = d.T_camera_marker.translation() * kCm;
      out << '\t' << t.x() << '\t' << t.y() << '\t' << t.z();
      const Eigen::Matrix3d& r = d.T_camera_marker.linear();
      out << std::setprecision(6);
      for (int i = 0; i < 3; ++i) {
        for (int j = 0; j < 3; ++j) out << '\t' << r(i, j);
      }
      out << std::setprecision(3);
      out << '\t' << d.rms_px << '\t' << d.ambiguity << '\t' << robot.x() * kCm << '\t'
          << robot.z() * kCm << '\t' << ToThesisAngle(p.robot.yaw) * kDeg << '\t'
          << p.pan_rad * kDeg << '\t' << p.turns << '\n';
    }
  }
  return out.str();
}

std::string NodeTable(const MarkerMap& map) {
  std::ostringstream out;
  out << std::fixed << std::setprecision(2);
  out << "# otslam map (the thesis's Mapa.dat): confirmed markers in the origin marker's frame,\n"
         "# cm (x along its wall, y down, z into its wall: the room is at negative z), orientation "
         "about y in\n"
         "# degrees relative to the origin (docs/map-format.md).\n";
  out << "key\tid\tx_cm\ty_cm\tz_cm\torientation_deg\ttimes_seen\tturns\n";
  for (const MarkerNode& n : map.Nodes()) {
    const Eigen::Vector3d p = ToOriginFrame(map, n.T_map_marker.translation()) * kCm;
    out << n.key << '\t' << n.id << '\t' << p.x() << '\t' << p.y() << '\t' << p.z() << '\t'
        << ToThesisAngle(n.yaw_rad()) * kDeg << '\t' << n.times_seen() << '\t' << n.turns << '\n';
  }
  return out.str();
}

}  // namespace otslam::map
