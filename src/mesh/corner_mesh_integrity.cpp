// Corner-table invariants (see corner_mesh_integrity.h).
#include "mesh/corner_mesh_integrity.h"

#include <vector>

namespace ninety {

std::string check_corner_mesh(const CornerMesh& m) {
  auto at = [](const char* what, int32_t i) { return std::string(what) + " " + std::to_string(i) + ": "; };
  std::vector<int32_t> fan_size(static_cast<std::size_t>(m.vertex_slots()), 0);
  for (int32_t t = 0; t < m.face_slots(); ++t) {
    if (!m.face_alive(t)) continue;
    for (int k = 0; k < 3; ++k) {
      const int32_t c = 3 * t + k, v = m.V[c];
      if (v < 0 || v >= m.vertex_slots() || !m.vertex_alive(v)) return at("corner", c) + "dead or invalid vertex";
      ++fan_size[v];
      if (v == m.V[CornerMesh::next(c)]) return at("face", t) + "repeats a vertex";
      const int32_t o = m.O[c];
      if (o < 0) continue;
      if (o >= static_cast<int32_t>(m.O.size()) || !m.face_alive(CornerMesh::face_of(o)))
        return at("corner", c) + "opposite corner is dead";
      if (m.O[o] != c) return at("corner", c) + "opposite corners are not mutual";
      if (m.V[CornerMesh::next(c)] != m.V[CornerMesh::prev(o)] || m.V[CornerMesh::prev(c)] != m.V[CornerMesh::next(o)])
        return at("corner", c) + "opposite corner does not face the same edge reversed";
    }
  }
  std::vector<int32_t> ring;
  for (int32_t v = 0; v < m.vertex_slots(); ++v) {
    if (!m.vertex_alive(v)) continue;
    const int32_t c = m.vertex_corner[v];
    if (c >= static_cast<int32_t>(m.V.size()) || m.V[c] != v) return at("vertex", v) + "its corner is not at it";
    m.corners_around(v, ring);
    // One fan holding all of the vertex's triangles: a manifold vertex.
    if (static_cast<int32_t>(ring.size()) != fan_size[v]) return at("vertex", v) + "its triangles form more than one fan";
  }
  return "";
}

}  // namespace ninety
