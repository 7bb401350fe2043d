#include "sim/world_loader.h"

#include <gtest/gtest.h>

#include <cmath>

namespace otslam::sim {
namespace {

const std::filesystem::path kSource(OTSLAM_SOURCE_DIR);
const std::filesystem::path kData = kSource / "tests/data/sim";

std::string LoadError(const std::filesystem::path& file) {
  try {
    LoadWorld(file);
  } catch (const io::InputError& e) {
    return e.what();
  }
  return "loaded without an error";
}

// Each broken file and the exact message (after "<path>:") that a user sees for it.
struct BrokenFile {
  const char* name;
  const char* message;
};

const BrokenFile kBrokenFiles[] = {
    {"missing-walls", "1: field 'walls': missing (it is required)"},
    {"wall-height-not-a-number", "4: field 'walls.height': expected a number, got 'tall'"},
    {"negative-box-size",
     "6: field 'boxes[0].size': expected three positive sizes [x, y, height] (metres), got [0.2, "
     "-0.2, 0.25]"},
    {"nan-box-pose", "6: field 'boxes[0].pose[1]': expected a finite number, got '.nan'"},
    {"clockwise-walls",
     "3: field 'walls.outline': the corners go clockwise; list them counter-clockwise seen from "
     "above (the inside on the left of each wall)"},
    {"self-crossing-walls",
     "3: field 'walls.outline': wall 0 crosses or touches wall 2: the outline must be a simple "
     "polygon"},
    {"two-corners-only",
     "3: field 'walls.outline': expected at least 3 corners [x, y] (metres), got 2"},
    {"misspelt-key",
     "5: field 'walls.thicknes': unknown key (expected one of: outline, height, thickness)"},
    {"marker-off-its-wall",
     "8: field 'markers[0].along': the marker (0.15 m wide with its quiet zone) at 0.95 m runs off "
     "wall 0, which is 1 m long: expected along from 0.075 to 0.925"},
    {"marker-above-its-wall",
     "8: field 'markers[0].height': the marker centre at 0.28 m puts the marker (0.15 m tall with "
     "its quiet zone) off wall 0, which is 0.3 m high: expected height from 0.075 to 0.225"},
    {"marker-off-its-box-face",
     "9: field 'markers[1].along': the marker (0.15 m wide with its quiet zone) at 0.02 m runs off "
     "the +x face of box 'a', which is 0.2 m long: expected along from 0.075 to 0.125"},
    {"overlapping-markers", "10: field 'markers[2]': the marker overlaps markers[0] on wall 0"},
    {"overlapping-boxes", "7: field 'boxes[1].pose': box 'b' overlaps box 'a'"},
    {"duplicate-box-names", "7: field 'boxes[1].name': a box named 'a' already exists"},
    {"box-outside-the-walls",
     "6: field 'boxes[0].pose': box 'a' reaches outside the walls: its corner (1.05, 0.4) is not "
     "inside the outline"},
    {"unknown-marker-id",
     "9: field 'markers[1].id': unknown marker ID 7: the printable markers are 1 to 4 (thesis "
     "Table 2.1)"},
    {"no-markers",
     "7: field 'markers': the world has no markers: expected at least one for the robot to see"},
    {"marker-on-a-missing-box",
     "9: field 'markers[1].box': no box named 'c' (boxes are listed before markers)"},
    {"marker-on-wall-and-box", "8: field 'markers[0]': give either 'wall' or 'box', not both"},
    {"marker-without-a-surface",
     "8: field 'markers[0]': missing 'wall' (a wall index), 'box' (a box name) or 'floor' ([x, "
     "y]): the surface the marker is stuck on"},
    {"floor-marker-outside-the-walls",
     "7: field 'markers[1].floor': the marker (0.15 m wide with its quiet zone) at (0.95, 0.5) is "
     "not inside the walls"},
    {"floor-marker-with-a-height",
     "7: field 'markers[1].height': 'height' belongs to markers on a wall or a box, not on the "
     "floor"},
    {"marker-on-the-box-top",
     "9: field 'markers[1].face': expected one of -y, +x, +y, -x, got '+z'"},
    {"wall-index-out-of-range",
     "8: field 'markers[0].wall': expected an integer from 0 to 3, got 4"},
    {"unknown-light-type",
     "12: field 'lighting.lights[0].type': expected one of directional, spot, got 'laser'"},
    {"colour-out-of-range",
     "11: field 'textures.walls.colour[1]': expected a number from 0 to 1, got 1.7"},
    {"not-yaml", "6: not valid YAML: illegal flow end"},
};

TEST(LoadWorld, EachBrokenFileGetsItsMessage) {
  for (const BrokenFile& broken : kBrokenFiles) {
    const auto file = kData / "broken" / (std::string(broken.name) + ".yaml");
    EXPECT_EQ(LoadError(file), file.string() + ":" + broken.message) << broken.name;
  }
  // Every file in the folder is in the table.
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(kData / "broken")) {
    (void)entry;
    ++files;
  }
  EXPECT_EQ(files, static_cast<int>(std::size(kBrokenFiles)));
}

TEST(LoadWorld, MissingFile) {
  EXPECT_EQ(LoadError(kData / "nope.yaml"),
            (kData / "nope.yaml").string() + ": cannot open the file");
}

TEST(LoadWorld, ResolvesMarkerFramesOnWallsAndBoxes) {
  const World world = LoadWorld(kData / "small.yaml");
  EXPECT_EQ(world.name, "small");
  ASSERT_EQ(world.markers.size(), 2u);
  // On the south wall (0,0)->(1,0), 0.5 m along, facing north (+y): z into the wall (-y), y
  // down, x to the viewer's right (-x, seen facing south).
  const PlacedMarker& wall = world.markers[0];
  EXPECT_EQ(wall.surface, "wall 0");
  EXPECT_TRUE(wall.T_world_marker.translation().isApprox(Eigen::Vector3d(0.5, 0.0, 0.13)));
  Eigen::Matrix3d facing_north;
  facing_north << -1, 0, 0, 0, 0, -1, 0, -1, 0;
  EXPECT_TRUE(wall.T_world_marker.linear().isApprox(facing_north));
  // Centred on the +x face of a 0.2 m box at (0.5, 0.5): facing +x, z into the box (-x).
  const PlacedMarker& box = world.markers[1];
  EXPECT_EQ(box.surface, "box a +x");
  EXPECT_TRUE(box.T_world_marker.translation().isApprox(Eigen::Vector3d(0.6, 0.5, 0.13)));
  Eigen::Matrix3d facing_east;
  facing_east << 0, 0, -1, 1, 0, 0, 0, -1, 0;
  EXPECT_TRUE(box.T_world_marker.linear().isApprox(facing_east));
  EXPECT_DOUBLE_EQ(box.side_m, 0.10);
  EXPECT_DOUBLE_EQ(box.quiet_zone_m, 0.025);
}

double DistanceToSegment(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                         const Eigen::Vector2d& b) {
  const double s = std::clamp((p - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
  return (a + s * (b - a) - p).norm();
}

// Gap between two non-crossing polylines, given as closed outlines.
double Gap(const std::vector<Eigen::Vector2d>& a, const std::vector<Eigen::Vector2d>& b) {
  double gap = INFINITY;
  for (int pass = 0; pass < 2; ++pass) {
    const auto& points = pass == 0 ? a : b;
    const auto& edges = pass == 0 ? b : a;
    for (const auto& p : points) {
      for (size_t i = 0; i < edges.size(); ++i) {
        gap = std::min(gap, DistanceToSegment(p, edges[i], edges[(i + 1) % edges.size()]));
      }
    }
  }
  return gap;
}

std::vector<Eigen::Vector2d> Outline(const Box& box) {
  const auto corners = box.Footprint();
  return {corners.begin(), corners.end()};
}

// What the exploration needs from a world: markers facing into free space, at the camera's
// height, and corridors of at least 30 cm (thesis section 3.7.5) around every box.
void ExpectExplorable(const World& world) {
  for (const PlacedMarker& m : world.markers) {
    const Eigen::Vector3d centre = m.T_world_marker.translation();
    const Eigen::Vector3d in_front = centre - 0.2 * m.T_world_marker.linear().col(2);
    EXPECT_TRUE(world.IsInsideWalls(in_front.head<2>())) << m.name;
    EXPECT_NEAR(centre.z(), 0.13, 1e-12) << m.name;
    EXPECT_NEAR(m.T_world_marker.linear().col(1).z(), -1.0, 1e-12) << m.name << " is not upright";
  }
  for (size_t i = 0; i < world.boxes.size(); ++i) {
    EXPECT_GE(Gap(Outline(world.boxes[i]), world.walls.polygon), 0.30) << world.boxes[i].name;
    for (size_t j = i + 1; j < world.boxes.size(); ++j) {
      EXPECT_GE(Gap(Outline(world.boxes[i]), Outline(world.boxes[j])), 0.30)
          << world.boxes[i].name << " and " << world.boxes[j].name;
    }
  }
}

// The overhead camera's floor reference in the characterisation world: flat on the floor, its
// printed top (-y) along world x, z into the floor.
TEST(LoadWorld, ResolvesAMarkerLyingOnTheFloor) {
  const World world = LoadWorld(kSource / "worlds/open-floor.yaml");
  const PlacedMarker* floor = nullptr;
  for (const PlacedMarker& m : world.markers) floor = m.surface == "floor" ? &m : floor;
  ASSERT_NE(floor, nullptr);
  EXPECT_EQ(floor->id, 2);
  EXPECT_NEAR(floor->T_world_marker.translation().z(), 0.0, 1e-12);
  const Eigen::Matrix3d R = floor->T_world_marker.linear();
  EXPECT_TRUE(R.col(1).isApprox(-Eigen::Vector3d::UnitX()));
  EXPECT_TRUE(R.col(2).isApprox(-Eigen::Vector3d::UnitZ()));
  EXPECT_NEAR(R.determinant(), 1.0, 1e-12);
}

TEST(LoadWorld, ThesisArena) {
  const World world = LoadWorld(kSource / "worlds/thesis-arena.yaml");
  EXPECT_EQ(world.walls.polygon,
            (std::vector<Eigen::Vector2d>{{0.0, 0.0}, {2.0, 0.0}, {2.0, 1.2}, {0.0, 1.2}}));
  EXPECT_DOUBLE_EQ(world.walls.height_m, 0.30);
  ASSERT_EQ(world.boxes.size(), 2u);
  int wall_markers = 0;
  std::vector<int> obstacle_ids;
  for (const PlacedMarker& m : world.markers) {
    if (m.surface.rfind("wall", 0) == 0) {
      EXPECT_EQ(m.id, 1) << m.name;
      EXPECT_EQ(m.name, "P" + std::to_string(wall_markers));
      ++wall_markers;
    } else {
      obstacle_ids.push_back(m.id);
    }
  }
  EXPECT_EQ(wall_markers, 10);
  EXPECT_EQ(obstacle_ids, (std::vector<int>{2, 3, 4}));
  ExpectExplorable(world);
}

TEST(LoadWorld, LRoom) {
  const World world = LoadWorld(kSource / "worlds/l-room.yaml");
  EXPECT_EQ(world.walls.polygon.size(), 6u);
  EXPECT_GT(world.markers.size(), 20u);
  EXPECT_EQ(world.boxes.size(), 4u);
  EXPECT_LT(world.lighting.gradient.GainAt({4.0, 1.0}), world.lighting.gradient.GainAt({0, 1.0}));
  ExpectExplorable(world);
}

}  // namespace
}  // namespace otslam::sim
