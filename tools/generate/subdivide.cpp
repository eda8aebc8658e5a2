// Midpoint (1-to-4) subdivision; see subdivide.h.
#include "generate/subdivide.h"

#include <cstdint>
#include <limits>
#include <stdexcept>

#include "generate/edge_index.h"

namespace ninety::generate {

namespace {

FlatMesh subdivide_once(const FlatMesh& in) {
  const EdgeIndex edges(in.faces, in.num_vertices());
  const std::size_t nv = in.num_vertices(), ne = edges.num_edges(), nf = in.num_faces();
  if (nv + ne > static_cast<std::size_t>(std::numeric_limits<int32_t>::max()) ||
      4 * nf > static_cast<std::size_t>(std::numeric_limits<int32_t>::max()))
    throw std::length_error("subdivide_midpoint: result exceeds 32-bit indices");
  FlatMesh out;
  out.x.reserve(nv + ne);
  out.y.reserve(nv + ne);
  out.z.reserve(nv + ne);
  out.x.assign(in.x.begin(), in.x.end());
  out.y.assign(in.y.begin(), in.y.end());
  out.z.assign(in.z.begin(), in.z.end());
  for (std::size_t a = 0; a < nv; ++a) {
    for (std::size_t e = edges.first_edge(a); e < edges.first_edge(a + 1); ++e) {
      const auto b = static_cast<std::size_t>(edges.larger(e));
      out.add_vertex(0.5 * (in.x[a] + in.x[b]), 0.5 * (in.y[a] + in.y[b]), 0.5 * (in.z[a] + in.z[b]));
    }
  }
  out.faces.reserve(12 * nf);
  const auto base = static_cast<int32_t>(nv);
  for (std::size_t f = 0; f < nf; ++f) {
    const int32_t a = in.faces[3 * f], b = in.faces[3 * f + 1], c = in.faces[3 * f + 2];
    const int32_t eab = edges.id(a, b), ebc = edges.id(b, c), eca = edges.id(c, a);
    if (eab < 0 || ebc < 0 || eca < 0)
      throw std::invalid_argument("subdivide_midpoint: face with a repeated vertex");
    const int32_t ab = base + eab, bc = base + ebc, ca = base + eca;
    out.add_face(a, ab, ca);
    out.add_face(ab, b, bc);
    out.add_face(ca, bc, c);
    out.add_face(ab, bc, ca);
  }
  return out;
}

}  // namespace

FlatMesh subdivide_midpoint(const FlatMesh& mesh, int levels) {
  if (levels < 0) throw std::invalid_argument("subdivide_midpoint: levels must be >= 0");
  if (mesh.faces.size() % 3 != 0 || mesh.y.size() != mesh.x.size() || mesh.z.size() != mesh.x.size())
    throw std::invalid_argument("subdivide_midpoint: malformed mesh arrays");
  FlatMesh current = mesh;
  for (int level = 0; level < levels; ++level) current = subdivide_once(current);
  return current;
}

}  // namespace ninety::generate
