// `otslam detect`: the markers in photos, as a table for people or JSON lines for programs, and
// optionally the photo with each marker's outline, labels and axes drawn on it.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>  // cv::IMREAD_GRAYSCALE
#include <opencv2/imgproc.hpp>
#include <optional>
#include <stdexcept>

#include "core/camera/camera_model.h"
#include "core/io/image_file.h"
#include "core/io/input_error.h"
#include "core/markers/detector.h"
#include "core/util/log.h"
#include "tools/otslam/commands.h"

namespace otslam::cli {
namespace {

struct DetectArgs {
  std::vector<std::string> images;
  std::optional<std::string> calib;
  double size_m = markers::DefaultDetectorOptions().marker_side_m;
  bool json = false;
  std::optional<std::string> draw;
};

nlohmann::ordered_json DetectionJson(const markers::MarkerDetection& d) {
  nlohmann::ordered_json points = nlohmann::ordered_json::array();
  for (const auto& p : d.points) points.push_back({p.x(), p.y()});
  const Eigen::Matrix3d r = d.T_camera_marker.linear();
  const Eigen::Vector3d t = d.T_camera_marker.translation();
  nlohmann::ordered_json out = {
      {"id", d.id},
      {"index_in_photo", d.index_in_photo},
      {"points", points},
      {"centroid", {d.centroid.x(), d.centroid.y()}},
      {"R",
       {{r(0, 0), r(0, 1), r(0, 2)}, {r(1, 0), r(1, 1), r(1, 2)}, {r(2, 0), r(2, 1), r(2, 2)}}},
      {"t", {t.x(), t.y(), t.z()}},
      {"rms_px", d.rms_px},
      {"ambiguity", d.ambiguity},
  };
  if (d.alternative) {
    const Eigen::Matrix3d ra = d.alternative->linear();
    const Eigen::Vector3d ta = d.alternative->translation();
    out["alternative"] = {{"R",
                           {{ra(0, 0), ra(0, 1), ra(0, 2)},
                            {ra(1, 0), ra(1, 1), ra(1, 2)},
                            {ra(2, 0), ra(2, 1), ra(2, 2)}}},
                          {"t", {ta.x(), ta.y(), ta.z()}}};
  }
  return out;
}

void PrintTable(const std::string& image, const std::vector<markers::MarkerDetection>& found,
                double ms) {
  std::printf("%s: %zu marker%s in %.2f ms\n", image.c_str(), found.size(),
              found.size() == 1 ? "" : "s", ms);
  if (found.empty()) return;
  std::printf("  id  #   centre px         x m      y m      z m    rms px  ambiguity\n");
  for (const auto& d : found) {
    const Eigen::Vector3d t = d.T_camera_marker.translation();
    std::printf("  %2d  %-2d  (%6.1f, %6.1f)  %7.3f  %7.3f  %7.3f  %6.2f   %.2f%s\n", d.id,
                d.index_in_photo, d.centroid.x(), d.centroid.y(), t.x(), t.y(), t.z(), d.rms_px,
                d.ambiguity, d.alternative ? "  (two poses fit)" : "");
  }
}

// The outline through the square's corners (labels 0, 1, 4, 5 run round it), each label's
// number, the ID, and the marker frame's axes (x red, y green, z blue into the wall).
cv::Mat Draw(const cv::Mat& grey, const std::vector<markers::MarkerDetection>& found,
             const camera::CameraModel& camera, const markers::DetectorOptions& options) {
  cv::Mat out;
  cv::cvtColor(grey, out, cv::COLOR_GRAY2BGR);
  const camera::CameraModel cam = camera.width == grey.cols && camera.height == grey.rows
                                      ? camera
                                      : camera.ScaledTo(grey.cols, grey.rows);
  auto pt = [](const Eigen::Vector2d& p) { return cv::Point2d(p.x(), p.y()); };
  for (const auto& d : found) {
    const int corners[4] = {0, 1, 4, 5};
    for (int k = 0; k < 4; ++k) {
      cv::line(out, pt(d.points[corners[k]]), pt(d.points[corners[(k + 1) % 4]]),
               cv::Scalar(0, 220, 255), 1, cv::LINE_AA);
    }
    for (int l = 0; l < markers::kPointsPerMarker; ++l) {
      cv::circle(out, pt(d.points[l]), 2, cv::Scalar(0, 0, 255), cv::FILLED, cv::LINE_AA);
      cv::putText(out, std::to_string(l), pt(d.points[l]) + cv::Point2d(3, -3),
                  cv::FONT_HERSHEY_PLAIN, 0.8, cv::Scalar(255, 255, 0), 1, cv::LINE_AA);
    }
    const double axis = options.SideForId(d.id) / 2;
    const Eigen::Vector3d origin = d.T_camera_marker.translation();
    const cv::Scalar colours[3] = {{0, 0, 255}, {0, 200, 0}, {255, 0, 0}};
    for (int a = 0; a < 3; ++a) {
      const Eigen::Vector3d tip = d.T_camera_marker * (axis * Eigen::Vector3d::Unit(a));
      if (tip.z() <= 0.0 || origin.z() <= 0.0) continue;
      cv::arrowedLine(out, pt(cam.Project(origin)), pt(cam.Project(tip)), colours[a], 2,
                      cv::LINE_AA, 0, 0.15);
    }
    double left = d.points[0].x(), top = d.points[0].y();
    for (const auto& p : d.points) {
      left = std::min(left, p.x());
      top = std::min(top, p.y());
    }
    const std::string label =
        "ID " + std::to_string(d.id) + " #" + std::to_string(d.index_in_photo);
    cv::putText(out, label, cv::Point2d(left, top - 6), cv::FONT_HERSHEY_SIMPLEX, 0.45,
                cv::Scalar(0, 255, 0), 1, cv::LINE_AA);
  }
  return out;
}

// OUT.png for one photo; OUT-0.png, OUT-1.png, ... for several.
std::string DrawPath(const std::string& out, size_t index, size_t count) {
  if (count == 1) return out;
  const auto dot = out.find_last_of('.');
  const std::string stem = dot == std::string::npos ? out : out.substr(0, dot);
  const std::string ext = dot == std::string::npos ? ".png" : out.substr(dot);
  return stem + "-" + std::to_string(index) + ext;
}

int RunDetect(const DetectArgs& args) {
  const camera::CameraModel camera =
      args.calib ? camera::LoadCameraModel(*args.calib) : camera::ThesisCamera();
  markers::DetectorOptions options = markers::DefaultDetectorOptions();
  options.marker_side_m = args.size_m;
  std::string why;
  if (!options.IsValid(&why)) {
    std::fprintf(stderr, "otslam detect: --size: %s\n", why.c_str());
    return kExitBadInput;
  }
  for (size_t i = 0; i < args.images.size(); ++i) {
    const std::string& file = args.images[i];
    std::error_code error;
    if (!std::filesystem::is_regular_file(file, error)) {
      throw io::InputError(file, 0, "", "no such file");
    }
    const cv::Mat grey = io::ReadImage(file, cv::IMREAD_GRAYSCALE);
    if (grey.empty()) {
      throw io::InputError(file, 0, "",
                           "cannot read the image (missing, or not a format OpenCV reads)");
    }
    // The detector scales a calibration to photos of the same shape; another shape means the
    // file is for another camera (or another sensor mode), which is the calibration's fault.
    const double photo_shape = static_cast<double>(grey.cols) * camera.height;
    const double camera_shape = static_cast<double>(grey.rows) * camera.width;
    if (args.calib && std::abs(photo_shape - camera_shape) > 0.01 * camera_shape) {
      throw io::InputError(*args.calib, 0, "image_width",
                           "the calibration is for " + std::to_string(camera.width) + "x" +
                               std::to_string(camera.height) + " photos, but " + file + " is " +
                               std::to_string(grey.cols) + "x" + std::to_string(grey.rows) +
                               ": expected photos of its size or of its aspect ratio");
    }
    markers::DetectorStageTimes times;
    std::vector<markers::MarkerDetection> found;
    try {
      found = markers::DetectMarkers(grey, camera, options, &times);
    } catch (const std::invalid_argument& e) {
      throw io::InputError(file, 0, "", e.what());
    }
    std::string stages;
    for (const auto& [name, ms] : times.Stages()) {
      char part[64];
      std::snprintf(part, sizeof part, " %s %.3f", name.c_str(), ms);
      stages += part;
    }
    LOG_DEBUG(file << ": stage ms:" << stages << " (" << times.candidates << " candidates)");
    if (args.json) {
      nlohmann::ordered_json detections = nlohmann::ordered_json::array();
      for (const auto& d : found) detections.push_back(DetectionJson(d));
      const nlohmann::ordered_json line = {
          {"image", file}, {"detections", detections}, {"ms", times.TotalMs()}};
      std::printf("%s\n", line.dump().c_str());
    } else {
      PrintTable(file, found, times.TotalMs());
    }
    if (args.draw) {
      const std::string path = DrawPath(*args.draw, i, args.images.size());
      if (!io::WriteImage(path, Draw(grey, found, camera, options))) {
        std::fprintf(stderr, "otslam detect: cannot write %s\n", path.c_str());
        return kExitBadInput;
      }
      LOG_INFO("wrote " << path);
    }
  }
  return kExitOk;
}

}  // namespace

void AddDetectCommand(CLI::App& app, Context& context) {
  auto args = std::make_shared<DetectArgs>();
  CLI::App* sub = app.add_subcommand("detect", "Find order-type markers in photos and their poses");
  sub->footer(
      "Prints a table per photo, or with --json one JSON object per photo and line:\n"
      "  {\"image\", \"detections\": [{\"id\", \"points\" (6 x [u,v], model label order),\n"
      "   \"R\", \"t\" (marker frame to OpenCV camera frame, metres), \"rms_px\", \"ambiguity\",\n"
      "   ...}], \"ms\"}  (ms: detection time, decoding excluded).\n"
      "ID 5 is a well-formed marker whose order type is none of markers 1-4.\n"
      "Without --calib the thesis's 640x480 calibration is used (scaled to the photo's size).\n"
      "-vv prints the time of each detector stage.\n"
      "Example: otslam detect --calib camera.yaml --draw seen.png photo.png\n");
  sub->add_option("images", args->images, "Photos (any format OpenCV reads)")->required();
  sub->add_option("--calib", args->calib, "Camera file (OpenCV YAML, from 'otslam calibrate')");
  sub->add_option("--size", args->size_m, "Black square's side, metres")->capture_default_str();
  sub->add_flag("--json", args->json, "JSON lines instead of a table");
  sub->add_option("--draw", args->draw,
                  "Write the photo with outlines, labels and axes (OUT-N.png for several photos)");
  sub->callback([&context, args] { context.action = [args] { return RunDetect(*args); }; });
}

}  // namespace otslam::cli
