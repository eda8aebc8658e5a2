#include "mesh/feature_edges.h"

#include <algorithm>
#include <cmath>

#include "mesh/degrees.h"
#include "mesh/vec3.h"

namespace ninety {

std::vector<std::pair<int32_t, int32_t>> feature_edges(const CornerMesh& mesh, double feature_angle) {
  std::vector<std::pair<int32_t, int32_t>> edges;
  if (!(feature_angle < 180.0)) return edges;
  // n0 . n1 < cos(angle) |n0| |n1|, compared squared with the sign kept, so
  // no square root per edge.
  const double c = std::cos(feature_angle * kRadiansPerDegree);
  const double c2 = c * std::abs(c);
  for (int32_t corner = 0; corner < static_cast<int32_t>(mesh.V.size()); ++corner) {
    const int32_t o = mesh.O[corner];
    if (o < corner || mesh.V[corner] < 0) continue;  // each interior edge once, live faces only
    const Vec3 n0 = area_normal(mesh, CornerMesh::face_of(corner)), n1 = area_normal(mesh, CornerMesh::face_of(o));
    const double d = dot(n0, n1);
    if (d * std::abs(d) < c2 * norm2(n0) * norm2(n1))
      edges.emplace_back(mesh.V[CornerMesh::next(corner)], mesh.V[CornerMesh::prev(corner)]);
  }
  return edges;
}

FeatureSummary keep_feature_edges(CornerMesh& mesh, double feature_angle) {
  FeatureSummary found;
  const auto edges = feature_edges(mesh, feature_angle);
  found.edges = static_cast<int64_t>(edges.size());
  if (edges.empty()) return found;
  if (mesh.pinned.empty()) mesh.pinned.assign(static_cast<std::size_t>(mesh.vertex_slots()), 0);
  std::vector<int32_t> ends;
  ends.reserve(2 * edges.size());
  mesh.kept_edges.reserve(mesh.kept_edges.size() + edges.size());
  for (const auto& [a, b] : edges) {
    ends.insert(ends.end(), {a, b});
    mesh.kept_edges.push_back(CornerMesh::edge_key(a, b));
  }
  std::sort(mesh.kept_edges.begin(), mesh.kept_edges.end());
  std::sort(ends.begin(), ends.end());
  ends.erase(std::unique(ends.begin(), ends.end()), ends.end());
  found.vertices = static_cast<int64_t>(ends.size());
  for (int32_t v : ends) {
    uint8_t& flag = mesh.pinned[static_cast<std::size_t>(v)];
    if (flag == 0) flag = CornerMesh::kPinnedOnFeature;
  }
  return found;
}

}  // namespace ninety
