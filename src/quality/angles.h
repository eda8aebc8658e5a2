// Corner angles of triangles, in degrees, and the obtuseness tests they feed.
// Angles come from atan2(|cross|, dot), which stays accurate for angles near
// 0 and 180 degrees where acos(dot / lengths) loses half its digits.
//
// Two sets: the Eigen ones below read input and output meshes (the contract
// check, the statistics); the Vec3 ones at the end are the predicates the
// kernels and the learned features test working triangles with.
#pragma once
#include <Eigen/Core>
#include <array>
#include <cstddef>

#include "mesh/flat_mesh.h"
#include "mesh/vec3.h"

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

// cos of an angle in degrees, exactly 0 at 90 (so a right angle is not obtuse).
double cos_degrees(double degrees);
// A triangle's angles in degrees, robust (atan2 of |cross| and dot).
void triangle_angles(Vec3 a, Vec3 b, Vec3 c, double out[3]);
// True when some angle of (a, b, c) exceeds max_angle (exact cosine test).
bool is_bad_triangle(Vec3 a, Vec3 b, Vec3 c, double cos_max);

}  // namespace ninety
