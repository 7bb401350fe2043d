// CPU time per rendered photo: the robot camera's 640x480 view of the thesis arena with the
// thesis lens's distortion, blur, vignetting and noise (the defaults), from poses all around the
// arena, per renderer configuration; the post-processing stages alone; and the one-off set-up
// (OSMesa context, the first photo's texture baking, shader compilation and
// distortion maps). Process CPU time, so llvmpipe's threads would be counted if it had any (the
// renderer runs it in the calling thread unless LP_NUM_THREADS says otherwise); on one core:
//     taskset -c 0 build/release/bench/render_bench
// With --accuracy instead: how well the detector reads the markers of the photos (ID, points and
// facing against the truth), so that a cheaper photo can be shown to read as well; at the
// default supersampling or the one given, with the edges by pixel sums if asked, the sensor noise
// drawn from seed 1 or the one given:
//     build/release/bench/render_bench --accuracy [supersampling] [--pixel-sums] [--seed N]
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numbers>
#include <string_view>
#include <vector>

#include "core/markers/detector.h"
#include "sim/camera_mount.h"
#include "sim/camera_warp.h"
#include "sim/procedural_texture.h"
#include "sim/renderer.h"
#include "sim/sensor_effects.h"
#include "sim/world_loader.h"

namespace otslam::sim {
namespace {

const World& Arena() {
  static const World world =
      LoadWorld(std::filesystem::path(OTSLAM_SOURCE_DIR) / "worlds/thesis-arena.yaml");
  return world;
}

// The k-th of `n` robot camera poses around an ellipse inside the walls, looking ahead and a
// little outward.
Eigen::Isometry3d Pose(int k, int n) {
  CameraMountModel mount;
  mount.height_m = 0.13;
  mount.forward_m = 0.06;
  const double a = 2.0 * std::numbers::pi * (k % n) / n;
  const geometry::Pose2 base{1.0 + 0.7 * std::cos(a), 0.6 + 0.35 * std::sin(a),
                             a + std::numbers::pi / 2 - 0.3};
  return CameraPoseInWorld(base, 0.0, mount);
}

enum Config { kDefault, kOneSample, kOneSampleMultisample4, kColour, kWholePhotoSupersampled };

RendererOptions Options(int config) {
  RendererOptions options = DefaultRendererOptions();
  if (config == kOneSample || config == kOneSampleMultisample4) options.supersampling = 1;
  if (config == kOneSampleMultisample4) options.multisamples = 4;
  if (config == kColour) options.colour = true;
  if (config == kWholePhotoSupersampled) options.supersample_markers_only = false;
  return options;
}

void BM_Photo(benchmark::State& state) {
  Renderer renderer(Arena(), Options(static_cast<int>(state.range(0))));
  const camera::CameraModel camera = camera::ThesisCamera();
  std::mt19937_64 rng(1);
  constexpr int kPoses = 60;
  // Once around first: every surface baked, every shader compiled, the maps made.
  for (int k = 0; k < kPoses; ++k) renderer.RenderCamera(Pose(k, kPoses), camera, rng);
  int k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(renderer.RenderCamera(Pose(k++, kPoses), camera, rng).data);
  }
}
BENCHMARK(BM_Photo)
    // 0 default (grey, 2x2 supersampling around the markers), 1 one sample per pixel (the
    // markers' edges by their coverage, GlScene::CoverMarkers), 2 one
    // sample and MSAA 4, 3 colour (2x2 around the markers), 4 2x2 over the whole photo
    ->ArgName("config")
    ->DenseRange(kDefault, kWholePhotoSupersampled)
    ->MeasureProcessCPUTime()
    ->Unit(benchmark::kMillisecond);

void BM_DistortionRemap(benchmark::State& state) {
  const CameraWarp warp = MakeCameraWarp(camera::ThesisCamera());
  const cv::Mat pinhole(warp.pinhole.height, warp.pinhole.width, CV_8UC1, cv::Scalar(128));
  for (auto _ : state) benchmark::DoNotOptimize(warp.Apply(pinhole, cv::Scalar(90)).data);
}
BENCHMARK(BM_DistortionRemap)->Unit(benchmark::kMillisecond);

void BM_SensorEffects(benchmark::State& state) {
  const SensorEffects effects(DefaultRendererOptions(), 640, 480);
  const cv::Mat photo(480, 640, CV_8UC1, cv::Scalar(128));
  std::mt19937_64 rng(1);
  cv::Mat image;
  for (auto _ : state) {
    photo.copyTo(image);
    effects.Apply(image, rng);
    benchmark::DoNotOptimize(image.data);
  }
}
BENCHMARK(BM_SensorEffects)->Unit(benchmark::kMillisecond);

// The procedural textures alone, as baking reads them: 2 mm texels, row by row, over a metre by
// 30 cm of the thesis arena's floor (tiles), walls (wood) or boxes (cardboard).
void BM_Albedo(benchmark::State& state) {
  const Textures& looks = Arena().textures;
  const SurfaceTexture* textures[] = {&looks.floor, &looks.walls, &looks.boxes};
  const SurfaceTexture& texture = *textures[state.range(0)];
  double sum = 0.0;
  std::vector<double> a(500);
  for (int i = 0; i < 500; ++i) a[i] = (i + 0.5) * 0.002;
  std::vector<Eigen::Vector3d> row(a.size());
  for (auto _ : state) {
    const AlbedoGrid grid(texture, looks.seed, a);
    for (int j = 0; j < 150; ++j) {
      grid.Row((j + 0.5) * 0.002, row);
      for (const Eigen::Vector3d& albedo : row) sum += albedo.x();
    }
  }
  benchmark::DoNotOptimize(sum);
  state.SetItemsProcessed(state.iterations() * 500 * 150);
}
// 0 floor, 1 walls, 2 boxes
BENCHMARK(BM_Albedo)->ArgName("surface")->DenseRange(0, 2)->Unit(benchmark::kMillisecond);

// A fresh renderer and its first photo; the first iteration also pays for what the process
// keeps (the marker bitmaps, llvmpipe's start).
void BM_SetUpAndFirstPhoto(benchmark::State& state) {
  const camera::CameraModel camera = camera::ThesisCamera();
  for (auto _ : state) {
    Renderer renderer(Arena(), DefaultRendererOptions());
    std::mt19937_64 rng(1);
    benchmark::DoNotOptimize(renderer.RenderCamera(Pose(0, 1), camera, rng).data);
  }
}
BENCHMARK(BM_SetUpAndFirstPhoto)
    ->Iterations(5)
    ->MeasureProcessCPUTime()
    ->Unit(benchmark::kMillisecond);

// Whether the sight line from `eye` to a marker's centre `target` crosses a box (seen from
// above; the last centimetre is left out, where the line meets a box's marker).
bool HiddenByABox(const World& world, const Eigen::Vector3d& eye, const Eigen::Vector3d& target) {
  const Eigen::Vector2d a = eye.head<2>();
  const Eigen::Vector2d b = target.head<2>() - 0.01 * (target - eye).head<2>().normalized();
  auto cross = [](const Eigen::Vector2d& u, const Eigen::Vector2d& v) {
    return u.x() * v.y() - u.y() * v.x();
  };
  for (const Box& box : world.boxes) {
    const auto c = box.Footprint();
    for (int k = 0; k < 4; ++k) {
      const Eigen::Vector2d p = c[k], q = c[(k + 1) % 4];
      if (cross(b - a, p - a) * cross(b - a, q - a) < 0 &&
          cross(q - p, a - p) * cross(q - p, b - p) < 0) {
        return true;
      }
    }
  }
  return false;
}

double Quantile(std::vector<double> values, double q) {
  if (values.empty()) return NAN;
  const auto k = static_cast<size_t>(q * static_cast<double>(values.size() - 1));
  std::nth_element(values.begin(), values.begin() + static_cast<long>(k), values.end());
  return values[k];
}

// Photos from a grid of robot poses over the arena (every 20 cm, eight headings, the default
// options and noise, at `supersampling`), each detected; every marker whose square lies wholly in
// the photo, faces the camera within 70 degrees and spans at least 20 px is expected. Prints the
// detection count, wrong IDs, detections of no marker, the six points' error against their true
// projections and the error of the marker's facing (the angle between the detected and the true
// normals): over all, RMS for the near-frontal distant views (within 10 degrees of frontal,
// beyond 1.4 m, where a degree of facing is three hundredths of a pixel of side length and the
// noise sets the tail) and the rest, and the worst five views. `seed` draws the sensor noise.
int Accuracy(int supersampling, bool pixel_sums, unsigned seed) {
  const World& world = Arena();
  RendererOptions options = DefaultRendererOptions();
  options.supersampling = supersampling;
  Renderer renderer(world, options);
  const camera::CameraModel camera = camera::ThesisCamera();
  CameraMountModel mount;
  mount.height_m = 0.13;
  mount.forward_m = 0.06;
  std::mt19937_64 rng(seed);
  int photos = 0, expected = 0, found = 0, wrong_id = 0, strays = 0;
  std::vector<double> point_px, facing_deg;
  struct View {
    double facing_deg, range_m, off_frontal_deg, side_px, ambiguity;
    int photo, id;
  };
  std::vector<View> views;
  markers::DetectorOptions detector = markers::DefaultDetectorOptions();
  detector.edge_pixel_sums = pixel_sums;
  for (double x = 0.2; x < 2.0; x += 0.2) {
    for (double y = 0.2; y < 1.2; y += 0.2) {
      for (int heading = 0; heading < 8; ++heading) {
        const Eigen::Vector2d base(x, y);
        if (std::any_of(world.boxes.begin(), world.boxes.end(), [&](const Box& box) {
              return (Eigen::Vector2d(box.pose.x, box.pose.y) - base).cwiseAbs().maxCoeff() <
                     box.size_m.head<2>().maxCoeff() / 2 + 0.15;
            })) {
          break;  // the robot would stand in a box
        }
        const Eigen::Isometry3d T_world_camera =
            CameraPoseInWorld({x, y, heading * std::numbers::pi / 4}, 0.0, mount);
        const cv::Mat image = renderer.RenderCamera(T_world_camera, camera, rng);
        ++photos;
        auto detections = markers::DetectMarkers(image, camera, detector);
        for (const PlacedMarker& marker : world.markers) {
          const Eigen::Isometry3d truth = T_world_camera.inverse() * marker.T_world_marker;
          const Eigen::Vector3d normal = -truth.linear().col(2);  // out of the surface
          if (truth.translation().z() < 0.05 || normal.dot(-truth.translation().normalized()) <
                                                    std::cos(70 * std::numbers::pi / 180)) {
            continue;
          }
          const auto points = markers::MarkerFramePoints(marker.id, marker.side_m);
          const double h = marker.side_m / 2;
          const Eigen::Vector3d square[4] = {{-h, -h, 0}, {h, -h, 0}, {h, h, 0}, {-h, h, 0}};
          bool inside = true;
          double side_px = 1e9;
          for (int k = 0; k < 4; ++k) {
            const Eigen::Vector2d p = camera.Project(truth * square[k]);
            inside = inside && p.x() >= 2 && p.y() >= 2 && p.x() < 638 && p.y() < 478;
            side_px = std::min(side_px, (p - camera.Project(truth * square[(k + 1) % 4])).norm());
          }
          if (!inside || side_px < 20 ||
              HiddenByABox(world, T_world_camera.translation(),
                           marker.T_world_marker.translation())) {
            continue;
          }
          ++expected;
          const Eigen::Vector2d centre = camera.Project(truth.translation());
          const auto seen = std::find_if(detections.begin(), detections.end(), [&](const auto& d) {
            return (d.centroid - centre).norm() < 0.3 * side_px;
          });
          if (seen == detections.end()) continue;  // missed (or hidden by a box)
          ++found;
          if (seen->id != marker.id) {
            ++wrong_id;
          } else {
            for (int i = 0; i < markers::kPointsPerMarker; ++i) {
              point_px.push_back((seen->points[i] - camera.Project(truth * points[i])).norm());
            }
            const Eigen::Vector3d n = seen->T_camera_marker.linear().col(2);
            facing_deg.push_back(std::acos(std::clamp(n.dot(truth.linear().col(2)), -1.0, 1.0)) *
                                 180 / std::numbers::pi);
            views.push_back(
                {facing_deg.back(), truth.translation().norm(),
                 std::acos(normal.dot(-truth.translation().normalized())) * 180 / std::numbers::pi,
                 side_px, seen->ambiguity, photos - 1, marker.id});
          }
          detections.erase(seen);
        }
        // What is left: markers not expected (cut by the photo's edge, small, grazing) or none.
        for (const auto& d : detections) {
          strays += std::none_of(world.markers.begin(), world.markers.end(), [&](const auto& m) {
            const Eigen::Vector3d c = T_world_camera.inverse() * m.T_world_marker.translation();
            return c.z() > 0.05 && (camera.Project(c) - d.centroid).norm() < 30;
          });
        }
      }
    }
  }
  std::printf(
      "%d photos: %d of %d expected markers detected, %d wrong IDs, %d detections of no"
      " marker\n",
      photos, found, expected, wrong_id, strays);
  std::printf("point error px: median %.4f, p95 %.4f, max %.4f (%zu points)\n",
              Quantile(point_px, 0.5), Quantile(point_px, 0.95), Quantile(point_px, 1.0),
              point_px.size());
  std::printf("facing error deg: median %.3f, p95 %.3f, max %.3f\n", Quantile(facing_deg, 0.5),
              Quantile(facing_deg, 0.95), Quantile(facing_deg, 1.0));
  double sq[2] = {0, 0};
  int n[2] = {0, 0};
  for (const View& v : views) {
    const int far_frontal = v.off_frontal_deg < 10 && v.range_m > 1.4;
    sq[far_frontal] += v.facing_deg * v.facing_deg;
    ++n[far_frontal];
  }
  std::printf("facing RMS deg: %.3f near-frontal beyond 1.4 m (%d), %.3f the rest (%d)\n",
              std::sqrt(sq[1] / std::max(1, n[1])), n[1], std::sqrt(sq[0] / std::max(1, n[0])),
              n[0]);
  std::sort(views.begin(), views.end(),
            [](const View& a, const View& b) { return a.facing_deg > b.facing_deg; });
  for (size_t i = 0; i < views.size() && i < 5; ++i) {
    const View& v = views[i];
    std::printf(
        "  photo %d, marker %d: facing %.2f deg at %.2f m, %.1f deg off frontal, side %.1f px,"
        " ambiguity %.2f\n",
        v.photo, v.id, v.facing_deg, v.range_m, v.off_frontal_deg, v.side_px, v.ambiguity);
  }
  return 0;
}

}  // namespace
}  // namespace otslam::sim

int main(int argc, char** argv) {
  if (argc >= 2 && std::string_view(argv[1]) == "--accuracy") {
    int supersampling = otslam::sim::RendererOptions{}.supersampling;
    bool pixel_sums = false, bad = false;
    unsigned seed = 1;
    for (int i = 2; i < argc; ++i) {
      const std::string_view arg = argv[i];
      if (arg == "--pixel-sums") {
        pixel_sums = true;
      } else if (arg == "--seed" && i + 1 < argc) {
        seed = static_cast<unsigned>(std::atoi(argv[++i]));
      } else if (i == 2 && arg.size() == 1 && arg[0] >= '1' && arg[0] <= '4') {
        supersampling = arg[0] - '0';
      } else {
        bad = true;
      }
    }
    if (bad) {
      std::fprintf(
          stderr,
          "usage: render_bench --accuracy [supersampling 1..4] [--pixel-sums] [--seed N]\n");
      return 1;
    }
    return otslam::sim::Accuracy(supersampling, pixel_sums, seed);
  }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
