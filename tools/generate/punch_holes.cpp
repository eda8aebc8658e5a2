// Random blobs of faces removed (see punch_holes.h).
#include "generate/punch_holes.h"

#include <algorithm>
#include <vector>

#include "generate/edge_index.h"
#include "generate/rng.h"

namespace ninety::generate {

void punch_holes(FlatMesh& mesh, int holes, int max_faces, uint64_t seed) {
  const std::size_t m = mesh.num_faces();
  if (holes <= 0 || m == 0) return;
  // The faces on each edge, to grow a blob across edges.
  const EdgeIndex edges(mesh.faces, mesh.num_vertices());
  std::vector<uint32_t> start(edges.num_edges() + 1, 0), on_edge;
  std::vector<int32_t> edge_of(3 * m);
  for (std::size_t c = 0; c < 3 * m; ++c) {
    const std::size_t f = c / 3;
    edge_of[c] = edges.id(mesh.faces[c], mesh.faces[3 * f + (c + 1) % 3]);
    ++start[static_cast<std::size_t>(edge_of[c]) + 1];
  }
  for (std::size_t e = 0; e < edges.num_edges(); ++e) start[e + 1] += start[e];
  on_edge.resize(3 * m);
  {
    std::vector<uint32_t> fill(start.begin(), start.end() - 1);
    for (std::size_t c = 0; c < 3 * m; ++c) on_edge[fill[static_cast<std::size_t>(edge_of[c])]++] = static_cast<uint32_t>(c / 3);
  }
  Rng rng(seed);
  std::vector<uint8_t> removed(m, 0);
  std::vector<uint32_t> front;
  for (int h = 0; h < holes; ++h) {
    const auto size = static_cast<int>(1 + rng.below(static_cast<uint64_t>(std::max(1, max_faces))));
    front.assign(1, static_cast<uint32_t>(rng.below(m)));
    for (int taken = 0; taken < size && !front.empty();) {
      const std::size_t pick = rng.below(front.size());
      const uint32_t f = front[pick];
      front[pick] = front.back();
      front.pop_back();
      if (removed[f]) continue;
      removed[f] = 1;
      ++taken;
      for (int k = 0; k < 3; ++k) {
        const auto e = static_cast<std::size_t>(edge_of[3 * f + k]);
        for (uint32_t i = start[e]; i < start[e + 1]; ++i)
          if (!removed[on_edge[i]]) front.push_back(on_edge[i]);
      }
    }
  }
  if (std::count(removed.begin(), removed.end(), uint8_t{1}) == static_cast<std::ptrdiff_t>(m)) removed[0] = 0;

  FlatMesh out;
  std::vector<int32_t> index(mesh.num_vertices(), -1);
  for (std::size_t f = 0; f < m; ++f)
    if (!removed[f])
      for (int k = 0; k < 3; ++k) index[static_cast<std::size_t>(mesh.faces[3 * f + k])] = 0;
  for (std::size_t v = 0; v < mesh.num_vertices(); ++v)
    if (index[v] == 0) {
      index[v] = static_cast<int32_t>(out.num_vertices());
      out.add_vertex(mesh.x[v], mesh.y[v], mesh.z[v]);
    }
  for (std::size_t f = 0; f < m; ++f)
    if (!removed[f])
      out.add_face(index[static_cast<std::size_t>(mesh.faces[3 * f])], index[static_cast<std::size_t>(mesh.faces[3 * f + 1])],
                   index[static_cast<std::size_t>(mesh.faces[3 * f + 2])]);
  mesh = std::move(out);
}

}  // namespace ninety::generate
