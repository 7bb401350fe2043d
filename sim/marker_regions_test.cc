#include "sim/marker_regions.h"

#include <gtest/gtest.h>

#include <numbers>
#include <opencv2/imgproc.hpp>

#include "sim/camera_mount.h"
#include "sim/camera_warp.h"
#include "sim/renderer.h"
#include "sim/world_loader.h"

namespace otslam::sim {
namespace {

const std::filesystem::path kArena =
    std::filesystem::path(OTSLAM_SOURCE_DIR) / "worlds/thesis-arena.yaml";

// A 10 cm marker with a 2.5 cm quiet zone, `distance_m` ahead of a camera at the origin
// looking along world +x (image right = world -y, image down = world -z), facing it (its -z
// toward the camera) and `offset_m` to the image's right.
PlacedMarker MarkerAhead(double distance_m, double offset_m = 0.0) {
  PlacedMarker marker;
  // Its x along image right (world -y), y along image down (world -z), z away from the camera.
  marker.T_world_marker.linear() << 0, 0, 1, -1, 0, 0, 0, -1, 0;
  marker.T_world_marker.translation() = Eigen::Vector3d(distance_m, -offset_m, 0.0);
  return marker;
}

Eigen::Isometry3d CameraAlongX() {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() << 0, 0, 1, -1, 0, 0, 0, -1, 0;  // camera x = world -y, y = world -z, z = world x
  return T;
}

TEST(MarkerRegions, HoldTheMarkerAndItsQuietZoneAsTheLensShowsThem) {
  const camera::CameraModel camera = camera::ThesisCamera();
  const CameraWarp warp = MakeCameraWarp(camera);
  const PlacedMarker marker = MarkerAhead(1.0, 0.25);  // off to the right, where the lens bends
  const MarkerRegionOptions options;
  const std::vector<cv::Rect> regions =
      MarkerRegions(CameraAlongX(), camera, warp.pinhole, std::span(&marker, 1), options);
  ASSERT_EQ(regions.size(), 1u);
  // Every point of the quiet zone's outline lies inside, at least the margin from the edge.
  const Eigen::Isometry3d T_camera_marker = CameraAlongX().inverse() * marker.T_world_marker;
  const double half = marker.side_m / 2 + marker.quiet_zone_m;
  double slack = INFINITY;
  for (int k = 0; k < 400; ++k) {
    const double t = -half + 2 * half * (k % 100) / 99.0;
    const Eigen::Vector3d p = k < 100   ? Eigen::Vector3d(t, -half, 0)
                              : k < 200 ? Eigen::Vector3d(t, half, 0)
                              : k < 300 ? Eigen::Vector3d(-half, t, 0)
                                        : Eigen::Vector3d(half, t, 0);
    const Eigen::Vector2d uv = camera.Project(T_camera_marker * p);
    const cv::Rect& r = regions[0];
    slack = std::min({slack, uv.x() - r.x, r.x + r.width - 1 - uv.x(), uv.y() - r.y,
                      r.y + r.height - 1 - uv.y()});
  }
  EXPECT_GE(slack, options.margin_px - 1.0);
  EXPECT_LT(slack, options.margin_px + 2.0);  // and not much more
}

TEST(MarkerRegions, NoneForMarkersFacingAwayOrBehind) {
  const camera::CameraModel camera = camera::ThesisCamera();
  const CameraWarp warp = MakeCameraWarp(camera);
  PlacedMarker away = MarkerAhead(1.0);
  away.T_world_marker.linear() =
      away.T_world_marker.linear() * Eigen::Vector3d(-1, 1, -1).asDiagonal();
  PlacedMarker behind = MarkerAhead(-1.0);
  behind.T_world_marker.linear() =
      behind.T_world_marker.linear() * Eigen::Vector3d(-1, 1, -1).asDiagonal();  // faces it
  for (const PlacedMarker& marker : {away, behind}) {
    EXPECT_TRUE(MarkerRegions(CameraAlongX(), camera, warp.pinhole, std::span(&marker, 1)).empty());
  }
}

TEST(MarkerRegions, AMarkerReachingBehindTheCameraIsCutAtItsPlane) {
  // A long strip beside the camera, from 1 m behind to 1 m ahead, facing the optical axis: its
  // front half is in view at the image's left.
  const camera::CameraModel camera = camera::ThesisCamera();
  const CameraWarp warp = MakeCameraWarp(camera);
  PlacedMarker strip;
  strip.side_m = 2.0;
  strip.quiet_zone_m = 0.0;
  // Marker x along world x, y along world -z, z into the wall (world +y): facing -y, at y = 0.3.
  strip.T_world_marker.linear() << 1, 0, 0, 0, 0, 1, 0, -1, 0;
  strip.T_world_marker.translation() = Eigen::Vector3d(0.0, 0.3, 0.0);
  const std::vector<cv::Rect> regions =
      MarkerRegions(CameraAlongX(), camera, warp.pinhole, std::span(&strip, 1));
  ASSERT_EQ(regions.size(), 1u);
  EXPECT_EQ(regions[0].x, 0);
  EXPECT_LT(regions[0].x + regions[0].width, camera.width / 2);
  EXPECT_EQ(regions[0].height, camera.height);
}

TEST(MarkerRegions, NearbyRegionsAreMergedAndAllAreDisjoint) {
  const camera::CameraModel camera = camera::ThesisCamera();
  const CameraWarp warp = MakeCameraWarp(camera);
  const std::vector<PlacedMarker> markers = {MarkerAhead(1.0, -0.2), MarkerAhead(1.0, -0.05),
                                             MarkerAhead(1.0, 0.3)};
  const std::vector<cv::Rect> regions =
      MarkerRegions(CameraAlongX(), camera, warp.pinhole, markers);
  // The first two, 15 cm apart with 2.5 cm quiet zones, nearly touch: one region.
  ASSERT_EQ(regions.size(), 2u);
  EXPECT_TRUE((regions[0] & regions[1]).empty());
}

// The renderer supersamples around the markers only; there its pixels are those of the whole
// photo supersampled (without blur, which reaches across a region's edge), and elsewhere the
// one-sample pixels differ little.
TEST(MarkerRegions, PixelsInsideAreThoseOfTheWholePhotoSupersampled) {
  const World world = LoadWorld(kArena);
  RendererOptions options = DefaultRendererOptions();
  options.texel_m = 0.004;
  options.noise_sigma = 0.0;
  options.blur_sigma_px = 0.0;
  RendererOptions whole_options = options;
  whole_options.supersample_markers_only = false;
  Renderer around_markers(world, options), whole(world, whole_options);
  const camera::CameraModel camera = camera::ThesisCamera();
  const CameraMountModel mount =
      LoadRobotModel(std::filesystem::path(OTSLAM_SOURCE_DIR) / "robots/k0073.yaml").camera;
  const CameraWarp warp = MakeCameraWarp(camera);
  int views_with_regions = 0;
  for (const geometry::Pose2& base :
       {geometry::Pose2{0.3, 0.3, 0.0}, {1.0, 0.6, 1.5}, {1.7, 0.9, 3.0}, {0.5, 0.9, -0.7}}) {
    const Eigen::Isometry3d T = CameraPoseInWorld(base, 0.0, mount);
    std::mt19937_64 a(1), b(1);
    const cv::Mat fast = around_markers.RenderCamera(T, camera, a);
    const cv::Mat slow = whole.RenderCamera(T, camera, b);
    const std::vector<cv::Rect> regions =
        MarkerRegions(T, camera, warp.pinhole, world.markers, kSupersampledRegionOptions);
    cv::Mat inside(camera.height, camera.width, CV_8U, cv::Scalar(0));
    for (const cv::Rect& r : regions) {
      EXPECT_EQ(cv::norm(fast(r), slow(r), cv::NORM_INF), 0.0) << r;
      inside(r).setTo(255);
    }
    views_with_regions += !regions.empty();
    cv::Mat difference;
    cv::absdiff(fast, slow, difference);
    // 0.21 to 0.45 grey levels on these views (0.19 to 0.42 with the quiet zones at 2x2)
    EXPECT_LT(cv::mean(difference, ~inside)[0], 0.6) << "grey levels, outside the regions";
  }
  EXPECT_GE(views_with_regions, 3);
}

}  // namespace
}  // namespace otslam::sim
