// Corner angles via atan2(|cross|, dot).
#include "quality/angles.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "mesh/degrees.h"

namespace ninety {

double corner_angle_deg(const Eigen::Vector3d& corner, const Eigen::Vector3d& a,
                        const Eigen::Vector3d& b) {
  const Eigen::Vector3d u = a - corner, v = b - corner;
  // atan2(0, 0) is 0, so a collapsed edge gives angle 0 rather than NaN.
  return std::atan2(u.cross(v).norm(), u.dot(v)) * kDegreesPerRadian;
}

std::array<double, 3> triangle_angles(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                      const Eigen::Vector3d& c) {
  return {corner_angle_deg(a, b, c), corner_angle_deg(b, c, a), corner_angle_deg(c, a, b)};
}

std::array<double, 3> triangle_angles(const FlatMesh& mesh, std::size_t face) {
  auto position = [&](int32_t v) {
    const std::size_t i = static_cast<std::size_t>(v);
    return Eigen::Vector3d(mesh.x[i], mesh.y[i], mesh.z[i]);
  };
  return triangle_angles(position(mesh.faces[3 * face]), position(mesh.faces[3 * face + 1]),
                         position(mesh.faces[3 * face + 2]));
}

bool is_obtuse(double angle_deg, double max_angle_deg) {
  return angle_deg > max_angle_deg + kAngleToleranceDeg;
}

bool is_obtuse(const std::array<double, 3>& angles_deg, double max_angle_deg) {
  return is_obtuse(std::max({angles_deg[0], angles_deg[1], angles_deg[2]}), max_angle_deg);
}

double cos_degrees(double degrees) { return degrees == 90.0 ? 0.0 : std::cos(degrees * kRadiansPerDegree); }

void triangle_angles(Vec3 a, Vec3 b, Vec3 c, double out[3]) {
  const Vec3 p[3] = {a, b, c};
  for (int k = 0; k < 3; ++k) {
    Vec3 u = p[(k + 1) % 3] - p[k], v = p[(k + 2) % 3] - p[k];
    out[k] = std::atan2(norm(cross(u, v)), dot(u, v)) / kRadiansPerDegree;
  }
}

bool is_bad_triangle(Vec3 a, Vec3 b, Vec3 c, double cos_max) {
  const Vec3 p[3] = {a, b, c};
  for (int k = 0; k < 3; ++k) {
    Vec3 u = p[(k + 1) % 3] - p[k], v = p[(k + 2) % 3] - p[k];
    if (dot(u, v) < cos_max * std::sqrt(norm2(u) * norm2(v))) return true;
  }
  return false;
}

}  // namespace ninety
