// Corner angles of triangles, in degrees, and the obtuseness test they feed.
// Angles come from atan2(|cross|, dot), which stays accurate for angles near
// 0 and 180 degrees where acos(dot / lengths) loses half its digits.
#pragma once
#include <Eigen/Core>
#include <array>
#include <cstddef>

#include "mesh/flat_mesh.h"

namespace ninety {

// The angle at `corner` between the edges to `a` and `b`, in [0, 180].
// Zero when either edge has zero length.
double corner_angle_deg(const Eigen::Vector3d& corner, const Eigen::Vector3d& a,
                        const Eigen::Vector3d& b);

// The three corner angles of triangle (a, b, c): at a, at b, at c.
std::array<double, 3> triangle_angles(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                      const Eigen::Vector3d& c);

// The corner angles of face `face` of `mesh`, in the face's vertex order.
std::array<double, 3> triangle_angles(const FlatMesh& mesh, std::size_t face);

// Slack for angle comparisons: a right triangle computed in floating point
// can come out at 90 + 1e-14 degrees, and that is not obtuse.
constexpr double kAngleToleranceDeg = 1e-9;

// True when an angle exceeds max_angle_deg (beyond kAngleToleranceDeg).
bool is_obtuse(double angle_deg, double max_angle_deg = 90.0);

// True when the triangle's largest angle exceeds max_angle_deg.
bool is_obtuse(const std::array<double, 3>& angles_deg, double max_angle_deg = 90.0);

}  // namespace ninety
