// The world as OpenGL geometry in one OSMesa context: static surfaces (floor, walls, boxes) with
// their pattern and light baked into mipmapped textures (when first in view), compiled once into
// a display list; markers as flat polygons of paper and ink lit at their vertices; moving bodies
// drawn each frame.
// Draws pinhole views only: camera_warp.h adds the lens.
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <opencv2/core.hpp>
#include <span>
#include <vector>

#include "core/camera/camera_model.h"
#include "sim/camera_warp.h"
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

  // How the textures are read. kTrilinear: from the two mipmap levels nearest the pixel's
  // footprint, blended. kNearestMipmap: from the nearest level alone, bilinearly, which llvmpipe
  // draws a tenth faster; seams show where the level changes, at most a few grey levels on
  // surfaces seen far and at grazing angles (0.03 grey levels on average over render_bench's
  // views, 13 at most). For views whose markers are drawn again, at 2x2 in their regions or by
  // CoverMarkers (the markers themselves are untextured polygons).
  enum class Filtering { kTrilinear, kNearestMipmap };

  // The view through `pinhole` (its distortion is ignored), grey (CV_8UC1) or BGR (CV_8UC3) as
  // the options say, top row first. With `regions` (rectangles of the pinhole image), only they
  // are drawn and read back, the other pixels keep whatever the last view left there: drawing
  // costs in proportion to the pixels drawn. The returned matrix is the scene's own buffer for
  // this size: valid until the next Render of that size.
  const cv::Mat& Render(const Eigen::Isometry3d& T_world_camera, const camera::CameraModel& pinhole,
                        std::span<const RenderBody> bodies, std::span<const cv::Rect> regions = {},
                        Filtering filtering = Filtering::kTrilinear);

  // Sets each pixel of `photo` near a marker's edges that shows only its paper and ink to the
  // share of ink a pixel-sized box there holds (the box filter), computed from the marker's
  // outline through the lens: `photo` is the last view (drawn through warp.pinhole at one sample,
  // without multisampling) warped by `warp`. The warp's bilinear reads blur the view's one-pixel
  // edge ramps by up to a pixel more, unevenly with the reads' phase, and the detector read the
  // points 0.06 px off at the median (render_bench --accuracy), four times the error at 2x2
  // supersampling. Pixels where something hides the marker (the last view's depth says so), near
  // its quiet zone's outer edge or far from its edges are left as the view drew them.
  void CoverMarkers(const Eigen::Isometry3d& T_world_camera, const CameraWarp& warp,
                    std::span<const RenderBody> bodies, cv::Mat& photo);

 private:
  // A planar rectangle of a static surface: origin + s * axis_a + t * axis_b for s, t in 0..1,
  // with its pattern coordinates starting at (a0, b0) metres.
  struct Patch {
    Eigen::Vector3d origin, axis_a, axis_b, normal;
    double a0 = 0.0, b0 = 0.0;
    const SurfaceTexture* texture;
    std::uint64_t seed;
  };
  // A patch whose texture is named in the display list but not baked yet: baking is the bulk of
  // the set-up, and a short run never sees some surfaces. Baked the first time its bounding
  // sphere meets a view's frustum; the texels do not depend on when.
  struct UnbakedPatch {
    Patch patch;
    unsigned texture;
    Eigen::Vector3d centre;
    double radius;
  };

  // An offscreen framebuffer of one size (OSMesa's own buffer would be copied whole after every
  // view), multisampled first when the options ask for it, and the pixels read back from it.
  struct Target {
    int width = 0, height = 0;
    unsigned framebuffer = 0, colour = 0, depth = 0;
    unsigned msaa_framebuffer = 0, msaa_colour = 0, msaa_depth = 0;  // 0 without multisampling
    cv::Mat pixels;
  };

  // Makes this scene's context the thread's current one: each renderer has its own, and the
  // last one made or used is current.
  void MakeCurrent();
  Target& TargetFor(int width, int height);
  cv::Mat Bake(const Patch& patch) const;  // CV_8UC1 (grey) or CV_8UC3 (colour), light included
  unsigned AddPatch(const Patch& patch);   // a texture name, baked when first in view
  void BakeVisiblePatches(const Eigen::Isometry3d& T_world_camera,
                          const camera::CameraModel& pinhole);
  // Markers as printed (core/markers/marker_model.h), as polygons lit at their vertices: x, y,
  // z, r, g, b per vertex, quads (the quiet zone, the black square) and triangles (the white
  // triangle, drawn over the square).
  struct MarkerMesh {
    std::vector<float> quads, triangles;
  };
  // Appends the markers facing the camera, those of `markers` in the frame T_world_frame, with
  // their edges ramped for this view.
  void AppendMarkers(std::span<const PlacedMarker> markers, const Eigen::Isometry3d& T_world_frame,
                     const Eigen::Isometry3d& T_world_camera, const camera::CameraModel& pinhole,
                     MarkerMesh* mesh) const;
  void DrawMarkerMesh(const MarkerMesh& mesh) const;
  // Where each photo pixel's ray lands in the warp's pinhole view (CV_64FC2, x and y), from an
  // undistortion grid every 4 px (grids of 1 and 2 px gave the same render_bench --accuracy
  // figures); per camera, made at its first CoverMarkers: looking the ray up in the grid at
  // every pixel cost a fifth of CoverMarkers.
  const cv::Mat& PinholePointsFor(const CameraWarp& warp);
  // CoverMarkers for `markers` in the frame T_world_frame, reading the depth of `target`.
  void CoverMarkersOf(std::span<const PlacedMarker> markers, const Eigen::Isometry3d& T_world_frame,
                      const Eigen::Isometry3d& T_world_camera, const CameraWarp& warp,
                      const Target& target, cv::Mat& photo);
  void DrawBody(const RenderBody& body);
  void BuildStaticScene();
  // Whether the arena hides its exterior list from a camera at `camera` (world frame).
  bool HidesTheExterior(const Eigen::Vector3d& camera) const;
  // Albedo as the sensor sees it: unchanged in colour, its luminance on all channels in grey.
  Eigen::Vector3d SensorAlbedo(const Eigen::Vector3d& albedo_rgb) const;
  // Colour of a surface point under the world's light, at the options' exposure (1 = full scale).
  Eigen::Vector3d Shade(const Eigen::Vector3d& albedo_rgb, const Eigen::Vector3d& point,
                        const Eigen::Vector3d& normal) const;

  World world_;
  RendererOptions options_;
  void* context_ = nullptr;            // OSMesaContext
  std::vector<unsigned char> window_;  // OSMesa's buffer: a few pixels, never drawn to
  std::vector<Target> targets_;
  unsigned nearest_mipmap_sampler_ = 0;
  std::vector<unsigned> textures_;
  std::vector<UnbakedPatch> unbaked_;
  MarkerMesh marker_mesh_;  // the current view's
  struct PinholePoints {
    camera::CameraModel camera;
    cv::Mat points;
  };
  std::vector<PinholePoints> pinhole_points_;
  unsigned static_list_ = 0;    // floor, inner faces of the walls, boxes
  unsigned exterior_list_ = 0;  // wall tops and outer sides, the floor beyond the walls
};

}  // namespace otslam::sim
