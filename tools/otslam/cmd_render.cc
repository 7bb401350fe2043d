// `otslam render`: a photo of a simulated world from the robot's camera at a given pose, or the
// world's ground truth from above. The renderer on its own, to look at what the robot will see.
#include <cmath>
#include <cstdio>
#include <random>
#include <sstream>

#include "core/camera/camera_model.h"
#include "core/io/atomic_file.h"
#include "core/io/png.h"
#include "sim/camera_mount.h"
#include "sim/renderer.h"
#include "sim/robot_model.h"
#include "sim/world_loader.h"
#include "tools/otslam/commands.h"

namespace otslam::cli {
namespace {

struct RenderArgs {
  std::string world;
  std::string pose;
  double pan_rad = 0.0;
  std::string robot;
  double camera_height_m = 0.0;  // 0: the robot model's
  std::string calib;
  bool top = false;
  double pixels_per_metre = 400.0;
  bool colour = false;
  std::uint64_t seed = 1;
  std::string out;
};

bool ParsePose(const std::string& text, geometry::Pose2* pose) {
  std::istringstream in(text);
  char comma1 = 0, comma2 = 0;
  in >> pose->x >> comma1 >> pose->y >> comma2 >> pose->yaw;
  return in && comma1 == ',' && comma2 == ',' && in.peek() == EOF && std::isfinite(pose->x) &&
         std::isfinite(pose->y) && std::isfinite(pose->yaw);
}

void WritePng(const std::string& file, const cv::Mat& image) {
  io::WriteFileAtomically(file, io::EncodePng(image));
}

int Run(const RenderArgs& args) {
  const sim::World world = sim::LoadWorld(args.world);
  sim::RendererOptions options = sim::DefaultRendererOptions();
  options.colour = args.colour;
  if (args.top) {
    const cv::Mat map = sim::Renderer(world, options).RenderTopDown(args.pixels_per_metre);
    WritePng(args.out, map);
    std::printf("wrote %s: %s from above, %dx%d px at %g px/m\n", args.out.c_str(),
                world.name.c_str(), map.cols, map.rows, args.pixels_per_metre);
    return kExitOk;
  }
  geometry::Pose2 pose;
  if (!ParsePose(args.pose, &pose)) {
    std::fprintf(stderr,
                 "otslam render: --pose: expected x,y,yaw (metres, metres, radians), got '%s'\n",
                 args.pose.c_str());
    return kExitBadInput;
  }
  if (!world.IsInsideWalls({pose.x, pose.y})) {
    std::fprintf(stderr, "otslam render: --pose: (%g, %g) is not inside the walls of %s\n", pose.x,
                 pose.y, world.file.c_str());
    return kExitBadInput;
  }
  const camera::CameraModel camera =
      args.calib.empty() ? camera::ThesisCamera() : camera::LoadCameraModel(args.calib);
  sim::CameraMountModel mount =
      args.robot.empty() ? sim::RobotModel{}.camera : sim::LoadRobotModel(args.robot).camera;
  if (args.camera_height_m > 0.0) mount.height_m = args.camera_height_m;
  const Eigen::Isometry3d T_world_camera = sim::CameraPoseInWorld(pose, args.pan_rad, mount);
  std::mt19937_64 rng(args.seed);
  const cv::Mat photo = sim::Renderer(world, options).RenderCamera(T_world_camera, camera, rng);
  WritePng(args.out, photo);
  const Eigen::Vector3d c = T_world_camera.translation();
  std::printf("wrote %s: %dx%d %s photo of %s, camera at (%.3f, %.3f, %.3f) m, heading %.3f rad\n",
              args.out.c_str(), photo.cols, photo.rows, args.colour ? "colour" : "grey",
              world.name.c_str(), c.x(), c.y(), c.z(),
              geometry::WrapAngle(pose.yaw + args.pan_rad));
  return kExitOk;
}

}  // namespace

void AddRenderCommand(CLI::App& app, Context& context) {
  auto args = std::make_shared<RenderArgs>();
  CLI::App* sub = app.add_subcommand(
      "render", "Photograph a simulated world from the robot's camera, or draw it from above");
  sub->add_option("--world", args->world, "World file (worlds/README.md)")->required();
  auto* pose = sub->add_option("--pose", args->pose,
                               "Robot pose x,y,yaw on the floor (metres, metres, radians)");
  auto* top = sub->add_flag("--top", args->top, "Draw the world from above (ground truth)");
  pose->excludes(top);
  sub->add_option("--pan", args->pan_rad, "Camera pan, radians (positive turns left)")->needs(pose);
  sub->add_option("--robot", args->robot,
                  "Robot model file for the camera mount (robots/k0073.yaml; default: the "
                  "built-in robot model)")
      ->needs(pose);
  sub->add_option("--camera-height", args->camera_height_m,
                  "Camera height above the floor, metres (default: the robot model's)")
      ->check(CLI::PositiveNumber)
      ->needs(pose);
  sub->add_option("--calib", args->calib,
                  "Camera calibration (OpenCV YAML; default: the thesis's K and d)")
      ->needs(pose);
  sub->add_option("--scale", args->pixels_per_metre, "Pixels per metre for --top")
      ->check(CLI::Range(20.0, 2000.0))
      ->needs(top);
  sub->add_flag("--colour", args->colour, "BGR photo instead of 8-bit grey");
  sub->add_option("--seed", args->seed, "Seed for the sensor noise");
  sub->add_option("--out", args->out, "PNG file to write")->required();
  sub->callback([&context, args, sub] {
    context.action = [args, sub] {
      if (!args->top && args->pose.empty()) {
        std::fprintf(stderr, "otslam render: give --pose x,y,yaw or --top\n%s",
                     sub->help().c_str());
        return static_cast<int>(kExitBadInput);
      }
      return Run(*args);
    };
  });
}

}  // namespace otslam::cli
