#include "sim/renderer.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <climits>
#include <cmath>
#include <numbers>
#include <opencv2/imgproc.hpp>

#include "core/markers/detector.h"
#include "core/markers/marker_model.h"
#include "sim/camera_mount.h"
#include "sim/camera_warp.h"
#include "sim/sensor_effects.h"
#include "sim/world_loader.h"

namespace otslam::sim {
namespace {

const std::filesystem::path kArena =
    std::filesystem::path(OTSLAM_SOURCE_DIR) / "worlds/thesis-arena.yaml";

// The K0073's camera as robots/k0073.yaml mounts it.
CameraMountModel Mount() {
  return LoadRobotModel(std::filesystem::path(OTSLAM_SOURCE_DIR) / "robots/k0073.yaml").camera;
}

// Coarser baked textures than the default: the same geometry, a quarter of the set-up time.
RendererOptions TestOptions() {
  RendererOptions options = DefaultRendererOptions();
  options.texel_m = 0.004;
  return options;
}

// The marker tests at 2x2 supersampling around the markers (the default) and at one sample per
// pixel, where the markers' pixels are their coverage through the lens (GlScene::CoverMarkers).
class RendererTest : public ::testing::TestWithParam<int> {
 protected:
  static void SetUpTestSuite() { world_ = new World(LoadWorld(kArena)); }
  static void TearDownTestSuite() {
    for (Renderer*& renderer : renderers_) {
      delete renderer;
      renderer = nullptr;
    }
    delete world_;
  }
  // The renderer of this test's supersampling, made at its first test.
  static Renderer& TheRenderer() {
    Renderer*& renderer = renderers_[GetParam()];
    if (!renderer) {
      RendererOptions options = TestOptions();
      options.supersampling = GetParam();
      options.noise_sigma = 0.0;  // edges measured without noise; noise has its own test
      renderer = new Renderer(*world_, options);
    }
    return *renderer;
  }
  static const PlacedMarker& Marker(const std::string& name) {
    for (const auto& m : world_->markers) {
      if (m.name == name) return m;
    }
    ADD_FAILURE() << "no marker " << name;
    return world_->markers.front();
  }
  static World* world_;
  static Renderer* renderers_[3];  // by supersampling, 1 and 2
};

World* RendererTest::world_ = nullptr;
Renderer* RendererTest::renderers_[3] = {};

struct EdgeFit {
  double mean_px = 0.0;  // signed mean of measured minus predicted edge position
  double max_abs_px = 0.0;
  int samples = 0;
};

// Measures where the black square's four edges lie in `image`, scanning across each edge at
// every pixel row (or column) along its middle 60 %, and compares with the edge predicted by
// projecting the square's sides with CameraModel::Project (distortion included). The measured
// edge is where the intensity crosses halfway between the square's black and the quiet zone's
// white, interpolated between pixels. The square must lie well inside the image.
EdgeFit FitSquareEdges(const cv::Mat& image, const camera::CameraModel& camera,
                       const Eigen::Isometry3d& T_camera_marker, double side_m) {
  const double h = side_m / 2;
  const Eigen::Vector3d corners[4] = {{-h, -h, 0}, {h, -h, 0}, {h, h, 0}, {-h, h, 0}};
  const Eigen::Vector2d centre = camera.Project(T_camera_marker.translation());
  EdgeFit fit;
  double sum = 0.0;
  for (int k = 0; k < 4; ++k) {
    std::vector<Eigen::Vector2d> curve;
    for (int i = 0; i <= 400; ++i) {
      const double t = 0.2 + 0.6 * i / 400.0;
      curve.push_back(
          camera.Project(T_camera_marker * (corners[k] + t * (corners[(k + 1) % 4] - corners[k]))));
    }
    const Eigen::Vector2d span = curve.back() - curve.front();
    const int across = std::abs(span.x()) > std::abs(span.y()) ? 1 : 0;  // coordinate to scan
    const int along = 1 - across;
    for (size_t i = 0; i + 1 < curve.size(); ++i) {
      const double a = curve[i][along], b = curve[i + 1][along];
      const double line = std::ceil(std::min(a, b));
      if (line > std::max(a, b) || line == curve[i + 1][along]) continue;
      const double s = (line - a) / (b - a);
      const double predicted = curve[i][across] + s * (curve[i + 1][across] - curve[i][across]);
      // Profile across the edge; `inward` points toward the black square.
      const int inward = centre[across] > predicted ? 1 : -1;
      const int base = static_cast<int>(std::lround(predicted));
      const int limit = across == 0 ? image.cols : image.rows;
      if (base - 6 < 0 || base + 6 >= limit) continue;  // the window would leave the image
      auto at = [&](int offset) {
        const int c = static_cast<int>(std::lround(predicted)) + inward * offset;
        const int r = static_cast<int>(line);
        return across == 0 ? static_cast<double>(image.at<std::uint8_t>(r, c))
                           : static_cast<double>(image.at<std::uint8_t>(c, r));
      };
      // The black reference stays 3 px inside: marker 1's triangle tip is 18/255 of the side
      // from its top edge.
      const double mid = (at(-5) + at(3)) / 2;
      for (int o = -5; o < 3; ++o) {
        if (at(o) >= mid && at(o + 1) < mid) {
          const double crossing = o + (at(o) - mid) / (at(o) - at(o + 1));
          const double measured = std::lround(predicted) + inward * crossing;
          const double error = measured - predicted;
          sum += error;
          fit.max_abs_px = std::max(fit.max_abs_px, std::abs(error));
          ++fit.samples;
          break;
        }
      }
    }
  }
  fit.mean_px = fit.samples ? sum / fit.samples : NAN;
  return fit;
}

TEST_P(RendererTest, MarkerEdgesLandWhereTheCameraModelProjectsThem) {
  const camera::CameraModel camera = camera::ThesisCamera();
  const CameraMountModel mount = Mount();
  struct View {
    const char* marker;
    geometry::Pose2 base;
    double pan;
  };
  // P0 on the south wall, off to the right and high in the image where the lens distorts; the
  // box marker O2 seen obliquely.
  const View views[] = {{"P0", {0.45, 0.5, -std::numbers::pi / 2}, -0.1},
                        {"O2", {0.75, 0.35, 0.85}, 0.0},
                        {"P3", {1.45, 0.3, 0.0}, 0.0}};
  std::mt19937_64 rng(1);
  for (const View& view : views) {
    const Eigen::Isometry3d T_world_camera = CameraPoseInWorld(view.base, view.pan, mount, 0.1);
    const cv::Mat image = TheRenderer().RenderCamera(T_world_camera, camera, rng);
    ASSERT_EQ(image.type(), CV_8UC1);
    ASSERT_EQ(image.size(), cv::Size(640, 480));
    const PlacedMarker& marker = Marker(view.marker);
    const EdgeFit fit = FitSquareEdges(
        image, camera, T_world_camera.inverse() * marker.T_world_marker, marker.side_m);
    EXPECT_GT(fit.samples, 100) << view.marker;
    EXPECT_LT(std::abs(fit.mean_px), 0.1) << view.marker;
    EXPECT_LT(fit.max_abs_px, 0.3) << view.marker;
  }
}

// The facing of a marker seen from 1 m rests on a tenth of a pixel: turning a 10 cm marker by 1
// degree about its vertical axis changes the height of its left and right edges by 0.03 px. A
// frontal marker off to one side of the image, where the camera sees it as a slight keystone,
// read 2.7 to 3.2 degrees turned (opposite ways on the two sides) when the renderer resampled the
// lens distortion after averaging its supersamples and the detector placed each edge at the
// mid-grey crossing of interpolated samples: both lean edges toward pixel centres.
TEST_P(RendererTest, DetectedFacingOfAFrontalMarkerOffCentreIsTrue) {
  const camera::CameraModel camera = camera::ThesisCamera();
  const PlacedMarker& p6 = Marker("P6");
  const Eigen::Vector3d outward = -p6.T_world_marker.linear().col(2);
  std::mt19937_64 rng(1);
  for (const double turn_deg : {-15.0, 0.0, 15.0}) {
    Eigen::Isometry3d T_world_camera = Eigen::Isometry3d::Identity();
    const Eigen::Vector3d forward =
        Eigen::AngleAxisd(turn_deg * std::numbers::pi / 180, Eigen::Vector3d::UnitZ()) * -outward;
    T_world_camera.linear().col(2) = forward;
    T_world_camera.linear().col(1) = -Eigen::Vector3d::UnitZ();  // image down is world down
    T_world_camera.linear().col(0) = -Eigen::Vector3d::UnitZ().cross(forward);
    T_world_camera.translation() = p6.T_world_marker.translation() + 1.0 * outward;
    const cv::Mat image = TheRenderer().RenderCamera(T_world_camera, camera, rng);
    const auto detections =
        markers::DetectMarkers(image, camera, markers::DefaultDetectorOptions());
    const Eigen::Isometry3d truth = T_world_camera.inverse() * p6.T_world_marker;
    const Eigen::Vector2d centre = camera.Project(truth.translation());
    const auto seen = std::find_if(detections.begin(), detections.end(), [&](const auto& d) {
      return (d.centroid - centre).norm() < 10.0;
    });
    ASSERT_NE(seen, detections.end()) << "turned " << turn_deg;
    const markers::MarkerDetection& d = *seen;
    const auto points = markers::MarkerFramePoints(d.id, p6.side_m);
    for (int i = 0; i < markers::kPointsPerMarker; ++i) {
      EXPECT_LT((d.points[i] - camera.Project(truth * points[i])).norm(), 0.05)
          << "point " << i << ", turned " << turn_deg;
    }
    // The marker's normal in the camera's horizontal plane, estimated against true.
    auto facing = [](const Eigen::Isometry3d& T) {
      return std::atan2(T.linear()(0, 2), T.linear()(2, 2));
    };
    EXPECT_LT(std::abs(facing(d.T_camera_marker) - facing(truth)) * 180 / std::numbers::pi, 0.3)
        << "turned " << turn_deg;
  }
}

TEST_P(RendererTest, MarkersReadBlackOnWhite) {
  const camera::CameraModel camera = camera::ThesisCamera();
  const Eigen::Isometry3d T_world_camera = CameraPoseInWorld({1.45, 0.3, 0.0}, 0.0, Mount());
  std::mt19937_64 rng(1);
  const cv::Mat image = TheRenderer().RenderCamera(T_world_camera, camera, rng);
  const PlacedMarker& p3 = Marker("P3");
  auto grey_at = [&](const Eigen::Vector3d& p_marker) {
    const Eigen::Vector2d px =
        camera.Project(T_world_camera.inverse() * p3.T_world_marker * p_marker);
    return static_cast<int>(image.at<std::uint8_t>(static_cast<int>(std::lround(px.y())),
                                                   static_cast<int>(std::lround(px.x()))));
  };
  const double h = p3.side_m / 2;
  EXPECT_LT(grey_at({-0.6 * h, 0.6 * h, 0}), 40);                                    // black square
  EXPECT_GT(grey_at({0, -h - p3.quiet_zone_m / 2, 0}), 150);                         // quiet zone
  EXPECT_GT(grey_at({0, -h - p3.quiet_zone_m / 2, 0}), grey_at({0, -h - 0.06, 0}));  // vs wood
}

TEST_P(RendererTest, BodyMarkerSeenFromAbove) {
  // The characterisation set-up: a camera 1 m above the floor looking straight down, the robot
  // below it with marker 1 on its back.
  const camera::CameraModel camera = camera::ThesisCamera();
  Eigen::Isometry3d T_world_camera = Eigen::Isometry3d::Identity();
  T_world_camera.linear() = Eigen::Vector3d(1, -1, -1).asDiagonal();
  T_world_camera.translation() = Eigen::Vector3d(1.0, 0.6, 1.0);
  RenderBody robot;
  robot.size_m = Eigen::Vector3d(0.22, 0.16, 0.1);
  robot.T_world_body = geometry::Pose2{1.1, 0.55, 0.4}.ToIsometry3();
  PlacedMarker back;
  back.id = 1;
  back.T_world_marker.linear() = Eigen::Vector3d(1, -1, -1).asDiagonal();  // z down, into it
  back.T_world_marker.translation() = Eigen::Vector3d(0, 0, robot.size_m.z());
  robot.markers.push_back(back);
  std::mt19937_64 rng(1);
  const cv::Mat image = TheRenderer().RenderCamera(T_world_camera, camera, rng,
                                                   std::span<const RenderBody>(&robot, 1));
  const EdgeFit fit = FitSquareEdges(
      image, camera, T_world_camera.inverse() * robot.T_world_body * back.T_world_marker,
      back.side_m);
  EXPECT_GT(fit.samples, 100);
  EXPECT_LT(std::abs(fit.mean_px), 0.1);
  EXPECT_LT(fit.max_abs_px, 0.3);
}

INSTANTIATE_TEST_SUITE_P(Supersampling, RendererTest, ::testing::Values(2, 1),
                         [](const ::testing::TestParamInfo<int>& param) {
                           return param.param == 1 ? std::string("OneSample")
                                                   : std::to_string(param.param) + "x" +
                                                         std::to_string(param.param);
                         });

std::uint64_t Fnv1a(const cv::Mat& image) {
  std::uint64_t hash = 14695981039346656037ull;
  for (int r = 0; r < image.rows; ++r) {
    const std::uint8_t* row = image.ptr<std::uint8_t>(r);
    for (size_t i = 0; i < image.cols * image.elemSize(); ++i) {
      hash = (hash ^ row[i]) * 1099511628211ull;
    }
  }
  return hash;
}

TEST(Renderer, SameSeedSamePixelsOtherSeedOtherNoise) {
  const World world = LoadWorld(kArena);
  Renderer renderer(world, TestOptions());
  const camera::CameraModel camera = camera::ThesisCamera();
  const Eigen::Isometry3d T = CameraPoseInWorld({0.3, 0.3, 0.0}, 0.2, Mount());
  std::mt19937_64 a(7), b(7), c(8);
  const cv::Mat first = renderer.RenderCamera(T, camera, a);
  const cv::Mat again = renderer.RenderCamera(T, camera, b);
  const cv::Mat other = renderer.RenderCamera(T, camera, c);
  EXPECT_EQ(Fnv1a(first), Fnv1a(again));
  EXPECT_NE(Fnv1a(first), Fnv1a(other));
  // The noise has the requested size: the two seeds differ by noise only.
  cv::Mat difference;
  cv::subtract(first, other, difference, cv::noArray(), CV_32F);
  cv::Scalar mean, sigma;
  cv::meanStdDev(difference, mean, sigma);
  EXPECT_NEAR(sigma[0], std::sqrt(2.0) * TestOptions().noise_sigma, 0.3);
  // A second renderer of the same world gives the same pixels, although it bakes the surfaces'
  // textures in another order (each the first time it is in view): here after looking the other
  // way first.
  Renderer twin(world, TestOptions());
  std::mt19937_64 d(7), e(9);
  twin.RenderCamera(CameraPoseInWorld({1.7, 0.9, 3.0}, 0.0, Mount()), camera, e);
  EXPECT_EQ(Fnv1a(twin.RenderCamera(T, camera, d)), Fnv1a(first));
}

// Each renderer draws in its own OpenGL context, whichever renderer was made or used last in the
// thread (the earlier one used to draw the later one's world).
TEST(Renderer, RenderersOfTwoWorldsTakeTurnsInOneThread) {
  const World arena = LoadWorld(kArena);
  const World room = LoadWorld(std::filesystem::path(OTSLAM_SOURCE_DIR) / "worlds/l-room.yaml");
  const camera::CameraModel camera = camera::ThesisCamera();
  const Eigen::Isometry3d T = CameraPoseInWorld({0.5, 0.5, 0.3}, 0.0, Mount());
  Renderer first(arena, TestOptions());
  std::mt19937_64 a(7), b(7), c(7), d(7);
  const cv::Mat arena_photo = first.RenderCamera(T, camera, a);
  Renderer second(room, TestOptions());
  const cv::Mat room_photo = second.RenderCamera(T, camera, b);
  EXPECT_NE(Fnv1a(room_photo), Fnv1a(arena_photo));
  EXPECT_EQ(Fnv1a(first.RenderCamera(T, camera, c)), Fnv1a(arena_photo));
  EXPECT_EQ(Fnv1a(second.RenderCamera(T, camera, d)), Fnv1a(room_photo));
}

TEST(Renderer, MultisampledEdgesLandWhereTheCameraModelProjectsThem) {
  RendererOptions options = TestOptions();
  options.noise_sigma = 0.0;
  options.multisamples = 4;
  const World world = LoadWorld(kArena);
  Renderer renderer(world, options);
  const camera::CameraModel camera = camera::ThesisCamera();
  const Eigen::Isometry3d T = CameraPoseInWorld({1.45, 0.3, 0.0}, 0.0, Mount(), 0.1);
  std::mt19937_64 rng(1);
  const cv::Mat image = renderer.RenderCamera(T, camera, rng);
  const PlacedMarker& p3 = *std::find_if(world.markers.begin(), world.markers.end(),
                                         [](const PlacedMarker& m) { return m.name == "P3"; });
  const EdgeFit fit = FitSquareEdges(image, camera, T.inverse() * p3.T_world_marker, p3.side_m);
  EXPECT_GT(fit.samples, 100);
  EXPECT_LT(std::abs(fit.mean_px), 0.1);
  EXPECT_LT(fit.max_abs_px, 0.3);
}

TEST(Renderer, ColourOutputAndOtherCameraSizes) {
  RendererOptions options = TestOptions();
  options.colour = true;
  options.supersampling = 1;
  Renderer renderer(LoadWorld(kArena), options);
  std::mt19937_64 rng(1);
  const Eigen::Isometry3d T = CameraPoseInWorld({0.3, 0.3, 0.0}, 0.0, Mount());
  const cv::Mat photo = renderer.RenderCamera(T, camera::ThesisCamera().ScaledTo(320, 240), rng);
  EXPECT_EQ(photo.type(), CV_8UC3);
  EXPECT_EQ(photo.size(), cv::Size(320, 240));
  // Wooden walls and cardboard are warmer than grey: red above blue on average.
  const cv::Scalar mean = cv::mean(photo);
  EXPECT_GT(mean[2], mean[0] + 5);
}

TEST(Renderer, TopDownShowsMarkersWhereTheyAre) {
  const World world = LoadWorld(kArena);
  const cv::Mat map = Renderer(world, TestOptions()).RenderTopDown(200.0);
  ASSERT_EQ(map.type(), CV_8UC3);
  // 2.0 m x 1.2 m plus a 0.25 m margin each side.
  EXPECT_EQ(map.size(), cv::Size(500, 340));
  // P0's bar on the south wall at (0.3, 0) is drawn in the wall-marker blue.
  const cv::Vec3b p0 = map.at<cv::Vec3b>(340 - 50, 50 + 60);
  EXPECT_GT(p0[0], 150);
  EXPECT_LT(p0[2], 60);
}

TEST(CameraWarp, InterpolatedMapsFollowTheExactInverseOfTheLens) {
  // A pinhole image whose value is its own column (row) coordinate: the warped image then reads,
  // at each output pixel, where the map sends it (to remap's 1/32 px).
  const camera::CameraModel camera = camera::ThesisCamera();
  const CameraWarp warp = MakeCameraWarp(camera);
  cv::Mat columns(warp.pinhole.height, warp.pinhole.width, CV_32F);
  cv::Mat rows(columns.size(), CV_32F);
  for (int v = 0; v < columns.rows; ++v) {
    for (int u = 0; u < columns.cols; ++u) {
      columns.at<float>(v, u) = static_cast<float>(u);
      rows.at<float>(v, u) = static_cast<float>(v);
    }
  }
  const cv::Mat x = warp.Apply(columns, cv::Scalar(-1)), y = warp.Apply(rows, cv::Scalar(-1));
  double worst = 0.0;
  int compared = 0;
  for (int v = 0; v < camera.height; v += 7) {
    for (int u = 0; u < camera.width; u += 7) {
      const Eigen::Vector2d ray = camera.Undistort({u, v});
      if ((camera.Project({ray.x(), ray.y(), 1.0}) - Eigen::Vector2d(u, v)).norm() > 0.02) {
        continue;  // the lens folds over here (the bottom-right corner): no ray
      }
      const Eigen::Vector2d exact(camera.fx * ray.x() + warp.pinhole.cx,
                                  camera.fy * ray.y() + warp.pinhole.cy);
      const double e = (Eigen::Vector2d(x.at<float>(v, u), y.at<float>(v, u)) - exact).norm();
      worst = std::max(worst, e);
      ++compared;
    }
  }
  EXPECT_GT(compared, 6000);
  EXPECT_LT(worst, 0.05);  // px: remap's fixed point (1/32 px) and the grid's interpolation
}

TEST(CameraWarp, GreyResamplingGivesRemapsPixels) {
  // Apply and ApplyRegion resample grey images by their own loop: the same bits as cv::remap, at
  // one sample and at 2x2, over noise (every weight and every pixel value) and a region of odd
  // width (the loop's scalar tail).
  const camera::CameraModel camera = camera::ThesisCamera();
  const int supersamplings[] = {1, 2};
  for (const CameraWarp& warp : MakeCameraWarps(camera, supersamplings)) {
    cv::Mat view(warp.pinhole.height, warp.pinhole.width, CV_8UC1);
    cv::randu(view, 0, 256);
    ASSERT_TRUE(warp.FastPath(view));
    cv::Mat expected;
    cv::remap(view, expected, warp.map1, warp.map2, cv::INTER_LINEAR, cv::BORDER_CONSTANT,
              cv::Scalar(90));
    EXPECT_EQ(cv::countNonZero(warp.Apply(view, cv::Scalar(90)) != expected), 0)
        << "supersampling " << warp.supersampling;
    const cv::Rect region(101, 37, 77, 45);
    cv::Mat out;
    warp.ApplyRegion(view, region, cv::Scalar(90), out);
    EXPECT_EQ(cv::countNonZero(out != expected(region)), 0)
        << "supersampling " << warp.supersampling;
  }
}

TEST(CameraWarp, PinholeRectForHoldsEveryReadOfTheRegion) {
  // The smallest rectangle of the pinhole image holding each output pixel's read (map1's pixel
  // and the next right and down), clipped to the image: regions of every width modulo four (the
  // vectorised loop's tail), within one of map1's blocks of bounds or across several, aligned
  // to them or not, at the edges and at the folded bottom-right corner.
  const camera::CameraModel camera = camera::ThesisCamera();
  const int supersamplings[] = {1, 2};
  for (const CameraWarp& warp : MakeCameraWarps(camera, supersamplings)) {
    const int w = warp.map1.cols, h = warp.map1.rows;
    for (const cv::Rect& region :
         {cv::Rect(101, 37, 77, 45), cv::Rect(0, 0, 1, 1), cv::Rect(5, 9, 2, 30),
          cv::Rect(w - 3, h - 40, 3, 40), cv::Rect(0, 0, w, h), cv::Rect(w - 64, h - 64, 64, 64),
          cv::Rect(16, 20, 32, 8), cv::Rect(15, 20, 18, 8), cv::Rect(17, 20, 47, 8)}) {
      int x_lo = INT_MAX, x_hi = INT_MIN, y_lo = INT_MAX, y_hi = INT_MIN;
      for (int v = region.y; v < region.br().y; ++v) {
        for (int u = region.x; u < region.br().x; ++u) {
          const cv::Vec2s at = warp.map1.at<cv::Vec2s>(v, u);
          x_lo = std::min<int>(x_lo, at[0]);
          x_hi = std::max<int>(x_hi, at[0] + 1);
          y_lo = std::min<int>(y_lo, at[1]);
          y_hi = std::max<int>(y_hi, at[1] + 1);
        }
      }
      const cv::Rect expected = cv::Rect(x_lo, y_lo, x_hi - x_lo + 1, y_hi - y_lo + 1) &
                                cv::Rect(0, 0, warp.pinhole.width, warp.pinhole.height);
      EXPECT_EQ(warp.PinholeRectFor(region), expected)
          << "supersampling " << warp.supersampling << ", region " << region;
    }
    EXPECT_TRUE(warp.PinholeRectFor(cv::Rect(10, 10, 0, 5)).empty());
  }
}

TEST(SensorEffects, VignettingDarkensTheCornersAloneAndKeepsTheRest) {
  // No blur or noise: the centre keeps its value, the corners lose the vignetting's share, each
  // sample rounded to the nearest; an odd width runs the last samples one at a time.
  RendererOptions options = DefaultRendererOptions();
  options.blur_sigma_px = 0.0;
  options.noise_sigma = 0.0;
  options.vignetting = 0.25;
  const SensorEffects effects(options, 41, 31);
  cv::Mat image(31, 41, CV_8UC1, cv::Scalar(200));
  std::mt19937_64 rng(1);
  effects.Apply(image, rng);
  EXPECT_EQ(image.at<std::uint8_t>(15, 20), 200);
  EXPECT_EQ(image.at<std::uint8_t>(0, 0), 150);
  EXPECT_EQ(image.at<std::uint8_t>(30, 40), 150);
  EXPECT_EQ(image.at<std::uint8_t>(15, 40), 200 - cvRound(50.0 * 400 / (400 + 225)));
  options.vignetting = 0.0;
  cv::Mat ramp(31, 41, CV_8UC1);
  for (int i = 0; i < static_cast<int>(ramp.total()); ++i)
    ramp.data[i] = static_cast<std::uint8_t>(i);
  cv::Mat kept = ramp.clone();
  SensorEffects(options, 41, 31).Apply(kept, rng);
  EXPECT_EQ(cv::countNonZero(kept != ramp), 0);
}

TEST(RendererOptions, RejectsNonsense) {
  EXPECT_TRUE(DefaultRendererOptions().IsValid(nullptr));
  std::string why;
  RendererOptions options = DefaultRendererOptions();
  options.supersampling = 0;
  EXPECT_FALSE(options.IsValid(&why));
  EXPECT_EQ(why, "supersampling must be 1 to 4");
  options = DefaultRendererOptions();
  options.multisamples = 2;
  EXPECT_FALSE(options.IsValid(&why));
  EXPECT_EQ(why, "multisamples must be 1 or 4");
  options = DefaultRendererOptions();
  options.vignetting = 1.5;
  EXPECT_FALSE(options.IsValid(&why));
  options = DefaultRendererOptions();
  options.noise_sigma = NAN;
  EXPECT_FALSE(options.IsValid(&why));
  EXPECT_EQ(why, "options must be finite numbers");
}

}  // namespace
}  // namespace otslam::sim
