#include "sim/world_loader.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <sstream>

#include "core/markers/marker_model.h"

namespace otslam::sim {
namespace {

constexpr double kTolerance = 1e-9;  // metres; touching is allowed, overlapping is not

std::string Format(double v) {
  std::ostringstream out;
  out << v;
  return out.str();
}

std::string Format(const Eigen::Vector2d& p) {
  return "(" + Format(p.x()) + ", " + Format(p.y()) + ")";
}

Eigen::Vector2d ReadVector2(const io::YamlField& f) {
  const auto v = f.Numbers(2);
  return {v[0], v[1]};
}

Eigen::Vector3d ReadVector3(const io::YamlField& f) {
  const auto v = f.Numbers(3);
  return {v[0], v[1], v[2]};
}

double Cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

// True when the closed segments ab and cd share at least one point.
bool SegmentsTouch(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c,
                   const Eigen::Vector2d& d) {
  const double d1 = Cross(b - a, c - a), d2 = Cross(b - a, d - a);
  const double d3 = Cross(d - c, a - c), d4 = Cross(d - c, b - c);
  auto on_segment = [](const Eigen::Vector2d& p, const Eigen::Vector2d& q,
                       const Eigen::Vector2d& r) {  // r on pq, given collinear
    return std::min(p.x(), q.x()) - kTolerance <= r.x() &&
           r.x() <= std::max(p.x(), q.x()) + kTolerance &&
           std::min(p.y(), q.y()) - kTolerance <= r.y() &&
           r.y() <= std::max(p.y(), q.y()) + kTolerance;
  };
  if (((d1 > kTolerance && d2 < -kTolerance) || (d1 < -kTolerance && d2 > kTolerance)) &&
      ((d3 > kTolerance && d4 < -kTolerance) || (d3 < -kTolerance && d4 > kTolerance))) {
    return true;
  }
  return (std::abs(d1) <= kTolerance && on_segment(a, b, c)) ||
         (std::abs(d2) <= kTolerance && on_segment(a, b, d)) ||
         (std::abs(d3) <= kTolerance && on_segment(c, d, a)) ||
         (std::abs(d4) <= kTolerance && on_segment(c, d, b));
}

double SignedArea(const std::vector<Eigen::Vector2d>& polygon) {
  double area = 0.0;
  for (size_t i = 0; i < polygon.size(); ++i) {
    area += Cross(polygon[i], polygon[(i + 1) % polygon.size()]);
  }
  return area / 2;
}

Walls ParseWalls(const io::YamlField& f) {
  f.ExpectOnlyKeys({"outline", "height", "thickness"});
  Walls walls;
  const io::YamlField outline = f.Required("outline");
  for (const auto& corner : outline.Elements()) walls.polygon.push_back(ReadVector2(corner));
  const size_t n = walls.polygon.size();
  if (n < 3) outline.Fail("expected at least 3 corners [x, y] (metres), got " + std::to_string(n));
  for (size_t i = 0; i < n; ++i) {
    if ((walls.polygon[(i + 1) % n] - walls.polygon[i]).norm() < 1e-6) {
      outline.Elements()[(i + 1) % n].Fail("this corner repeats the one before it");
    }
  }
  for (size_t i = 0; i < n; ++i) {
    for (size_t j = i + 2; j < n; ++j) {
      if (i == 0 && j == n - 1) continue;  // neighbours through the closing corner
      if (SegmentsTouch(walls.polygon[i], walls.polygon[(i + 1) % n], walls.polygon[j],
                        walls.polygon[(j + 1) % n])) {
        outline.Fail("wall " + std::to_string(i) + " crosses or touches wall " + std::to_string(j) +
                     ": the outline must be a simple polygon");
      }
    }
  }
  if (SignedArea(walls.polygon) < 0) {
    outline.Fail(
        "the corners go clockwise; list them counter-clockwise seen from above (the inside on the "
        "left of each wall)");
  }
  walls.height_m = f.PositiveNumberOr("height", walls.height_m);
  walls.thickness_m = f.PositiveNumberOr("thickness", walls.thickness_m);
  return walls;
}

// Separating-axis test for two convex quadrilaterals; touching does not count as overlapping.
bool FootprintsOverlap(const std::array<Eigen::Vector2d, 4>& a,
                       const std::array<Eigen::Vector2d, 4>& b) {
  for (const auto* shape : {&a, &b}) {
    for (int k = 0; k < 4; ++k) {
      const Eigen::Vector2d edge = (*shape)[(k + 1) % 4] - (*shape)[k];
      const Eigen::Vector2d axis(-edge.y(), edge.x());
      double a_min = INFINITY, a_max = -INFINITY, b_min = INFINITY, b_max = -INFINITY;
      for (int i = 0; i < 4; ++i) {
        a_min = std::min(a_min, axis.dot(a[i]));
        a_max = std::max(a_max, axis.dot(a[i]));
        b_min = std::min(b_min, axis.dot(b[i]));
        b_max = std::max(b_max, axis.dot(b[i]));
      }
      if (a_max <= b_min + kTolerance || b_max <= a_min + kTolerance) return false;
    }
  }
  return true;
}

Box ParseBox(const io::YamlField& f, const World& world) {
  f.ExpectOnlyKeys({"name", "size", "pose"});
  Box box;
  const io::YamlField name = f.Required("name");
  box.name = name.String();
  for (const auto& other : world.boxes) {
    if (other.name == box.name) name.Fail("a box named '" + box.name + "' already exists");
  }
  const io::YamlField size = f.Required("size");
  box.size_m = ReadVector3(size);
  if (box.size_m.minCoeff() <= 0.0) {
    size.Fail("expected three positive sizes [x, y, height] (metres), got [" +
              Format(box.size_m.x()) + ", " + Format(box.size_m.y()) + ", " +
              Format(box.size_m.z()) + "]");
  }
  const io::YamlField pose = f.Required("pose");
  const Eigen::Vector3d xy_yaw = ReadVector3(pose);
  box.pose = {xy_yaw.x(), xy_yaw.y(), geometry::WrapAngle(xy_yaw.z())};

  const auto corners = box.Footprint();
  const auto& wall = world.walls.polygon;
  for (const auto& corner : corners) {
    if (!world.IsInsideWalls(corner)) {
      pose.Fail("box '" + box.name + "' reaches outside the walls: its corner " + Format(corner) +
                " is not inside the outline");
    }
  }
  for (int k = 0; k < 4; ++k) {
    for (size_t i = 0; i < wall.size(); ++i) {
      if (SegmentsTouch(corners[k], corners[(k + 1) % 4], wall[i], wall[(i + 1) % wall.size()])) {
        pose.Fail("box '" + box.name + "' crosses wall " + std::to_string(i));
      }
    }
  }
  for (const auto& other : world.boxes) {
    if (FootprintsOverlap(corners, other.Footprint())) {
      pose.Fail("box '" + box.name + "' overlaps box '" + other.name + "'");
    }
  }
  return box;
}

// A flat face a marker can sit on: a wall's inner side or a box's side, seen from the side the
// marker faces. `start` to `end` runs along the floor; `facing` points from the face toward
// whoever can see it.
struct Face {
  std::string description;
  Eigen::Vector2d start, end, facing;
  double height_m;
};

Face WallFace(const Walls& walls, int index) {
  const size_t n = walls.polygon.size();
  const Eigen::Vector2d a = walls.polygon[index], b = walls.polygon[(index + 1) % n];
  const Eigen::Vector2d s = (b - a).normalized();
  // Counter-clockwise outline: the inside lies to the left of each wall.
  return {"wall " + std::to_string(index), a, b, Eigen::Vector2d(-s.y(), s.x()), walls.height_m};
}

Face BoxFace(const Box& box, int edge, const std::string& label) {
  const auto corners = box.Footprint();
  const Eigen::Vector2d a = corners[edge], b = corners[(edge + 1) % 4];
  const Eigen::Vector2d s = (b - a).normalized();
  // Counter-clockwise footprint: outside lies to the right of each edge.
  return {"the " + label + " face of box '" + box.name + "'", a, b, Eigen::Vector2d(s.y(), -s.x()),
          box.size_m.z()};
}

struct MarkerDefaults {
  double side_m = markers::DefaultMarkerGeometry().side_m;
  double quiet_zone_m = markers::DefaultMarkerGeometry().quiet_zone_m;
  std::optional<double> height_m;
};

MarkerDefaults ParseMarkerDefaults(const std::optional<io::YamlField>& f) {
  MarkerDefaults d;
  if (!f) return d;
  f->ExpectOnlyKeys({"size", "quiet_zone", "height"});
  d.side_m = f->PositiveNumberOr("size", d.side_m);
  d.quiet_zone_m = f->NonNegativeNumberOr("quiet_zone", d.quiet_zone_m);
  if (f->Has("height")) d.height_m = f->Required("height").NonNegativeNumber();
  return d;
}

Face ParseMarkerFace(const io::YamlField& f, const World& world, PlacedMarker& marker) {
  const bool on_wall = f.Has("wall"), on_box = f.Has("box");
  if (on_wall == on_box) {
    f.Fail(on_wall ? "give either 'wall' or 'box', not both"
                   : "missing 'wall' (a wall index), 'box' (a box name) or 'floor' ([x, y]): "
                     "the surface the marker is stuck on");
  }
  if (on_wall) {
    if (f.Has("face")) f.Required("face").Fail("'face' belongs to markers on a box");
    const int n = static_cast<int>(world.walls.polygon.size());
    const int index = f.Required("wall").Integer(0, n - 1);
    marker.surface = "wall " + std::to_string(index);
    return WallFace(world.walls, index);
  }
  const io::YamlField box_field = f.Required("box");
  const std::string box_name = box_field.String();
  const Box* box = nullptr;
  for (const auto& b : world.boxes) box = b.name == box_name ? &b : box;
  if (!box) box_field.Fail("no box named '" + box_name + "' (boxes are listed before markers)");
  static const std::vector<std::string> kFaces = {"-y", "+x", "+y", "-x"};  // footprint edges
  const std::string face = f.Required("face").Choice(kFaces);
  const int edge = static_cast<int>(std::find(kFaces.begin(), kFaces.end(), face) - kFaces.begin());
  marker.surface = "box " + box_name + " " + face;
  return BoxFace(*box, edge, face);
}

// Where a marker sits on its face, kept to check that markers on one face do not overlap.
struct Footprint2 {
  std::string surface;
  size_t index;  // in the file's marker list
  double along_min, along_max, height_min, height_max;
};

// A marker lying flat on the floor at `floor: [x, y]`, its printed top (-y) along world yaw
// `roll`: the floor reference of an overhead camera (core/motion/overhead_rig.h).
PlacedMarker ParseFloorMarker(const io::YamlField& f, const World& world, double roll,
                              PlacedMarker& marker, std::vector<Footprint2>& taken) {
  for (const char* key : {"wall", "box", "face", "along", "height"}) {
    if (f.Has(key)) {
      f.Required(key).Fail(std::string("'") + key +
                           "' belongs to markers on a wall or a box, not on the floor");
    }
  }
  const io::YamlField at = f.Required("floor");
  const Eigen::Vector2d centre = ReadVector2(at);
  const double half = (marker.side_m / 2 + marker.quiet_zone_m) *
                      (std::abs(std::cos(roll)) + std::abs(std::sin(roll)));
  for (const Eigen::Vector2d& corner :
       {Eigen::Vector2d(-half, -half), Eigen::Vector2d(half, -half), Eigen::Vector2d(half, half),
        Eigen::Vector2d(-half, half)}) {
    if (!world.IsInsideWalls(centre + corner)) {
      at.Fail("the marker (" + Format(2 * half) + " m wide with its quiet zone) at " +
              Format(centre) + " is not inside the walls");
    }
  }
  marker.surface = "floor";
  for (const auto& other : taken) {
    if (other.surface == marker.surface && centre.x() - half < other.along_max - kTolerance &&
        other.along_min < centre.x() + half - kTolerance &&
        centre.y() - half < other.height_max - kTolerance &&
        other.height_min < centre.y() + half - kTolerance) {
      at.Fail("the marker overlaps markers[" + std::to_string(other.index) + "] on the floor");
    }
  }
  taken.push_back({marker.surface, taken.size(), centre.x() - half, centre.x() + half,
                   centre.y() - half, centre.y() + half});
  // Marker frame: z into the floor, -y (the printed top) along `roll`, x = y cross z.
  const Eigen::Vector3d z(0.0, 0.0, -1.0);
  const Eigen::Vector3d y(-std::cos(roll), -std::sin(roll), 0.0);
  marker.T_world_marker.linear() << y.cross(z), y, z;
  marker.T_world_marker.translation() = Eigen::Vector3d(centre.x(), centre.y(), 0.0);
  return marker;
}

PlacedMarker ParseMarker(const io::YamlField& f, const World& world, const MarkerDefaults& defaults,
                         std::vector<Footprint2>& taken) {
  f.ExpectOnlyKeys({"name", "id", "size", "quiet_zone", "wall", "box", "face", "along", "height",
                    "roll", "floor"});
  PlacedMarker marker;
  marker.name = f.StringOr("name", "");
  const io::YamlField id = f.Required("id");
  marker.id = id.Integer();
  if (marker.id < 1 || marker.id > markers::kNumMarkerIds) {
    id.Fail("unknown marker ID " + std::to_string(marker.id) +
            ": the printable markers are 1 to 4 (thesis Table 2.1)");
  }
  marker.side_m = f.PositiveNumberOr("size", defaults.side_m);
  marker.quiet_zone_m = f.NonNegativeNumberOr("quiet_zone", defaults.quiet_zone_m);
  const double roll = f.NumberOr("roll", 0.0);
  if (f.Has("floor")) return ParseFloorMarker(f, world, roll, marker, taken);

  const Face face = ParseMarkerFace(f, world, marker);
  const double length = (face.end - face.start).norm();
  // Half the extent of the printed square (with its quiet zone) along and up the face.
  const double half = (marker.side_m / 2 + marker.quiet_zone_m) *
                      (std::abs(std::cos(roll)) + std::abs(std::sin(roll)));
  const double along = f.Has("along") ? f.Required("along").Number() : length / 2;
  if (along - half < -kTolerance || along + half > length + kTolerance) {
    (f.Has("along") ? f.Required("along") : f)
        .Fail("the marker (" + Format(2 * half) + " m wide with its quiet zone) at " +
              Format(along) + " m runs off " + face.description + ", which is " + Format(length) +
              " m long: expected along from " + Format(half) + " to " + Format(length - half));
  }
  if (!f.Has("height") && !defaults.height_m) {
    f.Fail(
        "missing 'height' (the marker centre's height above the floor, metres) and no "
        "marker_defaults.height");
  }
  const io::YamlField height_field = f.Has("height") ? f.Required("height") : f;
  const double height = f.Has("height") ? height_field.Number() : *defaults.height_m;
  if (height - half < -kTolerance || height + half > face.height_m + kTolerance) {
    height_field.Fail("the marker centre at " + Format(height) + " m puts the marker (" +
                      Format(2 * half) + " m tall with its quiet zone) off " + face.description +
                      ", which is " + Format(face.height_m) + " m high: expected height from " +
                      Format(half) + " to " + Format(face.height_m - half));
  }
  for (const auto& other : taken) {
    if (other.surface == marker.surface && along - half < other.along_max - kTolerance &&
        other.along_min < along + half - kTolerance &&
        height - half < other.height_max - kTolerance &&
        other.height_min < height + half - kTolerance) {
      f.Fail("the marker overlaps markers[" + std::to_string(other.index) + "] on " +
             face.description);
    }
  }
  taken.push_back(
      {marker.surface, taken.size(), along - half, along + half, height - half, height + half});

  // Marker frame: z into the face, y down, x = y cross z (to the right, seen facing the marker).
  const Eigen::Vector2d s = (face.end - face.start).normalized();
  const Eigen::Vector3d z(-face.facing.x(), -face.facing.y(), 0.0);
  const Eigen::Vector3d y(0.0, 0.0, -1.0);
  Eigen::Matrix3d upright;
  upright << y.cross(z), y, z;
  marker.T_world_marker.linear() = upright * Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitZ());
  const Eigen::Vector2d centre = face.start + along * s;
  marker.T_world_marker.translation() = Eigen::Vector3d(centre.x(), centre.y(), height);
  return marker;
}

Light ParseLight(const io::YamlField& f) {
  Light light;
  const std::string type = f.Required("type").Choice({"directional", "spot"});
  if (type == "directional") {
    f.ExpectOnlyKeys({"type", "direction", "intensity"});
    const io::YamlField direction = f.Required("direction");
    light.direction = ReadVector3(direction);
    if (light.direction.norm() < 1e-9) direction.Fail("expected a non-zero direction [x, y, z]");
    light.direction.normalize();
  } else {
    f.ExpectOnlyKeys({"type", "position", "aim", "cone", "softness", "intensity"});
    light.kind = Light::Kind::kSpot;
    light.position = ReadVector3(f.Required("position"));
    const io::YamlField aim = f.Required("aim");
    light.aim = ReadVector3(aim);
    if ((light.aim - light.position).norm() < 1e-6) aim.Fail("the spot aims at its own position");
    light.direction = (light.aim - light.position).normalized();
    if (f.Has("cone")) {
      light.cone_half_angle_rad = f.Required("cone").Number(0.0, std::numbers::pi / 2);
    }
    light.softness_rad = f.NonNegativeNumberOr("softness", light.softness_rad);
  }
  light.intensity = f.NonNegativeNumberOr("intensity", light.intensity);
  return light;
}

Lighting ParseLighting(const io::YamlField& f) {
  f.ExpectOnlyKeys({"ambient", "background", "lights", "gradient"});
  Lighting lighting;
  lighting.ambient = f.NonNegativeNumberOr("ambient", lighting.ambient);
  if (f.Has("background")) lighting.background = f.Required("background").Number(0.0, 1.0);
  if (auto lights = f.Optional("lights")) {
    for (const auto& light : lights->Elements()) lighting.lights.push_back(ParseLight(light));
  }
  if (auto g = f.Optional("gradient")) {
    g->ExpectOnlyKeys({"from", "to", "gain_from", "gain_to"});
    lighting.gradient.from = ReadVector2(g->Required("from"));
    const io::YamlField to = g->Required("to");
    lighting.gradient.to = ReadVector2(to);
    if ((lighting.gradient.to - lighting.gradient.from).norm() < 1e-6) {
      to.Fail("expected a point other than 'from' (the gradient runs from one to the other)");
    }
    lighting.gradient.gain_from = g->Required("gain_from").NonNegativeNumber();
    lighting.gradient.gain_to = g->Required("gain_to").NonNegativeNumber();
  }
  return lighting;
}

void ParseSurfaceTexture(const std::optional<io::YamlField>& f, SurfaceTexture& texture) {
  if (!f) return;
  f->ExpectOnlyKeys({"pattern", "colour", "contrast", "scale"});
  if (auto pattern = f->Optional("pattern")) {
    static const std::vector<std::string> kNames = {"plain", "tiles", "planks", "wood",
                                                    "cardboard"};
    const std::string name = pattern->Choice(kNames);
    texture.pattern = static_cast<SurfaceTexture::Pattern>(
        std::find(kNames.begin(), kNames.end(), name) - kNames.begin());
  }
  if (auto colour = f->Optional("colour")) {
    const auto rgb = colour->Elements();
    if (rgb.size() != 3) colour->Fail("expected [red, green, blue], each from 0 to 1");
    for (int c = 0; c < 3; ++c) texture.colour_rgb[c] = rgb[c].Number(0.0, 1.0);
  }
  if (f->Has("contrast")) texture.contrast = f->Required("contrast").Number(0.0, 1.0);
  texture.scale_m = f->PositiveNumberOr("scale", texture.scale_m);
}

Textures ParseTextures(const io::YamlField& f) {
  f.ExpectOnlyKeys({"seed", "floor", "walls", "boxes"});
  Textures textures;
  if (f.Has("seed")) {
    textures.seed = static_cast<std::uint64_t>(f.Required("seed").Integer(0, 2147483647));
  }
  ParseSurfaceTexture(f.Optional("floor"), textures.floor);
  ParseSurfaceTexture(f.Optional("walls"), textures.walls);
  ParseSurfaceTexture(f.Optional("boxes"), textures.boxes);
  return textures;
}

}  // namespace

World ParseWorld(const io::YamlField& root) {
  root.ExpectOnlyKeys(
      {"name", "walls", "boxes", "marker_defaults", "markers", "lighting", "textures"});
  World world;
  world.file = root.file();
  world.name = root.Required("name").String();
  world.walls = ParseWalls(root.Required("walls"));
  if (auto boxes = root.Optional("boxes")) {
    for (const auto& box : boxes->Elements()) world.boxes.push_back(ParseBox(box, world));
  }
  const MarkerDefaults defaults = ParseMarkerDefaults(root.Optional("marker_defaults"));
  const io::YamlField markers = root.Required("markers");
  std::vector<Footprint2> taken;
  for (const auto& marker : markers.Elements()) {
    world.markers.push_back(ParseMarker(marker, world, defaults, taken));
  }
  if (world.markers.empty()) {
    markers.Fail("the world has no markers: expected at least one for the robot to see");
  }
  if (auto lighting = root.Optional("lighting")) world.lighting = ParseLighting(*lighting);
  if (auto textures = root.Optional("textures")) world.textures = ParseTextures(*textures);
  return world;
}

World LoadWorld(const std::filesystem::path& file) {
  return ParseWorld(io::YamlField::LoadFile(file));
}

}  // namespace otslam::sim
