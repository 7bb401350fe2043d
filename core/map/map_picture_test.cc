#include "core/map/map_picture.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <numbers>
#include <opencv2/imgcodecs.hpp>
#include <sstream>
#include <vector>

#include "core/map/synthetic_scene.h"
#include "core/optimise/optimise.h"

namespace otslam::map {
namespace {

std::string ReadText(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Pixels of roughly this colour (BGR) in the picture.
int CountColour(const cv::Mat& image, cv::Vec3b bgr) {
  int n = 0;
  for (int r = 0; r < image.rows; ++r) {
    for (int c = 0; c < image.cols; ++c) {
      const cv::Vec3b p = image.at<cv::Vec3b>(r, c);
      n += std::abs(p[0] - bgr[0]) < 30 && std::abs(p[1] - bgr[1]) < 30 &&
           std::abs(p[2] - bgr[2]) < 30;
    }
  }
  return n;
}

class MapPicture : public ::testing::Test {
 protected:
  void SetUp() override {
    scene = MakeScene(SceneOptions{});
    for (const TrueMarker& m : scene.markers) {
      overlay.truth.push_back({static_cast<int>(overlay.truth.size()), m.id, m.T_map_marker});
    }
    overlay.true_trajectory = scene.true_robot;
  }
  // Kept for a person to look at when the test fails.
  void TearDown() override {
    if (HasFailure()) return;
    for (const std::filesystem::path& file : written) std::filesystem::remove(file);
  }
  std::filesystem::path Out(const std::string& name) {
    return written.emplace_back(std::filesystem::path(::testing::TempDir()) /
                                ("otslam_" + std::to_string(getpid()) + "_" + name));
  }
  std::vector<std::filesystem::path> written;
  SyntheticScene scene;
  PictureOverlay overlay;
};

TEST_F(MapPicture, ComparisonShowsBothLayersTheTruthAndALegend) {
  const MarkerMap built = BuildMap(scene);
  const optimise::OptimisedMap joint = optimise::OptimiseJoint(built, scene.options.camera);
  overlay.trajectory = joint.robot;
  const auto png = Out("map_initial_vs_optimised.png"), svg = Out("map_initial_vs_optimised.svg");
  WriteComparisonPicture(MapMarkers(built), joint.AsMapMarkers(), overlay, PictureOptions{}, png,
                         svg);
  const cv::Mat image = cv::imread(png.string(), cv::IMREAD_COLOR);
  ASSERT_FALSE(image.empty());
  EXPECT_EQ(image.cols, PictureOptions{}.width_px);
  EXPECT_GT(image.rows, 400);
  EXPECT_GT(CountColour(image, {38, 38, 217}), 200);  // optimised markers (red)
  EXPECT_GT(CountColour(image, {51, 153, 26}), 200);  // ground truth (green)
  const std::string text = ReadText(svg);
  EXPECT_NE(text.find("<svg"), std::string::npos);
  EXPECT_NE(text.find("</svg>"), std::string::npos);
}

TEST_F(MapPicture, FinalMapDrawsWallsBoxesAndBounds) {
  const MarkerMap built = BuildMap(scene);
  const auto png = Out("map_final.png"), svg = Out("map_final.svg");
  WriteFinalMapPicture(MapMarkers(built), overlay, PictureOptions{}, png, svg);
  const cv::Mat image = cv::imread(png.string(), cv::IMREAD_COLOR);
  ASSERT_FALSE(image.empty());
  EXPECT_GT(CountColour(image, {38, 38, 38}), 2000);  // wall lines (near black)
  EXPECT_GT(CountColour(image, {26, 89, 140}), 100);  // box outlines (brown)
  EXPECT_TRUE(std::filesystem::exists(svg));
}

TEST_F(MapPicture, EmptyMapsStillDrawAFrame) {
  const auto png = Out("map_empty.png");
  WriteFinalMapPicture({}, PictureOverlay{}, PictureOptions{}, png, {});
  EXPECT_FALSE(cv::imread(png.string()).empty());
}

// A marker of `id` on a face of the box centred at (x, y) in the map frame (metres), of side
// `side`, turned by `yaw`; `face` 0..3 counts the faces anticlockwise from the one facing -x.
MapMarker OnBox(int key, int id, double x, double y, double yaw, int face, double side) {
  const double facing_yaw = yaw + std::numbers::pi + face * std::numbers::pi / 2;
  const Eigen::Vector3d out(std::cos(facing_yaw), std::sin(facing_yaw), 0.0);
  MapMarker m{key, id, Eigen::Isometry3d::Identity()};
  // Marker z into the face, y down, x = y cross z (docs/conventions.md).
  const Eigen::Vector3d into = -out, down(0, 0, -1);
  m.T_map_marker.linear() << down.cross(into), down, into;
  m.T_map_marker.translation() = Eigen::Vector3d(x, y, 0.0) + side / 2 * out;
  return m;
}

TEST(ObstacleBoxesTest, TheFacesOfOneBoxMakeOneBoxAndOtherBoxesTheirOwn) {
  const double side = 0.16, yaw = 0.3;
  std::vector<MapMarker> markers = {
      OnBox(0, 2, 1.0, 0.5, yaw, 0, side),  // two faces of one box
      OnBox(1, 3, 1.0, 0.5, yaw, 1, side),
      OnBox(2, 4, 1.6, 0.2, -0.2, 2, side),   // another box
      {3, 1, Eigen::Isometry3d::Identity()},  // a wall marker: no box
  };
  // The second face measured 1 cm off: the box drawn between.
  markers[1].T_map_marker.translation().x() += 0.01;
  const std::vector<ObstacleBox> boxes = ObstacleBoxes(markers, side);
  ASSERT_EQ(boxes.size(), 2u);
  EXPECT_EQ(boxes[0].markers, 2);
  EXPECT_EQ(boxes[1].markers, 1);
  // Thesis plane: x = y_M, z = -x_M.
  EXPECT_NEAR(boxes[0].centre.x(), 0.5, 1e-9);
  EXPECT_NEAR(boxes[0].centre.y(), -1.005, 1e-9);
  EXPECT_NEAR(boxes[1].centre.x(), 0.2, 1e-9);
  EXPECT_NEAR(boxes[1].centre.y(), -1.6, 1e-9);
  // Box sides along +-axis and its normal: the heading modulo 90 degrees.
  const auto quarter_turn_residue = [](const Eigen::Vector2d& axis, double thesis_yaw) {
    const double d = std::atan2(axis.y(), axis.x()) - thesis_yaw;
    return std::remainder(d, std::numbers::pi / 2);
  };
  // The thesis plane is the map's floor turned by -90 degrees: headings agree modulo 90.
  EXPECT_NEAR(quarter_turn_residue(boxes[0].axis, yaw), 0.0, 1e-9);
  EXPECT_NEAR(quarter_turn_residue(boxes[1].axis, -0.2), 0.0, 1e-9);
}

TEST(MapExtentTest, IsMaxMinusMinInTheThesisPlane) {
  MapMarker a, b;
  a.T_map_marker.translation() = Eigen::Vector3d(0.2, -0.5, 0.1);
  b.T_map_marker.translation() = Eigen::Vector3d(1.4, 1.5, 0.1);
  const Eigen::Vector2d extent = MapExtent({a, b});
  EXPECT_NEAR(extent.x(), 2.0, 1e-12);  // along y_M
  EXPECT_NEAR(extent.y(), 1.2, 1e-12);  // along x_M
}

}  // namespace
}  // namespace otslam::map
