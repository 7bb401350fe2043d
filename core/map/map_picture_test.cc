#include "core/map/map_picture.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <sstream>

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
  std::filesystem::path Out(const std::string& name) {
    return std::filesystem::path(::testing::TempDir()) / ("otslam_" + name);
  }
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
