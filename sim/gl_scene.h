// The world as OpenGL geometry in one OSMesa context: static surfaces (floor, walls, boxes) with
// their pattern and light baked into mipmapped textures, compiled once into a display list;
// markers as textured quads lit at their corners; moving bodies drawn each frame. Draws pinhole
// views only: camera_warp.h adds the lens.
#pragma once

#include <Eigen/Geometry>
#include <map>
#include <opencv2/core.hpp>
#include <span>
#include <tuple>
#include <vector>

#include "core/camera/camera_model.h"
#include "sim/renderer.h"
#include "sim/world.h"

namespace otslam::sim {

class GlScene {
 public:
  // Throws std::runtime_error when no OSMesa context can be created.
  GlScene(const World& world, const RendererOptions& options);
  ~GlScene();
  GlScene(const GlScene&) = delete;
  GlScene& operator=(const GlScene&) = delete;

  // The view through `pinhole` (its distortion is ignored) as RGBA, top row first. The returned
  // matrix points into the scene's buffer: valid until the next Render.
  cv::Mat Render(const Eigen::Isometry3d& T_world_camera, const camera::CameraModel& pinhole,
                 std::span<const RenderBody> bodies);

 private:
  void MakeCurrent(int width, int height);
  unsigned MarkerTexture(const PlacedMarker& marker);
  void DrawMarker(const PlacedMarker& marker, const Eigen::Isometry3d& T_world_marker);
  void DrawBody(const RenderBody& body);
  void BuildStaticScene();
  // Albedo as the sensor sees it: unchanged in colour, its luminance on all channels in grey.
  Eigen::Vector3d SensorAlbedo(const Eigen::Vector3d& albedo_rgb) const;
  // Colour of a surface point under the world's light, at the options' exposure (1 = full scale).
  Eigen::Vector3d Shade(const Eigen::Vector3d& albedo_rgb, const Eigen::Vector3d& point,
                        const Eigen::Vector3d& normal) const;

  World world_;
  RendererOptions options_;
  void* context_ = nullptr;  // OSMesaContext
  std::vector<unsigned char> buffer_;
  int buffer_width_ = 0, buffer_height_ = 0;
  float max_anisotropy_ = 1.0f;
  std::vector<unsigned> textures_;
  std::map<std::tuple<int, int, int>, unsigned> marker_textures_;  // (id, square, quiet) texels
  unsigned static_list_ = 0;
  Eigen::Vector3d outside_floor_rgb_;
};

}  // namespace otslam::sim
