#include "sim/lighting.h"

#include <algorithm>
#include <cmath>

namespace otslam::sim {
namespace {

double SpotIrradiance(const Light& spot, const Eigen::Vector3d& point,
                      const Eigen::Vector3d& normal) {
  const Eigen::Vector3d to_point = point - spot.position;
  const double distance2 = std::max(to_point.squaredNorm(), 1e-6);
  const Eigen::Vector3d ray = to_point / std::sqrt(distance2);
  const double off_axis = std::acos(std::clamp(ray.dot(spot.direction), -1.0, 1.0));
  double cone = 1.0;
  if (off_axis > spot.cone_half_angle_rad) {
    if (spot.softness_rad <= 0.0) return 0.0;
    const double s = std::min((off_axis - spot.cone_half_angle_rad) / spot.softness_rad, 1.0);
    cone = 1.0 - s * s * (3.0 - 2.0 * s);  // smoothstep fall-off at the cone's edge
  }
  return spot.intensity * cone * std::max(0.0, -ray.dot(normal)) / distance2;
}

}  // namespace

double Irradiance(const Lighting& lighting, const Eigen::Vector3d& point,
                  const Eigen::Vector3d& normal) {
  double e = lighting.ambient;
  for (const Light& light : lighting.lights) {
    if (light.kind == Light::Kind::kDirectional) {
      e += light.intensity * std::max(0.0, -light.direction.dot(normal));
    } else {
      e += SpotIrradiance(light, point, normal);
    }
  }
  return e * lighting.gradient.GainAt(point.head<2>());
}

}  // namespace otslam::sim
