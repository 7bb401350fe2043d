#include "sim/gl_scene.h"

#define GL_GLEXT_PROTOTYPES
#include <GL/osmesa.h>
// osmesa.h brings GL/gl.h; glext.h declares the sampler and framebuffer calls.
#include <GL/glext.h>

#include <algorithm>
#include <cassert>
#include <cmath>
#include <mutex>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "core/markers/edge_lines.h"
#include "core/markers/marker_model.h"
#include "sim/lighting.h"
#include "sim/marker_regions.h"
#include "sim/mipmap.h"
#include "sim/procedural_texture.h"

namespace otslam::sim {
namespace {

constexpr double kNear = 0.005, kFar = 60.0;  // metres
constexpr double kInkAlbedo = 0.05, kPaperAlbedo = 0.88;
// OSMesa's own buffer, pixels a side: the views are drawn into framebuffer objects (Target), and
// this one only makes the context current.
constexpr int kWindow = 16;

OSMesaContext AsContext(void* p) { return static_cast<OSMesaContext>(p); }

double Luminance(const Eigen::Vector3d& rgb) {
  return 0.299 * rgb.x() + 0.587 * rgb.y() + 0.114 * rgb.z();
}

// Ear clipping for a simple counter-clockwise polygon (the floor of an L-shaped room).
std::vector<std::array<int, 3>> Triangulate(const std::vector<Eigen::Vector2d>& polygon) {
  std::vector<int> left(polygon.size());
  for (size_t i = 0; i < left.size(); ++i) left[i] = static_cast<int>(i);
  auto cross = [](const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c) {
    return (b - a).x() * (c - a).y() - (b - a).y() * (c - a).x();
  };
  std::vector<std::array<int, 3>> triangles;
  while (left.size() > 3) {
    bool clipped = false;
    for (size_t k = 0; k < left.size() && !clipped; ++k) {
      const int i = left[(k + left.size() - 1) % left.size()], j = left[k],
                l = left[(k + 1) % left.size()];
      if (cross(polygon[i], polygon[j], polygon[l]) <= 0) continue;  // reflex corner
      bool empty = true;
      for (int m : left) {
        if (m == i || m == j || m == l) continue;
        const auto& p = polygon[m];
        empty = empty &&
                !(cross(polygon[i], polygon[j], p) >= 0 && cross(polygon[j], polygon[l], p) >= 0 &&
                  cross(polygon[l], polygon[i], p) >= 0);
      }
      if (!empty) continue;
      triangles.push_back({i, j, l});
      left.erase(left.begin() + static_cast<long>(k));
      clipped = true;
    }
    if (!clipped) break;  // degenerate input; the loader rejects those
  }
  if (left.size() == 3) triangles.push_back({left[0], left[1], left[2]});
  return triangles;
}

// The walls' outer outline: each inner corner pushed out by the thickness along the mitre.
std::vector<Eigen::Vector2d> OuterOutline(const Walls& walls) {
  const auto& p = walls.polygon;
  const size_t n = p.size();
  std::vector<Eigen::Vector2d> outer(n);
  for (size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d in = (p[i] - p[(i + n - 1) % n]).normalized();
    const Eigen::Vector2d out = (p[(i + 1) % n] - p[i]).normalized();
    const Eigen::Vector2d n_in(in.y(), -in.x()), n_out(out.y(), -out.x());  // outward normals
    outer[i] = p[i] + walls.thickness_m * (n_in + n_out) / (1.0 + n_in.dot(n_out));
  }
  return outer;
}

void Vertex(const Eigen::Vector3d& p) { glVertex3d(p.x(), p.y(), p.z()); }

void Colour(const Eigen::Vector3d& rgb) { glColor3d(rgb.x(), rgb.y(), rgb.z()); }

}  // namespace

GlScene::GlScene(const World& world, const RendererOptions& options)
    : world_(world), options_(options) {
  // llvmpipe's rasteriser threads, read when the first context is made: none, unless the user
  // asks (LP_NUM_THREADS=n). Rendering in the calling thread keeps a photo's cost on one core,
  // as the simulator's budget counts it, and spares the machine's other runs (ctest, the sweeps)
  // from threads that wait on each other; the pixels are the same either way.
  static std::once_flag single_threaded;
  std::call_once(single_threaded, [] { setenv("LP_NUM_THREADS", "0", /*overwrite=*/0); });
  const int attributes[] = {OSMESA_FORMAT,
                            OSMESA_RGBA,
                            OSMESA_DEPTH_BITS,
                            0,
                            OSMESA_STENCIL_BITS,
                            0,
                            OSMESA_ACCUM_BITS,
                            0,
                            OSMESA_PROFILE,
                            OSMESA_COMPAT_PROFILE,
                            0};
  context_ = OSMesaCreateContextAttribs(attributes, nullptr);
  if (!context_) throw std::runtime_error("OSMesa: cannot create an offscreen OpenGL context");
  window_.assign(kWindow * kWindow * 4, 0);
  MakeCurrent();
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  // Overrides the textures' own trilinear filtering for Filtering::kNearestMipmap.
  glGenSamplers(1, &nearest_mipmap_sampler_);
  glSamplerParameteri(nearest_mipmap_sampler_, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_NEAREST);
  glSamplerParameteri(nearest_mipmap_sampler_, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glSamplerParameteri(nearest_mipmap_sampler_, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glSamplerParameteri(nearest_mipmap_sampler_, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  BuildStaticScene();
}

GlScene::~GlScene() {
  if (context_) OSMesaDestroyContext(AsContext(context_));
}

void GlScene::MakeCurrent() {
  if (OSMesaGetCurrentContext() == AsContext(context_)) return;
  if (!OSMesaMakeCurrent(AsContext(context_), window_.data(), GL_UNSIGNED_BYTE, kWindow, kWindow)) {
    throw std::runtime_error("OSMesa: cannot make the context current");
  }
}

namespace {

// A framebuffer with a colour and a depth buffer of `samples` samples per pixel. Grey scenes are
// drawn into one channel: a quarter of the memory, and the read back copies the pixels as they
// are (a photo's CPU time the same within 2 %, the same pixels). At one sample the buffers are
// textures, which glClearTexSubImage clears by rectangle (see Render); multisampled ones are
// renderbuffers.
void MakeFramebuffer(int width, int height, int samples, bool grey, unsigned* framebuffer,
                     unsigned* colour, unsigned* depth) {
  glGenFramebuffers(1, framebuffer);
  glBindFramebuffer(GL_FRAMEBUFFER, *framebuffer);
  const GLenum formats[2] = {static_cast<GLenum>(grey ? GL_R8 : GL_RGBA8), GL_DEPTH_COMPONENT24};
  const GLenum attachments[2] = {GL_COLOR_ATTACHMENT0, GL_DEPTH_ATTACHMENT};
  unsigned* names[2] = {colour, depth};
  for (int k = 0; k < 2; ++k) {
    if (samples > 0) {
      glGenRenderbuffers(1, names[k]);
      glBindRenderbuffer(GL_RENDERBUFFER, *names[k]);
      glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, formats[k], width, height);
      glFramebufferRenderbuffer(GL_FRAMEBUFFER, attachments[k], GL_RENDERBUFFER, *names[k]);
    } else {
      glGenTextures(1, names[k]);
      glBindTexture(GL_TEXTURE_2D, *names[k]);
      glTexStorage2D(GL_TEXTURE_2D, 1, formats[k], width, height);
      glFramebufferTexture2D(GL_FRAMEBUFFER, attachments[k], GL_TEXTURE_2D, *names[k], 0);
    }
  }
  glBindTexture(GL_TEXTURE_2D, 0);
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
    throw std::runtime_error("OSMesa: no " + std::to_string(width) + "x" + std::to_string(height) +
                             " framebuffer with " + std::to_string(samples) + " samples per pixel");
  }
}

}  // namespace

GlScene::Target& GlScene::TargetFor(int width, int height) {
  for (Target& target : targets_) {
    if (target.width == width && target.height == height) return target;
  }
  Target& target = targets_.emplace_back();
  target.width = width;
  target.height = height;
  const bool grey = !options_.colour;
  MakeFramebuffer(width, height, 0, grey, &target.framebuffer, &target.colour, &target.depth);
  if (options_.multisamples > 1) {
    MakeFramebuffer(width, height, options_.multisamples, grey, &target.msaa_framebuffer,
                    &target.msaa_colour, &target.msaa_depth);
  }
  target.pixels.create(height, width, options_.colour ? CV_8UC3 : CV_8UC1);
  return target;
}

Eigen::Vector3d GlScene::SensorAlbedo(const Eigen::Vector3d& albedo_rgb) const {
  return options_.colour ? albedo_rgb : Eigen::Vector3d::Constant(Luminance(albedo_rgb));
}

Eigen::Vector3d GlScene::Shade(const Eigen::Vector3d& albedo_rgb, const Eigen::Vector3d& point,
                               const Eigen::Vector3d& normal) const {
  return options_.exposure * Irradiance(world_.lighting, point, normal) * SensorAlbedo(albedo_rgb);
}

namespace {

// Fills texture `id` with an 8-bit grey (luminance: a quarter of RGBA's bytes) or RGB image,
// mipmapped (trilinear). Stored as RGBA, llvmpipe runs a sixth fewer instructions per photo under
// valgrind (its AVX2 code) but takes the same CPU time here (AVX-512), and the set-up takes longer.
// The levels below the base are made here (sim/mipmap.h): glGenerateMipmap compiled llvmpipe's
// blit shaders at the first upload.
void UploadTexture(unsigned id, const cv::Mat& image) {
  assert(image.depth() == CV_8U && (image.channels() == 1 || image.channels() == 3));
  glBindTexture(GL_TEXTURE_2D, id);
  const bool grey = image.channels() == 1;
  auto upload = [&](int level, const cv::Mat& texels) {
    assert(texels.isContinuous());
    glTexImage2D(GL_TEXTURE_2D, level, grey ? GL_LUMINANCE8 : GL_RGB8, texels.cols, texels.rows, 0,
                 grey ? GL_LUMINANCE : GL_RGB, GL_UNSIGNED_BYTE, texels.data);
  };
  upload(0, image);
  const std::vector<cv::Mat> levels = MipmapLevels(image);
  for (size_t k = 0; k < levels.size(); ++k) upload(static_cast<int>(k + 1), levels[k]);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
}

unsigned NewTexture() {
  GLuint id = 0;
  glGenTextures(1, &id);
  return id;
}

}  // namespace

cv::Mat GlScene::Bake(const Patch& patch) const {
  // Pattern times light, per texel.
  const double la = patch.axis_a.norm(), lb = patch.axis_b.norm();
  const int na = std::clamp(static_cast<int>(std::ceil(la / options_.texel_m)), 2, 4096);
  const int nb = std::clamp(static_cast<int>(std::ceil(lb / options_.texel_m)), 2, 4096);
  // Light varies slowly: evaluate it every kLightStep texels and interpolate.
  constexpr int kLightStep = 8;
  const int ga = na / kLightStep + 2, gb = nb / kLightStep + 2;
  cv::Mat light(gb, ga, CV_64F);
  for (int j = 0; j < gb; ++j) {
    for (int i = 0; i < ga; ++i) {
      const Eigen::Vector3d point = patch.origin + (i * kLightStep + 0.5) / na * patch.axis_a +
                                    (j * kLightStep + 0.5) / nb * patch.axis_b;
      light.at<double>(j, i) =
          options_.exposure * Irradiance(world_.lighting, point, patch.normal) * 255.0;
    }
  }
  cv::Mat texels(nb, na, options_.colour ? CV_8UC3 : CV_8UC1);
  std::vector<double> a(na);
  for (int i = 0; i < na; ++i) a[i] = patch.a0 + (i + 0.5) / na * la;
  const AlbedoGrid grid(*patch.texture, patch.seed, a);
  std::vector<Eigen::Vector3d> albedos(na);
  for (int j = 0; j < nb; ++j) {
    const int gj = j / kLightStep;
    const double fj = static_cast<double>(j % kLightStep) / kLightStep;
    std::uint8_t* row = texels.ptr<std::uint8_t>(j);
    grid.Row(patch.b0 + (j + 0.5) / nb * lb, albedos);
    for (int i = 0; i < na; ++i) {
      const int gi = i / kLightStep;
      const double fi = static_cast<double>(i % kLightStep) / kLightStep;
      const double e =
          (1 - fj) * ((1 - fi) * light.at<double>(gj, gi) + fi * light.at<double>(gj, gi + 1)) +
          fj * ((1 - fi) * light.at<double>(gj + 1, gi) + fi * light.at<double>(gj + 1, gi + 1));
      const Eigen::Vector3d& albedo = albedos[i];
      if (options_.colour) {
        for (int c = 0; c < 3; ++c) row[3 * i + c] = cv::saturate_cast<std::uint8_t>(e * albedo[c]);
      } else {
        row[i] = cv::saturate_cast<std::uint8_t>(e * Luminance(albedo));
      }
    }
  }
  return texels;
}

unsigned GlScene::AddPatch(const Patch& patch) {
  const unsigned texture = NewTexture();
  textures_.push_back(texture);
  const Eigen::Vector3d half_diagonal = (patch.axis_a + patch.axis_b) / 2;
  unbaked_.push_back({patch, texture, patch.origin + half_diagonal, half_diagonal.norm()});
  return texture;
}

void GlScene::BakeVisiblePatches(const Eigen::Isometry3d& T_world_camera,
                                 const camera::CameraModel& pinhole) {
  // The view's frustum as four planes through the camera centre (the image's outer pixel edges)
  // and the near plane, each with its inward unit normal in the camera frame.
  const double u0 = -0.5, u1 = pinhole.width - 0.5, v0 = -0.5, v1 = pinhole.height - 0.5;
  const Eigen::Vector3d planes[4] = {Eigen::Vector3d(pinhole.fx, 0, pinhole.cx - u0).normalized(),
                                     Eigen::Vector3d(-pinhole.fx, 0, u1 - pinhole.cx).normalized(),
                                     Eigen::Vector3d(0, pinhole.fy, pinhole.cy - v0).normalized(),
                                     Eigen::Vector3d(0, -pinhole.fy, v1 - pinhole.cy).normalized()};
  const Eigen::Isometry3d T_camera_world = T_world_camera.inverse();
  auto in_view = [&](const UnbakedPatch& p) {
    const Eigen::Vector3d c = T_camera_world * p.centre;
    if (c.z() < kNear - p.radius) return false;
    return std::all_of(std::begin(planes), std::end(planes),
                       [&](const Eigen::Vector3d& n) { return n.dot(c) >= -p.radius; });
  };
  std::erase_if(unbaked_, [&](const UnbakedPatch& p) {
    if (!in_view(p)) return false;
    UploadTexture(p.texture, Bake(p.patch));
    return true;
  });
}

void GlScene::BuildStaticScene() {
  auto draw_patch = [&](const Patch& patch, unsigned texture) {
    glBindTexture(GL_TEXTURE_2D, texture);
    glBegin(GL_QUADS);
    glTexCoord2d(0, 0);
    Vertex(patch.origin);
    glTexCoord2d(1, 0);
    Vertex(patch.origin + patch.axis_a);
    glTexCoord2d(1, 1);
    Vertex(patch.origin + patch.axis_a + patch.axis_b);
    glTexCoord2d(0, 1);
    Vertex(patch.origin + patch.axis_b);
    glEnd();
  };
  const Textures& looks = world_.textures;
  const std::uint64_t seed = looks.seed * 1000;
  const auto& inner = world_.walls.polygon;
  const size_t n = inner.size();
  const double h = world_.walls.height_m;

  // Floor: one texture over the outline's bounding box, drawn as the outline's triangles.
  Eigen::Vector2d lo = inner[0], hi = inner[0];
  for (const auto& p : inner) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const Patch floor{Eigen::Vector3d(lo.x(), lo.y(), 0.0),
                    Eigen::Vector3d(hi.x() - lo.x(), 0, 0),
                    Eigen::Vector3d(0, hi.y() - lo.y(), 0),
                    Eigen::Vector3d::UnitZ(),
                    lo.x(),
                    lo.y(),
                    &looks.floor,
                    seed};
  const unsigned floor_texture = AddPatch(floor);
  std::vector<std::pair<Patch, unsigned>> patches;
  double along = 0.0;
  for (size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d a = inner[i], b = inner[(i + 1) % n];
    const Eigen::Vector2d s = (b - a).normalized();
    const Patch wall{Eigen::Vector3d(a.x(), a.y(), 0.0),
                     Eigen::Vector3d(b.x() - a.x(), b.y() - a.y(), 0.0),
                     Eigen::Vector3d(0, 0, h),
                     Eigen::Vector3d(-s.y(), s.x(), 0.0),
                     along,
                     0.0,
                     &looks.walls,
                     seed + 1};
    patches.push_back({wall, AddPatch(wall)});
    along += (b - a).norm();
  }
  for (size_t k = 0; k < world_.boxes.size(); ++k) {
    const Box& box = world_.boxes[k];
    const auto c = box.Footprint();
    const double top = box.size_m.z();
    for (int e = 0; e < 4; ++e) {
      const Eigen::Vector2d a = c[e], b = c[(e + 1) % 4];
      const Eigen::Vector2d s = (b - a).normalized();
      const Patch side{Eigen::Vector3d(a.x(), a.y(), 0.0),
                       Eigen::Vector3d(b.x() - a.x(), b.y() - a.y(), 0.0),
                       Eigen::Vector3d(0, 0, top),
                       Eigen::Vector3d(s.y(), -s.x(), 0.0),
                       0.0,
                       0.0,
                       &looks.boxes,
                       seed + 10 + 5 * k + e};
      patches.push_back({side, AddPatch(side)});
    }
    const Patch lid{Eigen::Vector3d(c[0].x(), c[0].y(), top),
                    Eigen::Vector3d(c[1].x() - c[0].x(), c[1].y() - c[0].y(), 0.0),
                    Eigen::Vector3d(c[3].x() - c[0].x(), c[3].y() - c[0].y(), 0.0),
                    Eigen::Vector3d::UnitZ(),
                    0.0,
                    0.0,
                    &looks.boxes,
                    seed + 14 + 5 * k};
    patches.push_back({lid, AddPatch(lid)});
  }

  // Front to back as seen from inside the arena: markers (drawn by Render just before), boxes,
  // walls, floor, so that what is hidden (the wall under each marker, what the boxes hide) fails
  // the depth test before it is shaded: a photo 12 % less CPU, mostly at 2x2 (4 % at one sample
  // alone; how llvmpipe gains is not clear: clearing the depth over pixels nobody reads gained
  // nothing, README). Render draws this list with GL_LESS, under which the first drawn wins a tie
  // of depths as the last did under GL_LEQUAL in the reverse order: the same pixels.
  static_list_ = glGenLists(1);
  glNewList(static_list_, GL_COMPILE);
  glEnable(GL_TEXTURE_2D);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  for (auto it = patches.rbegin(); it != patches.rend(); ++it) draw_patch(it->first, it->second);
  glBindTexture(GL_TEXTURE_2D, floor_texture);
  glBegin(GL_TRIANGLES);
  for (const auto& tri : Triangulate(inner)) {
    for (int v : tri) {
      glTexCoord2d((inner[v].x() - lo.x()) / (hi.x() - lo.x()),
                   (inner[v].y() - lo.y()) / (hi.y() - lo.y()));
      glVertex3d(inner[v].x(), inner[v].y(), 0.0);
    }
  }
  glEnd();
  glDisable(GL_TEXTURE_2D);
  glEndList();

  // What lies outside: drawn last, so that the depth test discards it wherever the arena covers
  // it (cheaper than drawing it first and overdrawing).
  exterior_list_ = glGenLists(1);
  glNewList(exterior_list_, GL_COMPILE);
  // Wall tops and outer sides: plain, lit at their corners.
  const std::vector<Eigen::Vector2d> outer = OuterOutline(world_.walls);
  const Eigen::Vector3d wall_rgb = looks.walls.colour_rgb;
  glBegin(GL_QUADS);
  for (size_t i = 0; i < n; ++i) {
    const size_t j = (i + 1) % n;
    const Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
    for (const Eigen::Vector2d& p : {inner[i], inner[j], outer[j], outer[i]}) {
      const Eigen::Vector3d q(p.x(), p.y(), h);
      Colour(Shade(wall_rgb, q, up));
      Vertex(q);
    }
    const Eigen::Vector2d s = (outer[j] - outer[i]).normalized();
    const Eigen::Vector3d out(s.y(), -s.x(), 0.0);
    for (const Eigen::Vector3d& q : {Eigen::Vector3d(outer[i].x(), outer[i].y(), 0.0),
                                     Eigen::Vector3d(outer[j].x(), outer[j].y(), 0.0),
                                     Eigen::Vector3d(outer[j].x(), outer[j].y(), h),
                                     Eigen::Vector3d(outer[i].x(), outer[i].y(), h)}) {
      Colour(Shade(wall_rgb, q, out));
      Vertex(q);
    }
  }
  glEnd();
  // The room's floor beyond the walls, a millimetre down.
  const Eigen::Vector3d outside_floor_rgb =
      0.7 *
      Shade(looks.floor.colour_rgb, Eigen::Vector3d(lo.x(), lo.y(), 0.0), Eigen::Vector3d::UnitZ());
  glBegin(GL_QUADS);
  Colour(outside_floor_rgb);
  for (const auto& [x, y] : {std::pair{-50.0, -50.0}, {50.0, -50.0}, {50.0, 50.0}, {-50.0, 50.0}}) {
    glVertex3d(x, y, -0.001);
  }
  glEnd();
  glEndList();
}

bool GlScene::HidesTheExterior(const Eigen::Vector3d& camera) const {
  // Inside the walls and below their tops, every ray to the exterior (tops, outer sides, the
  // floor beyond) crosses an inner face of a wall first. The clearance keeps the near plane from
  // cutting a wall open.
  constexpr double kClearanceM = 0.02;
  const auto& polygon = world_.walls.polygon;
  if (camera.z() <= 0.0 || camera.z() >= world_.walls.height_m) return false;
  const Eigen::Vector2d p = camera.head<2>();
  bool inside = false;
  for (size_t i = 0, j = polygon.size() - 1; i < polygon.size(); j = i++) {
    const Eigen::Vector2d& a = polygon[j];
    const Eigen::Vector2d& b = polygon[i];
    if ((a.y() > p.y()) != (b.y() > p.y()) &&
        p.x() < a.x() + (p.y() - a.y()) * (b.x() - a.x()) / (b.y() - a.y())) {
      inside = !inside;
    }
    const double t = std::clamp((p - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
    if ((a + t * (b - a) - p).norm() < kClearanceM) return false;
  }
  return inside;
}

namespace {

double Cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

// A marker as printed, in its frame (metres): the black square [-h, h] x [-h, h], the quiet zone
// out to q, the white triangle's vertices and the outward unit normals of its edges (edge k from
// vertex k to k + 1).
struct Outline {
  double h = 0.0, q = 0.0;
  Eigen::Vector2d triangle[3], triangle_normal[3];
};

Outline OutlineOf(const PlacedMarker& marker) {
  Outline outline;
  outline.h = marker.side_m / 2;
  outline.q = outline.h + marker.quiet_zone_m;
  const markers::ModelPoints& model = markers::MarkerModelPoints(marker.id);
  Eigen::Vector2d* v = outline.triangle;
  for (int k = 0; k < 3; ++k) {
    const Eigen::Vector2d m =
        k < 2 ? model[2 + k] : Eigen::Vector2d(markers::kModelSide / 2, markers::kModelSide / 2);
    v[k] = markers::ModelToMarkerFrame(m, marker.side_m).head<2>();
  }
  const bool counter_clockwise = Cross(v[1] - v[0], v[2] - v[0]) > 0;
  for (int k = 0; k < 3; ++k) {
    const Eigen::Vector2d t = (v[(k + 1) % 3] - v[k]).normalized();
    outline.triangle_normal[k] =
        counter_clockwise ? Eigen::Vector2d(t.y(), -t.x()) : Eigen::Vector2d(-t.y(), t.x());
  }
  return outline;
}

// The point where the lines n_a . (p - v) = d_a and n_b . (p - v) = d_b meet: a polygon's
// vertex `v` with its two edges moved along their normals.
Eigen::Vector2d Offset(const Eigen::Vector2d& v, const Eigen::Vector2d& n_a, double d_a,
                       const Eigen::Vector2d& n_b, double d_b) {
  Eigen::Matrix2d m;
  m << n_a.x(), n_a.y(), n_b.x(), n_b.y();
  return v + m.inverse() * Eigen::Vector2d(d_a, d_b);
}

}  // namespace

void GlScene::AppendMarkers(std::span<const PlacedMarker> markers,
                            const Eigen::Isometry3d& T_world_frame,
                            const Eigen::Isometry3d& T_world_camera,
                            const camera::CameraModel& pinhole, MarkerMesh* mesh) const {
  const Eigen::Isometry3d T_camera_world = T_world_camera.inverse();
  for (const PlacedMarker& marker : markers) {
    const Eigen::Isometry3d T_world_marker = T_world_frame * marker.T_world_marker;
    const Eigen::Vector3d normal = -T_world_marker.linear().col(2);  // out of its surface
    if (normal.dot(T_world_camera.translation() - T_world_marker.translation()) <= 0.0) continue;
    // Pixels per metre along the marker's x and y at its centre (the pinhole's Jacobian).
    const Eigen::Vector3d centre = T_camera_world * T_world_marker.translation();
    const double z = std::max(centre.z(), kNear);
    Eigen::Matrix2d jacobian;
    for (int axis = 0; axis < 2; ++axis) {
      const Eigen::Vector3d d = T_camera_world.linear() * T_world_marker.linear().col(axis);
      jacobian(0, axis) = pinhole.fx * (d.x() - centre.x() * d.z() / z) / z;
      jacobian(1, axis) = pinhole.fy * (d.y() - centre.y() * d.z() / z) / z;
    }
    // The ramp's width across an edge along `t`, metres on the marker: one pixel across the
    // edge's image, at most `limit`.
    auto ramp = [&](const Eigen::Vector2d& t, const Eigen::Vector2d& n, double limit) {
      const Eigen::Vector2d jt = jacobian * t;
      const double across = std::abs(Cross(jt.normalized(), jacobian * n));
      return across * limit > 1.0 ? 1.0 / across : limit;
    };
    auto add = [&](std::vector<float>* out, double albedo, const Eigen::Vector2d& m) {
      const Eigen::Vector3d p = T_world_marker * Eigen::Vector3d(m.x(), m.y(), 0.0);
      // OpenGL clamps vertex colours to 1: paper under more light than makes white read full
      // scale saturates, as the sensor would.
      const Eigen::Vector3d c = Shade(Eigen::Vector3d::Constant(albedo), p, normal);
      for (double v : {p.x(), p.y(), p.z(), c.x(), c.y(), c.z()}) {
        out->push_back(static_cast<float>(v));
      }
    };
    auto quad = [&](double albedo_ab, const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                    double albedo_cd, const Eigen::Vector2d& c, const Eigen::Vector2d& d) {
      add(&mesh->quads, albedo_ab, a);
      add(&mesh->quads, albedo_ab, b);
      add(&mesh->quads, albedo_cd, c);
      add(&mesh->quads, albedo_cd, d);
    };
    // The black square with a ramp from ink to paper one pixel wide across each edge, centred
    // on it, and the quiet zone around: the ramp gives each sample the share of ink a pixel
    // around it would hold, which the detector's subpixel edges read (without it, 2x2 samples
    // place a straight edge to the nearest half pixel: up to 0.25 px off).
    const Outline outline = OutlineOf(marker);
    const double h = outline.h, q = outline.q;
    const Eigen::Vector2d corner[4] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
    Eigen::Vector2d n[4];  // outward normal of edge k, from corner k to k + 1
    double w[4];
    for (int k = 0; k < 4; ++k) {
      const Eigen::Vector2d t = (corner[(k + 1) % 4] - corner[k]) / 2;
      n[k] = Eigen::Vector2d(t.y(), -t.x());
      w[k] = ramp(t, n[k], h);
    }
    Eigen::Vector2d inner[4], outer[4];
    for (int k = 0; k < 4; ++k) {
      const int j = (k + 3) % 4;  // the edge ending at corner k
      inner[k] = Offset(h * corner[k], n[j], -w[j] / 2, n[k], -w[k] / 2);
      outer[k] = Offset(h * corner[k], n[j], w[j] / 2, n[k], w[k] / 2);
    }
    for (int k = 0; k < 4; ++k) {
      const int l = (k + 1) % 4;
      quad(kPaperAlbedo, q * corner[k], q * corner[l], kPaperAlbedo, outer[l], outer[k]);
      quad(kPaperAlbedo, outer[k], outer[l], kInkAlbedo, inner[l], inner[k]);
    }
    quad(kInkAlbedo, inner[0], inner[1], kInkAlbedo, inner[2], inner[3]);

    // The white triangle over the square, its edges ramped the same way (at most its inradius,
    // so that the shrunk triangle stays a triangle).
    const Eigen::Vector2d* v = outline.triangle;
    const Eigen::Vector2d* tn = outline.triangle_normal;
    const double inradius = std::abs(Cross(v[1] - v[0], v[2] - v[0])) /
                            ((v[1] - v[0]).norm() + (v[2] - v[1]).norm() + (v[0] - v[2]).norm());
    double tw[3];
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector2d t(-tn[k].y(), tn[k].x());  // along the edge, either way
      tw[k] = ramp(t, tn[k], inradius);
    }
    Eigen::Vector2d tin[3], tout[3];
    for (int k = 0; k < 3; ++k) {
      const int j = (k + 2) % 3;
      tin[k] = Offset(v[k], tn[j], -tw[j] / 2, tn[k], -tw[k] / 2);
      tout[k] = Offset(v[k], tn[j], tw[j] / 2, tn[k], tw[k] / 2);
    }
    for (int k = 0; k < 3; ++k) {
      const int l = (k + 1) % 3;
      add(&mesh->triangles, kInkAlbedo, tout[k]);
      add(&mesh->triangles, kInkAlbedo, tout[l]);
      add(&mesh->triangles, kPaperAlbedo, tin[l]);
      add(&mesh->triangles, kInkAlbedo, tout[k]);
      add(&mesh->triangles, kPaperAlbedo, tin[l]);
      add(&mesh->triangles, kPaperAlbedo, tin[k]);
    }
    for (const auto& p : tin) add(&mesh->triangles, kPaperAlbedo, p);
  }
}

void GlScene::DrawMarkerMesh(const MarkerMesh& mesh) const {
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_COLOR_ARRAY);
  // Drawn on its surface's plane: the polygon offset wins the depth test without moving it; the
  // triangle, over the square, a little more.
  glEnable(GL_POLYGON_OFFSET_FILL);
  auto draw = [](const std::vector<float>& vertices, GLenum mode, float units) {
    if (vertices.empty()) return;
    glPolygonOffset(-1.0f, units);
    glVertexPointer(3, GL_FLOAT, 6 * sizeof(float), vertices.data());
    glColorPointer(3, GL_FLOAT, 6 * sizeof(float), vertices.data() + 3);
    glDrawArrays(mode, 0, static_cast<GLsizei>(vertices.size() / 6));
  };
  draw(mesh.quads, GL_QUADS, -4.0f);
  draw(mesh.triangles, GL_TRIANGLES, -8.0f);
  glDisable(GL_POLYGON_OFFSET_FILL);
  glDisableClientState(GL_COLOR_ARRAY);
  glDisableClientState(GL_VERTEX_ARRAY);
}

namespace {

// A convex polygon of at most kMaxCorners corners (a pixel's box clipped by a few half-planes).
struct Clipped {
  static constexpr int kMaxCorners = 12;
  Eigen::Vector2d corner[kMaxCorners];
  int n = 0;
  Clipped() {
    for (Eigen::Vector2d& c : corner) c.setZero();
  }

  // What lies on the side n . p <= offset (Sutherland-Hodgman against one line).
  Clipped Inside(const Eigen::Vector2d& normal, double offset) const {
    Clipped out;
    for (int i = 0; i < n; ++i) {
      const Eigen::Vector2d& a = corner[i];
      const Eigen::Vector2d& b = corner[(i + 1) % n];
      const double da = normal.dot(a) - offset, db = normal.dot(b) - offset;
      if (da <= 0) out.corner[out.n++] = a;
      if ((da < 0) != (db < 0) && da != db && out.n < kMaxCorners) {
        out.corner[out.n++] = a + (da / (da - db)) * (b - a);
      }
    }
    return out;
  }
  double Area() const {
    double twice = 0.0;
    for (int i = 0; i < n; ++i) twice += Cross(corner[i], corner[(i + 1) % n]);
    return std::abs(twice) / 2;
  }
};

// CoverMarkers works on tiles of the photo this many pixels a side, each row of one at once.
constexpr int kTile = 8;
using Lanes = Eigen::Array<double, kTile, 1>;

// A pixel's footprint on a marker (see CoverMarkersOf): w > 0 where its ray meets the marker's
// plane, its point (mx, my) there and its box's half-sides (half_ux, half_uy), (half_vx,
// half_vy), marker metres; for one pixel or a row of a tile.
template <typename T>
struct Footprint {
  T w, mx, my, half_ux, half_uy, half_vx, half_vy;
};

// The square's sides' outward normals (each side at distance h from the centre).
constexpr double kSquareSides[4][2] = {{0, -1}, {1, 0}, {0, 1}, {-1, 0}};

// An edge of the triangle: the inside is n . m <= offset.
struct HalfPlane {
  Eigen::Vector2d n;
  double offset;
};

// The share of ink in a pixel's box on the marker that lies across the square's edges
// (`across_square`) or the triangle's (`across_triangle`), else wholly inside them: centre m,
// half-sides half_u and half_v (marker metres); ink is the square of half-side h less the triangle
// within it.
double ClippedInkShare(const Eigen::Vector2d& m, const Eigen::Vector2d& half_u,
                       const Eigen::Vector2d& half_v, bool across_square, bool across_triangle,
                       double h, const HalfPlane (&triangle)[3]) {
  Clipped footprint;
  footprint.n = 4;
  footprint.corner[0] = m - half_u - half_v;
  footprint.corner[1] = m + half_u - half_v;
  footprint.corner[2] = m + half_u + half_v;
  footprint.corner[3] = m - half_u + half_v;
  const double area = footprint.Area();
  double square = area, inside_triangle = 0.0;
  if (across_square) {
    Clipped c = footprint;
    for (int k = 0; k < 4 && c.n > 0; ++k) {
      c = c.Inside(Eigen::Vector2d(kSquareSides[k][0], kSquareSides[k][1]), h);
    }
    square = c.Area();
  }
  if (across_triangle) {
    Clipped c = footprint;
    for (int k = 0; k < 3 && c.n > 0; ++k) c = c.Inside(triangle[k].n, triangle[k].offset);
    inside_triangle = c.Area();
  }
  return std::clamp((square - inside_triangle) / area, 0.0, 1.0);
}

}  // namespace

const cv::Mat& GlScene::PinholePointsFor(const CameraWarp& warp) {
  const camera::CameraModel& camera = warp.camera;
  for (const PinholePoints& p : pinhole_points_) {
    if (SameCamera(p.camera, camera)) return p.points;
  }
  cv::Mat points(camera.height, camera.width, CV_64FC2);
  const bool has_map = !warp.map1.empty();
  const markers::UndistortionGrid grid(camera, 4);
  for (int v = 0; v < camera.height; ++v) {
    cv::Vec2d* row = points.ptr<cv::Vec2d>(v);
    for (int u = 0; u < camera.width; ++u) {
      if (!has_map) {
        row[u] = {static_cast<double>(u), static_cast<double>(v)};
        continue;
      }
      const Eigen::Vector2d ray = grid.Lookup(Eigen::Vector2d(u, v));
      row[u] = {warp.pinhole.fx * ray.x() + warp.pinhole.cx,
                warp.pinhole.fy * ray.y() + warp.pinhole.cy};
    }
  }
  // Braces, not emplace_back's parentheses: clang 14 (the fuzz build) has no parenthesised
  // aggregate initialisation.
  pinhole_points_.push_back(PinholePoints{camera, std::move(points)});
  return pinhole_points_.back().points;
}

void GlScene::CoverMarkers(const Eigen::Isometry3d& T_world_camera, const CameraWarp& warp,
                           std::span<const RenderBody> bodies, cv::Mat& photo) {
  assert(options_.multisamples == 1 && warp.supersampling == 1);
  MakeCurrent();
  const Target& target = TargetFor(warp.pinhole.width, warp.pinhole.height);
  CoverMarkersOf(world_.markers, Eigen::Isometry3d::Identity(), T_world_camera, warp, target,
                 photo);
  for (const RenderBody& body : bodies) {
    CoverMarkersOf(body.markers, body.T_world_body, T_world_camera, warp, target, photo);
  }
}

void GlScene::CoverMarkersOf(std::span<const PlacedMarker> markers,
                             const Eigen::Isometry3d& T_world_frame,
                             const Eigen::Isometry3d& T_world_camera, const CameraWarp& warp,
                             const Target& target, cv::Mat& photo) {
  const camera::CameraModel& camera = warp.camera;
  const camera::CameraModel& pinhole = warp.pinhole;
  const Eigen::Isometry3d T_camera_world = T_world_camera.inverse();
  cv::Mat depth;
  std::vector<double> plane_depth;
  const cv::Mat& pinhole_points = PinholePointsFor(warp);
  for (const PlacedMarker& marker : markers) {
    const Eigen::Isometry3d T_world_marker = T_world_frame * marker.T_world_marker;
    const Eigen::Vector3d normal = -T_world_marker.linear().col(2);  // out of its surface
    if (normal.dot(T_world_camera.translation() - T_world_marker.translation()) <= 0.0) continue;
    const Eigen::Isometry3d T_camera_marker = T_camera_world * T_world_marker;
    const Outline outline = OutlineOf(marker);
    const double q = outline.q;
    // The pixels it may cover (the quiet zone through the lens, cut at the camera's plane).
    PlacedMarker placed = marker;
    placed.T_world_marker = T_world_marker;
    const std::vector<cv::Rect> region =
        MarkerRegions(T_world_camera, camera, pinhole, std::span(&placed, 1), {1, 0});
    if (region.empty()) continue;
    const cv::Rect& box = region.front();
    // Pinhole pixel (x, y, 1) to marker point (mx, my, 1) up to scale: the inverse of the
    // pinhole's view of the marker's plane.
    Eigen::Matrix3d plane;
    plane << T_camera_marker.linear().col(0), T_camera_marker.linear().col(1),
        T_camera_marker.translation();
    Eigen::Matrix3d K;
    K << pinhole.fx, 0, pinhole.cx, 0, pinhole.fy, pinhole.cy, 0, 0, 1;
    const Eigen::Matrix3d H = (K * plane).inverse();
    // Pinhole pixels per photo pixel at the marker's centre (the lens's Jacobian), which sizes
    // each pixel's box on the marker.
    const Eigen::Vector2d centre = camera.Project(T_camera_marker.translation());
    auto pinhole_at = [&](const Eigen::Vector2d& u) {
      const Eigen::Vector2d xy = camera.Undistort(u);
      return Eigen::Vector2d(pinhole.fx * xy.x() + pinhole.cx, pinhole.fy * xy.y() + pinhole.cy);
    };
    Eigen::Matrix2d lens;
    lens.col(0) =
        (pinhole_at(centre + Eigen::Vector2d(1, 0)) - pinhole_at(centre - Eigen::Vector2d(1, 0))) /
        2;
    lens.col(1) =
        (pinhole_at(centre + Eigen::Vector2d(0, 1)) - pinhole_at(centre - Eigen::Vector2d(0, 1))) /
        2;
    if (!lens.allFinite()) continue;

    // The depth the last view holds where it drew this marker: the plane's window depth, affine
    // in the pinhole's pixels (1 / z is), less the polygon offset. Anything nearer by more than
    // a few millimetres hides the marker there.
    const Eigen::Vector3d n_camera = T_camera_marker.linear().col(2);
    const double n_dot_c = n_camera.dot(T_camera_marker.translation());
    const double a = (kFar + kNear) / (kFar - kNear), b = -2.0 * kFar * kNear / (kFar - kNear);
    // Window depth 0.5 + 0.5 a + 0.5 b / z, where 1 / z = n . ((x - cx) / fx, (y - cy) / fy, 1)
    // / (n . c) for the plane's normal n and centre c.
    const double dx = 0.5 * b * n_camera.x() / pinhole.fx / n_dot_c;
    const double dy = 0.5 * b * n_camera.y() / pinhole.fy / n_dot_c;
    const double d0 = 0.5 + 0.5 * a +
                      0.5 * b *
                          (n_camera.z() - n_camera.x() * pinhole.cx / pinhole.fx -
                           n_camera.y() * pinhole.cy / pinhole.fy) /
                          n_dot_c;
    const double z_centre = T_camera_marker.translation().z();
    const double tolerance = 2 * std::max(std::abs(dx), std::abs(dy)) + 16.0 / (1 << 24) +
                             0.5 * std::abs(b) * 0.003 / (z_centre * z_centre);
    const cv::Rect reads = warp.PinholeRectFor(box);
    if (reads.width < 2 || reads.height < 2) continue;
    depth.create(reads.height, reads.width, CV_32F);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, target.framebuffer);
    glPixelStorei(GL_PACK_ROW_LENGTH, reads.width);
    glReadPixels(reads.x, reads.y, reads.width, reads.height, GL_DEPTH_COMPONENT, GL_FLOAT,
                 depth.ptr());
    glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
    // Whether the view shows the marker at the four pixels from (x0, y0) that the warp reads
    // (inside `reads` by its making), its plane's depth summed per column and row as
    // d0 + dx x + dy y.
    plane_depth.resize(reads.width);
    for (int c = 0; c < reads.width; ++c) plane_depth[c] = d0 + dx * (reads.x + c);
    auto shows_marker = [&](int x0, int y0) {
      const int c = std::clamp(x0 - reads.x, 0, reads.width - 2);
      const int r = std::clamp(y0 - reads.y, 0, reads.height - 2);
      for (int k = 0; k < 2; ++k) {
        const float* row = depth.ptr<float>(r + k);
        const double dy_y = dy * (reads.y + r + k);
        if (!(row[c] >= plane_depth[c] + dy_y - tolerance) ||
            !(row[c + 1] >= plane_depth[c + 1] + dy_y - tolerance)) {
          return false;
        }
      }
      return true;
    };

    // Paper's and ink's shade at the quiet zone's corners, interpolated across the marker as the
    // view's vertex colours are (clamped to full scale as OpenGL clamps them).
    Eigen::Vector3d paper[4], ink[4];
    for (int k = 0; k < 4; ++k) {
      const Eigen::Vector3d p =
          T_world_marker * Eigen::Vector3d(k % 2 ? q : -q, k / 2 ? q : -q, 0.0);
      paper[k] = Shade(Eigen::Vector3d::Constant(kPaperAlbedo), p, normal).cwiseMin(1.0);
      ink[k] = Shade(Eigen::Vector3d::Constant(kInkAlbedo), p, normal).cwiseMin(1.0);
    }
    HalfPlane triangle[3];
    for (int k = 0; k < 3; ++k) {
      triangle[k] = {outline.triangle_normal[k],
                     outline.triangle_normal[k].dot(outline.triangle[k])};
    }
    const bool has_map = !warp.map1.empty();
    const double h00 = H(0, 0), h01 = H(0, 1), h02 = H(0, 2), h10 = H(1, 0), h11 = H(1, 1),
                 h12 = H(1, 2), h20 = H(2, 0), h21 = H(2, 1), h22 = H(2, 2);
    const double h = outline.h;
    const int channels = photo.channels();
    // Where the warp reads a pixel in the view, (x, y) (its ray, not the maps' 1/32 px): its
    // point on the marker and its box there, half-sides half_u and half_v (marker metres) from
    // the view's Jacobian at the point and the lens's at the centre. For one pixel (double) or a
    // row of a tile (Lanes), each lane by the same operations as one pixel.
    auto footprint = [&]<typename T>(const T& x, const T& y, Footprint<T>* f) {
      f->w = h20 * x + h21 * y + h22;
      f->mx = (h00 * x + h01 * y + h02) / f->w;
      f->my = (h10 * x + h11 * y + h12) / f->w;
      const T a00 = (h00 - f->mx * h20) / f->w, a01 = (h01 - f->mx * h21) / f->w;
      const T a10 = (h10 - f->my * h20) / f->w, a11 = (h11 - f->my * h21) / f->w;
      f->half_ux = (a00 * lens(0, 0) + a01 * lens(1, 0)) / 2;
      f->half_uy = (a10 * lens(0, 0) + a11 * lens(1, 0)) / 2;
      f->half_vx = (a00 * lens(0, 1) + a01 * lens(1, 1)) / 2;
      f->half_vy = (a10 * lens(0, 1) + a11 * lens(1, 1)) / 2;
    };
    // The view's pixels farther than a few pixels from every edge of the square and the triangle
    // are plain paper or ink, which its warp reads well: tiles of the photo that hold no pixel
    // nearer are left as they are (a marker's pixels are mostly such).
    constexpr double kNearEdgePx = 9.0;  // the tile's half-diagonal, the box, the view's ramp
    auto near_an_edge = [&](const cv::Rect& tile) {
      const cv::Vec2d& middle =
          pinhole_points.at<cv::Vec2d>(tile.y + tile.height / 2, tile.x + tile.width / 2);
      Footprint<double> f;
      footprint(middle[0], middle[1], &f);
      if (!(f.w > 0.0)) return true;  // the ray misses the marker's plane
      const Eigen::Vector2d m(f.mx, f.my), half_u(f.half_ux, f.half_uy),
          half_v(f.half_vx, f.half_vy);
      auto far_from = [&](const Eigen::Vector2d& n, double offset) {
        const double metres_per_px = 2 * std::hypot(n.dot(half_u), n.dot(half_v));
        return std::abs(n.dot(m) - offset) > kNearEdgePx * metres_per_px;
      };
      for (const auto& n : kSquareSides) {
        if (!far_from(Eigen::Vector2d(n[0], n[1]), h)) return true;
      }
      for (const HalfPlane& edge : triangle) {
        if (!far_from(edge.n, edge.offset)) return true;
      }
      return false;
    };
    for (int ty = box.y; ty < box.y + box.height; ty += kTile) {
      for (int tx = box.x; tx < box.x + box.width; tx += kTile) {
        const cv::Rect tile = cv::Rect(tx, ty, kTile, kTile) & box;
        if (!near_an_edge(tile)) continue;
        for (int v = tile.y; v < tile.y + tile.height; ++v) {
          // The row's footprints at once (a short tile repeats its last pixel in the spare lanes).
          const cv::Vec2d* points = pinhole_points.ptr<cv::Vec2d>(v) + tile.x;
          Lanes x, y;
          for (int i = 0; i < kTile; ++i) {
            x[i] = points[std::min(i, tile.width - 1)][0];
            y[i] = points[std::min(i, tile.width - 1)][1];
          }
          Footprint<Lanes> f;
          footprint(x, y, &f);
          const Lanes reach_x = f.half_ux.abs() + f.half_vx.abs();
          const Lanes reach_y = f.half_uy.abs() + f.half_vy.abs();
          // How far each box lies beyond each edge of the triangle (its point m) and reaches
          // across it.
          Lanes past[3], across[3];
          for (int k = 0; k < 3; ++k) {
            const Eigen::Vector2d& n = triangle[k].n;
            past[k] = n.x() * f.mx + n.y() * f.my - triangle[k].offset;
            across[k] = (n.x() * f.half_ux + n.y() * f.half_uy).abs() +
                        (n.x() * f.half_vx + n.y() * f.half_vy).abs();
          }
          // The share of ink of each box that shows only the marker's paper and ink; -1 else.
          Lanes ink_share = Lanes::Constant(-1.0);
          const cv::Vec2s* first = has_map ? warp.map1.ptr<cv::Vec2s>(v) + tile.x : nullptr;
          for (int i = 0; i < tile.width; ++i) {
            if (!(f.w[i] > 0.0)) continue;  // the ray misses the marker's plane
            const double ax = std::abs(f.mx[i]), ay = std::abs(f.my[i]);
            if (std::max(ax, ay) >= q) continue;
            // Only pixels wholly on the paper and ink: the quiet zone's outer edge stays as drawn.
            if (ax + reach_x[i] > q || ay + reach_y[i] > q) continue;
            // The first of the view's pixels the warp reads.
            const int x0 = first ? first[i][0] : tile.x + i, y0 = first ? first[i][1] : v;
            if (!shows_marker(x0, y0)) continue;
            // Whether the box lies wholly inside (1), outside (0) or across (-1) the square and
            // the triangle: only boxes across an edge are clipped.
            const double out_x = ax - h, out_y = ay - h;
            const int in_square = out_x >= reach_x[i] || out_y >= reach_y[i]     ? 0
                                  : out_x <= -reach_x[i] && out_y <= -reach_y[i] ? 1
                                                                                 : -1;
            int in_triangle = in_square == 0 ? 0 : 1;
            for (int k = 0; k < 3 && in_triangle != 0; ++k) {
              if (past[k][i] >= across[k][i]) {
                in_triangle = 0;
              } else if (past[k][i] > -across[k][i]) {
                in_triangle = -1;
              }
            }
            ink_share[i] = in_square != -1 && in_triangle != -1
                               ? (in_square == 1 && in_triangle == 0 ? 1.0 : 0.0)
                               : ClippedInkShare(Eigen::Vector2d(f.mx[i], f.my[i]),
                                                 Eigen::Vector2d(f.half_ux[i], f.half_uy[i]),
                                                 Eigen::Vector2d(f.half_vx[i], f.half_vy[i]),
                                                 in_square == -1, in_triangle != 0, h, triangle);
          }
          // Paper and ink shaded as the view's vertices are, bilinearly across the quiet zone.
          const Lanes s = (f.mx / q + 1) / 2, t = (f.my / q + 1) / 2;
          const Lanes weight[4] = {(1 - s) * (1 - t), s * (1 - t), (1 - s) * t, s * t};
          std::uint8_t* out = photo.ptr<std::uint8_t>(v) + channels * tile.x;
          for (int c = 0; c < channels; ++c) {
            const int rgb = channels == 1 ? 0 : 2 - c;  // the photo is BGR
            Lanes value = Lanes::Zero();
            for (int k = 0; k < 4; ++k) {
              value += weight[k] * ((1.0 - ink_share) * paper[k][rgb] + ink_share * ink[k][rgb]);
            }
            for (int i = 0; i < tile.width; ++i) {
              if (ink_share[i] >= 0.0) {
                out[channels * i + c] = cv::saturate_cast<std::uint8_t>(255.0 * value[i]);
              }
            }
          }
        }
      }
    }
  }
}

void GlScene::DrawBody(const RenderBody& body) {
  const Eigen::Vector3d half = body.size_m / 2;
  // Five faces (no bottom), each as (normal axis, sign) in the body frame.
  const std::array<std::pair<int, double>, 5> faces = {
      {{0, 1.0}, {0, -1.0}, {1, 1.0}, {1, -1.0}, {2, 1.0}}};
  glBegin(GL_QUADS);
  for (const auto& [axis, sign] : faces) {
    const int u = (axis + 1) % 3, v = (axis + 2) % 3;
    for (const auto& [su, sv] : {std::pair{-1, -1}, {1, -1}, {1, 1}, {-1, 1}}) {
      Eigen::Vector3d p;
      p[axis] = sign * half[axis];
      p[u] = su * half[u];
      p[v] = sv * half[v];
      p.z() += half.z();  // the frame's origin is on the bottom face
      Eigen::Vector3d n = Eigen::Vector3d::Zero();
      n[axis] = sign;
      const Eigen::Vector3d q = body.T_world_body * p;
      Colour(Shade(body.colour_rgb, q, body.T_world_body.linear() * n));
      Vertex(q);
    }
  }
  glEnd();
}

const cv::Mat& GlScene::Render(const Eigen::Isometry3d& T_world_camera,
                               const camera::CameraModel& pinhole,
                               std::span<const RenderBody> bodies,
                               std::span<const cv::Rect> regions, Filtering filtering) {
  // Another renderer in this thread may have made its own context current since the last view.
  MakeCurrent();
  const int w = pinhole.width, h = pinhole.height;
  BakeVisiblePatches(T_world_camera, pinhole);
  Target& target = TargetFor(w, h);
  glBindFramebuffer(GL_FRAMEBUFFER,
                    target.msaa_framebuffer ? target.msaa_framebuffer : target.framebuffer);
  glViewport(0, 0, w, h);
  // Camera-frame points straight to clip space with OpenCV's pixel centres: NDC x = 2 (u + 0.5)
  // / w - 1. Image row v lands on framebuffer row v counted from the bottom, which glReadPixels
  // returns first, so the pixels read top row first with no flip.
  const double a = (kFar + kNear) / (kFar - kNear), b = -2.0 * kFar * kNear / (kFar - kNear);
  Eigen::Matrix4d projection;
  projection << 2 * pinhole.fx / w, 0, 2 * (pinhole.cx + 0.5) / w - 1, 0,  //
      0, 2 * pinhole.fy / h, 2 * (pinhole.cy + 0.5) / h - 1, 0,            //
      0, 0, a, b,                                                          //
      0, 0, 1, 0;
  glMatrixMode(GL_PROJECTION);
  glLoadMatrixd(projection.data());
  const Eigen::Matrix4d view = T_world_camera.inverse().matrix();
  glMatrixMode(GL_MODELVIEW);
  glLoadMatrixd(view.data());

  const double background = world_.lighting.background;
  glClearColor(static_cast<float>(background), static_cast<float>(background),
               static_cast<float>(background), 1.0f);
  glDisable(GL_CULL_FACE);
  glDisable(GL_LIGHTING);
  glShadeModel(GL_SMOOTH);
  glEnable(GL_DEPTH_TEST);
  // Half the cost of drawing the exterior is its depth test against the arena that hides it.
  const bool exterior_hidden = HidesTheExterior(T_world_camera.translation());
  const cv::Rect whole(0, 0, w, h);
  const std::span<const cv::Rect> drawn = regions.empty() ? std::span(&whole, 1) : regions;
  // The markers' ramps depend on the view: made for this one, the world's and the bodies'.
  marker_mesh_.quads.clear();
  marker_mesh_.triangles.clear();
  AppendMarkers(world_.markers, Eigen::Isometry3d::Identity(), T_world_camera, pinhole,
                &marker_mesh_);
  for (const RenderBody& body : bodies) {
    AppendMarkers(body.markers, body.T_world_body, T_world_camera, pinhole, &marker_mesh_);
  }
  if (filtering == Filtering::kNearestMipmap) glBindSampler(0, nearest_mipmap_sampler_);
  // The scissor keeps llvmpipe from shading (and clearing) anything outside the rectangle.
  // Clearing the whole view is llvmpipe's cheap clear, done per tile as it draws; a scissored
  // glClear draws a quad over the rectangle, which cost a fifth as much as drawing the scene
  // there. A one-sample target's rectangles are cleared by glClearTexSubImage instead (a fill
  // of the texture's memory), all before the first draw, which would otherwise be flushed by
  // the next clear.
  const bool clear_by_scissor = !regions.empty() && target.msaa_framebuffer != 0;
  if (regions.empty()) {
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  } else if (!clear_by_scissor) {
    const float colour[4] = {static_cast<float>(background), static_cast<float>(background),
                             static_cast<float>(background), 1.0f};
    const float far = 1.0f;
    for (const cv::Rect& r : drawn) {
      glClearTexSubImage(target.colour, 0, r.x, r.y, 0, r.width, r.height, 1, GL_RGBA, GL_FLOAT,
                         colour);
      glClearTexSubImage(target.depth, 0, r.x, r.y, 0, r.width, r.height, 1, GL_DEPTH_COMPONENT,
                         GL_FLOAT, &far);
    }
  }
  glEnable(GL_SCISSOR_TEST);
  for (const cv::Rect& region : drawn) {
    assert((region & whole) == region);
    glScissor(region.x, region.y, region.width, region.height);
    if (clear_by_scissor) glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glDepthFunc(GL_LESS);  // see BuildStaticScene
    DrawMarkerMesh(marker_mesh_);
    glCallList(static_list_);
    glDepthFunc(GL_LEQUAL);
    for (const RenderBody& body : bodies) DrawBody(body);
    if (!exterior_hidden) glCallList(exterior_list_);
  }
  glDisable(GL_SCISSOR_TEST);
  glBindSampler(0, 0);
  if (target.msaa_framebuffer) {
    // Resolve: each pixel the mean of its samples.
    glBindFramebuffer(GL_READ_FRAMEBUFFER, target.msaa_framebuffer);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, target.framebuffer);
    for (const cv::Rect& r : drawn) {
      glBlitFramebuffer(r.x, r.y, r.x + r.width, r.y + r.height, r.x, r.y, r.x + r.width,
                        r.y + r.height, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    }
  }
  glBindFramebuffer(GL_READ_FRAMEBUFFER, target.framebuffer);
  // Grey scenes have R = G = B: the red channel (a grey target's only one) is the grey image.
  glPixelStorei(GL_PACK_ROW_LENGTH, w);
  for (const cv::Rect& r : drawn) {
    glReadPixels(r.x, r.y, r.width, r.height, options_.colour ? GL_BGR : GL_RED, GL_UNSIGNED_BYTE,
                 target.pixels.ptr(r.y, r.x));
  }
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  return target.pixels;
}

}  // namespace otslam::sim
