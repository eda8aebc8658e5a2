// Convex polyhedra from their faces' vertex sets; see machined_parts.h.
#include "generate/machined_parts.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "mesh/degrees.h"
#include "mesh/vec3.h"

namespace ninety::generate {
namespace {

// A convex polyhedron centred on the origin: each face's vertices (any
// order) sorted counter-clockwise seen from outside, then split as a fan.
FlatMesh convex_polyhedron(const std::vector<Vec3>& points, const std::vector<std::vector<int32_t>>& faces) {
  FlatMesh mesh;
  for (const Vec3& p : points) mesh.add_vertex(p.x, p.y, p.z);
  for (std::vector<int32_t> face : faces) {
    Vec3 centre{0, 0, 0};
    for (int32_t v : face) centre = centre + points[static_cast<std::size_t>(v)];
    centre = (1.0 / static_cast<double>(face.size())) * centre;
    const Vec3 n = normalized(centre);  // outward: the polyhedron is convex about the origin
    const Vec3 u = normalized(points[static_cast<std::size_t>(face[0])] - centre), w = cross(n, u);
    auto turn = [&](int32_t v) {
      const Vec3 d = points[static_cast<std::size_t>(v)] - centre;
      return std::atan2(dot(d, w), dot(d, u));
    };
    std::sort(face.begin(), face.end(), [&](int32_t a, int32_t b) { return turn(a) < turn(b); });
    for (std::size_t i = 1; i + 1 < face.size(); ++i) mesh.add_face(face[0], face[i], face[i + 1]);
  }
  return mesh;
}

}  // namespace

// A prism of height 2 over the convex polygon `outline` (in the plane z = 0,
// counter-clockwise, around the origin), with flat caps.
FlatMesh prism(const std::vector<std::array<double, 2>>& outline) {
  const auto n = static_cast<int32_t>(outline.size());
  std::vector<Vec3> points;
  for (const auto& p : outline) {
    points.push_back({p[0], p[1], -1.0});
    points.push_back({p[0], p[1], 1.0});
  }
  std::vector<std::vector<int32_t>> faces(2);
  for (int32_t i = 0; i < n; ++i) {
    faces[0].push_back(2 * i);
    faces[1].push_back(2 * i + 1);
    const int32_t j = (i + 1) % n;
    faces.push_back({2 * i, 2 * j, 2 * j + 1, 2 * i + 1});
  }
  return convex_polyhedron(points, faces);
}

FlatMesh bevelled_box(double bevel) {
  if (!(bevel > 0.0 && bevel < 1.0)) throw std::invalid_argument("bevelled_box: bevel must be in (0, 1)");
  const double in = 1.0 - bevel;
  return prism({{1, -in}, {1, in}, {in, 1}, {-in, 1}, {-1, in}, {-1, -in}, {-in, -1}, {in, -1}});
}

FlatMesh capped_cylinder(int sides) {
  if (sides < 3) throw std::invalid_argument("capped_cylinder: at least 3 sides");
  std::vector<std::array<double, 2>> outline;
  for (int i = 0; i < sides; ++i) outline.push_back({std::cos(2.0 * kPi * i / sides), std::sin(2.0 * kPi * i / sides)});
  return prism(outline);
}

}  // namespace ninety::generate
