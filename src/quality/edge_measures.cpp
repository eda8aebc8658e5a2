#include "quality/edge_measures.h"

#include <algorithm>
#include <cmath>

#include "mesh/degrees.h"
#include "mesh/vec3.h"
#include "quality/angles.h"

namespace ninety {

EdgeMeasures measure_interior_edges(const CornerMesh& mesh, double tolerance) {
  EdgeMeasures m;
  auto angle_at = [&](int32_t c) {
    double a[3];
    const int32_t t = CornerMesh::face_of(c);
    triangle_angles(position(mesh, mesh.V[3 * t]), position(mesh, mesh.V[3 * t + 1]), position(mesh, mesh.V[3 * t + 2]), a);
    return a[c % 3];
  };
  auto normal_of = [&](int32_t t) { return normalized(area_normal(mesh, t)); };
  for (int32_t c = 0; c < static_cast<int32_t>(mesh.V.size()); ++c) {
    const int32_t o = mesh.O[c];
    if (o < c || mesh.V[c] < 0) continue;  // each interior edge once
    ++m.interior_edges;
    const double sum = angle_at(c) + angle_at(o);
    m.max_opposite_angle_sum = std::max(m.max_opposite_angle_sum, sum);
    if (sum > 180.0 + tolerance) ++m.non_delaunay_edges;
    const double d = std::clamp(dot(normal_of(CornerMesh::face_of(c)), normal_of(CornerMesh::face_of(o))), -1.0, 1.0);
    m.max_turn = std::max(m.max_turn, std::acos(d) * kDegreesPerRadian);
  }
  return m;
}

}  // namespace ninety
