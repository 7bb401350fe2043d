// detector_bench: our order-type detector side by side with AprilTag 3 (tag36h11, quad_decimate
// 1 and 2) and OpenCV's ArUco (DICT_4X4_50) on one seeded set of 640x480 frames, six markers
// each, the same poses for every detector (only the printed bitmaps differ), one thread.
// Prints median and p90 milliseconds per frame, detection rate, corner RMS and our time as a
// ratio to each peer. Run by hand; the README quotes its output with this command:
//   build/release/bench/detector_bench [--frames 200] [--seed 1] [--repeat 3]
// With --quality it measures the quality bars on our detector instead, with the full
// counts (the ctest suite detector_quality_test runs the same sweeps on fewer photos); with
// --dump FOLDER it also writes each missed marker (and each with a point error above 0.3 px at
// noise 2) cut out of its photo, enlarged, and prints what it was. With --detections FILE it
// times nothing: it writes every detection of ours, all numbers as exact hex floats, on the
// benchmark's frames (drawn with each detector's bitmaps: the peers' frames exercise the reject
// paths) and on any PNG photos named after the options, so that a speed-up of the detector can
// be checked to change no output bit (diff the files written before and after it).
// --ours-only leaves the peers out (for profiling ours; the README's figures are of a full run);
// --pixel-sums times and scores ours with the edges by pixel sums (docs/detector.md).
#include <apriltag/apriltag.h>
#include <apriltag/tag36h11.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <functional>
#include <opencv2/aruco.hpp>
#include <opencv2/core/utility.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "core/io/atomic_file.h"
#include "core/markers/detector.h"
#include "tests/support/detection_scoring.h"
#include "tests/support/detector_quality.h"
#include "tests/support/marker_scene.h"

namespace {

using namespace otslam;
using Clock = std::chrono::steady_clock;

// This thread's CPU time, milliseconds: unlike wall time, not inflated by other processes
// sharing the core (the machine this runs on is shared).
double ThreadCpuMs() {
  timespec ts;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return ts.tv_sec * 1e3 + ts.tv_nsec * 1e-6;
}

// A detected quadrilateral from any detector: its ID and the square's four corners (OpenCV
// pixel-centre convention).
struct Quad {
  int id;
  std::array<Eigen::Vector2d, 4> corners;
};

struct Peer {
  std::string name;
  std::vector<std::shared_ptr<const test_support::MarkerArt>> art;  // by marker slot 0..5
  std::vector<int> ids;                                             // what each slot should read
  std::function<std::vector<Quad>(const cv::Mat&)> detect;
  std::vector<double> ms, cpu_ms;  // per frame: wall and this thread's CPU time, least of repeats
  int truth = 0, found = 0, wrong = 0, false_positives = 0;
  double corner_sq = 0.0;
  int corners = 0;
};

// A bitmap of `cells` x `cells` (white border cells included) scaled up, padded with white so
// that the quiet zone is a quarter of the black square's side like ours; `black_from` and
// `black_cells` say where the black square lies in cells.
std::shared_ptr<const test_support::MarkerArt> PadArt(const cv::Mat& cells_image, double black_from,
                                                      double black_cells) {
  const int scale = 400 / static_cast<int>(black_cells);
  cv::Mat big;
  cv::resize(cells_image, big, cv::Size(), scale, scale, cv::INTER_NEAREST);
  const double square = black_cells * scale;
  const int pad = std::max(0, static_cast<int>(0.25 * square - black_from * scale));
  cv::Mat padded;
  cv::copyMakeBorder(big, padded, pad, pad, pad, pad, cv::BORDER_CONSTANT, cv::Scalar(255));
  auto art = std::make_shared<test_support::MarkerArt>();
  art->bitmap = padded;
  art->square = cv::Rect2d(pad + black_from * scale, pad + black_from * scale, square, square);
  return art;
}

void Score(Peer& peer, const test_support::Scene& scene, const std::vector<Quad>& quads) {
  peer.truth += static_cast<int>(scene.markers.size());
  std::vector<bool> taken(scene.markers.size(), false);
  for (const Quad& q : quads) {
    const Eigen::Vector2d centre = (q.corners[0] + q.corners[1] + q.corners[2] + q.corners[3]) / 4;
    const int i = test_support::NearestTruth(scene.markers, centre);
    if (i < 0) {
      ++peer.false_positives;
      continue;
    }
    if (q.id != scene.markers[i].placed.id) {
      ++peer.wrong;
      continue;
    }
    if (taken[i]) continue;
    taken[i] = true;
    ++peer.found;
    // Corner order differs between systems: take the cyclic shift that fits.
    double best = 1e18;
    for (int shift = 0; shift < 4; ++shift) {
      for (int direction : {1, -1}) {
        double sq = 0.0;
        for (int k = 0; k < 4; ++k) {
          const int j = ((shift + direction * k) % 4 + 4) % 4;
          sq += (q.corners[j] - scene.markers[i].square_corners[k]).squaredNorm();
        }
        best = std::min(best, sq);
      }
    }
    peer.corner_sq += best;
    peer.corners += 4;
  }
}

std::vector<Quad> OurQuads(const std::vector<markers::MarkerDetection>& found) {
  std::vector<Quad> out;
  for (const auto& d : found)
    out.push_back({d.id, {d.points[0], d.points[1], d.points[4], d.points[5]}});
  return out;
}

// One line per detection, every number exact ("%a"), under a header line naming the photo.
void AppendDetections(const std::string& photo, const std::vector<markers::MarkerDetection>& found,
                      std::string* out) {
  char buffer[64];
  auto number = [&](double v) {
    std::snprintf(buffer, sizeof buffer, " %a", v);
    *out += buffer;
  };
  *out += photo + ": " + std::to_string(found.size()) + "\n";
  for (const auto& d : found) {
    *out += "  id " + std::to_string(d.id) + " index " + std::to_string(d.index_in_photo) + ":";
    for (const auto& p : d.points) number(p.x()), number(p.y());
    number(d.centroid.x()), number(d.centroid.y());
    for (const auto* pose : {&d.T_camera_marker, d.alternative ? &*d.alternative : nullptr}) {
      if (!pose) continue;
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 4; ++c) number(pose->matrix()(r, c));
    }
    number(d.rms_px), number(d.ambiguity);
    *out += "\n";
  }
}

}  // namespace

// Writes each case's marker, cut out of the photo with its quiet zone and enlarged 4x, to
// `folder`/NAME-K.png, and prints a line about it.
test_support::SweepObserver CaseWriter(const std::string& folder, const std::string& name) {
  if (folder.empty()) return nullptr;
  auto count = std::make_shared<int>(0);
  return [=](const test_support::SweepCase& c) {
    cv::Rect2d box(c.truth.centre_px.x(), c.truth.centre_px.y(), 0, 0);
    for (const auto& p : c.truth.square_corners) box |= cv::Rect2d(p.x(), p.y(), 1, 1);
    const double pad = 0.4 * c.truth.side_px;
    const cv::Rect roi = cv::Rect(cv::Point(box.x - pad, box.y - pad),
                                  cv::Point(box.br().x + pad, box.br().y + pad)) &
                         cv::Rect(0, 0, c.image.cols, c.image.rows);
    cv::Mat big;
    cv::resize(c.image(roi), big, cv::Size(), 4, 4, cv::INTER_NEAREST);
    const std::string file = folder + "/" + name + "-" + std::to_string((*count)++) + ".png";
    cv::imwrite(file, big);
    std::printf("  %s: id %d side %.1f px tilt %.1f deg at (%.0f, %.0f): ", file.c_str(),
                c.truth.placed.id, c.truth.side_px, c.truth.tilt_rad * 180 / M_PI,
                c.truth.centre_px.x(), c.truth.centre_px.y());
    if (!c.detected) std::printf("missed\n");
    if (c.detected) {
      std::printf("point errors px");
      for (double e : c.point_error_px) std::printf(" %.2f", e);
      std::printf("\n");
    }
  };
}

int Quality(const camera::CameraModel& camera, int frames, uint32_t seed, const std::string& dump) {
  const auto rate =
      test_support::DetectionSweep(camera, frames, -1.0, seed, CaseWriter(dump, "rate"), 1e9);
  std::printf(
      "detection: %d of %d markers >= 40 px (tilt <= 60 deg, noise 2-5) = %.4f; wrong IDs %d; "
      "false positives %d\n",
      rate.detected, rate.markers, static_cast<double>(rate.detected) / rate.markers,
      rate.wrong_ids, rate.false_positives);
  const auto sigma2 =
      test_support::DetectionSweep(camera, frames, 2.0, seed + 1, CaseWriter(dump, "sigma2"));
  std::printf("point error at noise sigma 2 (all six points, %zu): median %.3f px, p95 %.3f px\n",
              sigma2.point_errors_px.size(), test_support::Median(sigma2.point_errors_px),
              test_support::Percentile(sigma2.point_errors_px, 0.95));
  std::printf("false positives on 200 clutter photos: %d\n",
              test_support::ClutterFalsePositives(camera, 200, seed));
  for (double d : {0.5, 1.5}) {
    const auto e = test_support::PoseTranslationErrors(camera, d, frames, seed + 2);
    std::printf("pose translation error at %.1f m (%d markers): median %.1f mm, p90 %.1f mm\n", d,
                frames, 1000 * test_support::Median(e), 1000 * test_support::Percentile(e, 0.9));
  }
  return 0;
}

int main(int argc, char** argv) {
  int frames = 200;
  int repeat = 3;
  uint32_t seed = 1;
  bool quality = false, ours_only = false;
  markers::DetectorOptions ours_options = markers::DefaultDetectorOptions();
  std::string dump, detections_file;
  std::vector<std::string> photos;
  for (int i = 1; i < argc; ++i) {
    const bool has_value = i + 1 < argc;
    if (!std::strcmp(argv[i], "--quality")) {
      quality = true;
    } else if (has_value && !std::strcmp(argv[i], "--frames")) {
      frames = std::atoi(argv[++i]);
    } else if (has_value && !std::strcmp(argv[i], "--dump")) {
      dump = argv[++i];
    } else if (has_value && !std::strcmp(argv[i], "--detections")) {
      detections_file = argv[++i];
    } else if (has_value && !std::strcmp(argv[i], "--repeat")) {
      repeat = std::max(1, std::atoi(argv[++i]));
    } else if (has_value && !std::strcmp(argv[i], "--seed")) {
      seed = static_cast<uint32_t>(std::atoi(argv[++i]));
    } else if (!std::strcmp(argv[i], "--pixel-sums")) {
      ours_options.edge_pixel_sums = true;
    } else if (!std::strcmp(argv[i], "--ours-only")) {
      ours_only = true;
    } else if (argv[i][0] != '-') {
      photos.push_back(argv[i]);
    } else {
      std::fprintf(
          stderr,
          "detector_bench: unknown option %s (expected --quality, --frames N, --dump DIR, "
          "--detections FILE, --repeat N, --seed N, --pixel-sums, --ours-only or PNG photos)\n",
          argv[i]);
      return 2;
    }
  }
  cv::setNumThreads(1);
  const camera::CameraModel camera = camera::ThesisCamera();
  if (quality) return Quality(camera, frames, seed, dump);
  constexpr int kPerFrame = 6;

  // Ours: IDs 1..4 cycling, so every frame repeats some.
  Peer ours{"otslam order-type (ours)", {}, {}, {}, {}, {}};
  std::vector<double> stage_ms[8];
  std::vector<double> candidates;  // quads refined per frame
  for (int k = 0; k < kPerFrame; ++k) {
    ours.ids.push_back(1 + k % 4);
    ours.art.push_back(
        std::make_shared<test_support::MarkerArt>(test_support::OrderTypeArt(1 + k % 4)));
  }
  ours.detect = [&](const cv::Mat& image) {
    markers::DetectorStageTimes times;
    const auto found = markers::DetectMarkers(image, camera, ours_options, &times);
    const auto stages = times.Stages();
    for (size_t s = 0; s < stages.size(); ++s) stage_ms[s].push_back(stages[s].second);
    candidates.push_back(times.candidates);
    return OurQuads(found);
  };

  // AprilTag 3, tag36h11: 10x10 cells with one white border cell, black square 8 cells.
  apriltag_family_t* family = tag36h11_create();
  std::vector<apriltag_detector_t*> apriltag_detectors;
  auto apriltag_peer = [&](float decimate) {
    Peer p{"AprilTag 3.3 tag36h11, quad_decimate " + std::to_string(static_cast<int>(decimate)),
           {},
           {},
           {},
           {},
           {}};
    apriltag_detector_t* td = apriltag_detector_create();
    apriltag_detectors.push_back(td);
    apriltag_detector_add_family(td, family);
    td->quad_decimate = decimate;
    td->nthreads = 1;
    for (int k = 0; k < kPerFrame; ++k) {
      image_u8_t* tag = apriltag_to_image(family, k);
      const cv::Mat cells(tag->height, tag->width, CV_8UC1, tag->buf, tag->stride);
      p.art.push_back(PadArt(cells.clone(), 1, 8));
      // Debian's libapriltag does not export image_u8_destroy; this is what it does.
      free(tag->buf);
      free(tag);
      p.ids.push_back(k);
    }
    p.detect = [td](const cv::Mat& image) {
      image_u8_t im{image.cols, image.rows, static_cast<int32_t>(image.step[0]), image.data};
      zarray_t* detections = apriltag_detector_detect(td, &im);
      std::vector<Quad> out;
      for (int i = 0; i < zarray_size(detections); ++i) {
        apriltag_detection_t* det;
        zarray_get(detections, i, &det);
        Quad q{det->id, {}};
        for (int k = 0; k < 4; ++k)
          q.corners[k] = {det->p[k][0] - 0.5, det->p[k][1] - 0.5};  // +0.5 px convention
        out.push_back(q);
      }
      apriltag_detections_destroy(detections);
      return out;
    };
    return p;
  };

  // OpenCV ArUco DICT_4X4_50, default parameters: 6x6 cells, black border 1 cell.
  const cv::Ptr<cv::aruco::Dictionary> dictionary =
      cv::aruco::getPredefinedDictionary(cv::aruco::DICT_4X4_50);
  const cv::Ptr<cv::aruco::DetectorParameters> parameters = cv::aruco::DetectorParameters::create();
  Peer aruco{"OpenCV 4.6 ArUco DICT_4X4_50, defaults", {}, {}, {}, {}, {}};
  for (int k = 0; k < kPerFrame; ++k) {
    cv::Mat cells;
    cv::aruco::drawMarker(dictionary, k, 6, cells, 1);
    aruco.art.push_back(PadArt(cells, 0, 6));
    aruco.ids.push_back(k);
  }
  aruco.detect = [&](const cv::Mat& image) {
    std::vector<std::vector<cv::Point2f>> corners;
    std::vector<int> ids;
    cv::aruco::detectMarkers(image, dictionary, corners, ids, parameters);
    std::vector<Quad> out;
    for (size_t i = 0; i < ids.size(); ++i) {
      Quad q{ids[i], {}};
      for (int k = 0; k < 4; ++k) q.corners[k] = {corners[i][k].x, corners[i][k].y};
      out.push_back(q);
    }
    return out;
  };

  std::vector<Peer> peers;
  peers.push_back(std::move(ours));
  if (!ours_only) {
    peers.push_back(apriltag_peer(1.0f));
    peers.push_back(apriltag_peer(2.0f));
    peers.push_back(std::move(aruco));
  }

  std::string detections;           // with --detections
  test_support::LayoutRange range;  // sides 33-103 px, tilt up to 55 degrees
  for (int f = 0; f < frames; ++f) {
    std::mt19937 rng(seed * 7919 + f);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    const auto poses = test_support::RandomLayout(camera, kPerFrame, 0.1, range, rng);
    test_support::SceneOptions options;
    options.blur_sigma_px = 0.5 + 0.5 * unit(rng);
    options.noise_sigma = 2.0 + 3.0 * unit(rng);
    options.gain_min = 0.5 + 0.3 * unit(rng);
    options.seed = seed * 104729 + f;
    for (Peer& peer : peers) {
      std::vector<test_support::PlacedMarker> placed;
      for (size_t k = 0; k < poses.size(); ++k)
        placed.push_back({peer.ids[k], peer.art[k], 0.1, poses[k]});
      const test_support::Scene scene = test_support::RenderScene(camera, placed, options);
      if (!detections_file.empty()) {
        AppendDetections(
            "frame " + std::to_string(f) + " " + peer.name,
            markers::DetectMarkers(scene.image, camera, markers::DefaultDetectorOptions()),
            &detections);
        continue;
      }
      std::vector<Quad> quads;
      double wall = 1e18, cpu = 1e18;
      for (int r = 0; r < repeat; ++r) {
        const auto start = Clock::now();
        const double cpu_start = ThreadCpuMs();
        quads = peer.detect(scene.image);
        cpu = std::min(cpu, ThreadCpuMs() - cpu_start);
        wall =
            std::min(wall, std::chrono::duration<double, std::milli>(Clock::now() - start).count());
      }
      peer.ms.push_back(wall);
      peer.cpu_ms.push_back(cpu);
      Score(peer, scene, quads);
    }
  }

  if (!detections_file.empty()) {
    for (const std::string& photo : photos) {
      const cv::Mat image = cv::imread(photo, cv::IMREAD_GRAYSCALE);
      if (image.empty()) {
        std::fprintf(stderr, "detector_bench: cannot read %s\n", photo.c_str());
        return 2;
      }
      AppendDetections(photo,
                       markers::DetectMarkers(image, camera, markers::DefaultDetectorOptions()),
                       &detections);
    }
    io::WriteFileAtomically(detections_file, detections);
    std::printf("%s: our detections on %d frames x %zu bitmap sets and %zu photos\n",
                detections_file.c_str(), frames, peers.size(), photos.size());
    return 0;
  }
  std::printf(
      "%d frames of 640x480, %d markers each (side 33-103 px, tilt 0-55 deg, blur 0.5-1.0 px,\n"
      "noise 2-5 grey levels, gain field, clutter), one thread, seed %u; times are the least of\n"
      "%d runs per frame, CPU time of the thread (wall time also shown)\n\n",
      frames, kPerFrame, seed, repeat);
  std::printf(
      "| detector | median ms | p90 ms | median wall ms | detection rate | corner RMS px | ours / "
      "this (median) |\n");
  std::printf("|---|---|---|---|---|---|---|\n");
  const double our_median = test_support::Percentile(peers[0].cpu_ms, 0.5);
  for (const Peer& p : peers) {
    const double median = test_support::Percentile(p.cpu_ms, 0.5);
    std::printf("| %s | %.2f | %.2f | %.2f | %.4f | %.3f | %.2f |\n", p.name.c_str(), median,
                test_support::Percentile(p.cpu_ms, 0.9), test_support::Percentile(p.ms, 0.5),
                static_cast<double>(p.found) / p.truth,
                std::sqrt(p.corner_sq / std::max(1, p.corners)), our_median / median);
  }
  std::printf("\nwrong IDs / false positives: ");
  for (const Peer& p : peers) std::printf("%s %d/%d; ", p.name.c_str(), p.wrong, p.false_positives);
  std::printf("\nour stages, median wall ms:");
  const auto names = markers::DetectorStageTimes{}.Stages();
  for (size_t s = 0; s < names.size(); ++s)
    std::printf(" %s %.3f", names[s].first.c_str(), test_support::Percentile(stage_ms[s], 0.5));
  std::printf("; quads refined per frame: median %.0f, p90 %.0f\n",
              test_support::Percentile(candidates, 0.5), test_support::Percentile(candidates, 0.9));
  for (apriltag_detector_t* td : apriltag_detectors) apriltag_detector_destroy(td);
  tag36h11_destroy(family);
  return 0;
}
