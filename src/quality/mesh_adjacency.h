// Vertex-to-corner adjacency of a triangle mesh, and the walk over vertex
// stars built on it that finds every undirected edge (with the faces using
// it and their directions) and every vertex's number of face fans.
//
// This replaces a global sort of 3F edge keys: each edge is found at its
// smaller endpoint by sorting that vertex's few neighbours, which is linear
// in practice, cache friendly, and needs 4 bytes per corner.
#pragma once
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "mesh/flat_mesh.h"

namespace ninety {

// The corners (3 * face + k) at vertex v are
// corners[offsets[v]] .. corners[offsets[v + 1] - 1], in increasing order.
struct VertexCorners {
  std::vector<uint32_t> offsets;  // num_vertices + 1
  std::vector<uint32_t> corners;  // 3 * num_faces
};

// Requires every face index to be in [0, num_vertices): throws
// std::invalid_argument otherwise, and when 3 * num_faces exceeds 2^32 - 1.
VertexCorners build_vertex_corners(const FlatMesh& mesh);

// One face's use of an edge (u, v), u < v.
struct EdgeUse {
  uint32_t face;
  bool forward;  // the face walks the edge from u to v (else from v to u)
};

// For every vertex u (in increasing order):
//   on_edge(u, v, uses, count) for each edge (u, v) with v > u, the uses
//     sorted by face; count is 1 on a boundary, 2 inside a manifold, more
//     on a non-manifold edge;
//   on_vertex(u, fans) with the number of fans around u: groups of its
//     faces connected through edges at u (0 for an isolated vertex; 1 for a
//     manifold vertex, open or closed; more when the star is pinched).
// Faces that repeat a vertex contribute no edge from that vertex to itself.
// walk_vertex_stars_in(..., begin, end, ...) walks only vertices begin..end-1:
// ranges are independent, so disjoint ones may be walked in parallel.
template <class OnEdge, class OnVertex>
void walk_vertex_stars_in(const FlatMesh& mesh, const VertexCorners& adjacency, std::size_t begin_vertex,
                          std::size_t end_vertex, OnEdge&& on_edge, OnVertex&& on_vertex) {
  struct Spoke {  // the face `local` at u touches neighbour `w` through one edge
    int32_t w;
    uint32_t face;
    uint32_t local;
    bool forward;
  };
  std::vector<Spoke> spokes;
  std::vector<uint32_t> parent;  // union-find over u's faces, for the fans
  std::vector<EdgeUse> uses;
  auto find = [&](uint32_t i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  };
  const int32_t* faces = mesh.faces.data();
  for (std::size_t ui = begin_vertex; ui < end_vertex; ++ui) {
    const int32_t u = static_cast<int32_t>(ui);
    const uint32_t begin = adjacency.offsets[ui], end = adjacency.offsets[ui + 1];
    spokes.clear();
    for (uint32_t i = begin; i < end; ++i) {
      const uint32_t corner = adjacency.corners[i];
      const uint32_t face = corner / 3, k = corner % 3;
      const int32_t next = faces[3 * face + (k + 1) % 3];
      const int32_t prev = faces[3 * face + (k + 2) % 3];
      const uint32_t local = i - begin;
      // Edge u->next runs from u; edge prev->u runs into u.
      if (next != u) spokes.push_back({next, face, local, u < next});
      if (prev != u) spokes.push_back({prev, face, local, prev < u});
    }
    // Stars are small (about 12 spokes), where insertion sort beats std::sort.
    auto less = [](const Spoke& a, const Spoke& b) {
      return a.w != b.w ? a.w < b.w : a.face < b.face;
    };
    if (spokes.size() <= 32) {
      for (std::size_t i = 1; i < spokes.size(); ++i)
        for (std::size_t j = i; j > 0 && less(spokes[j], spokes[j - 1]); --j)
          std::swap(spokes[j], spokes[j - 1]);
    } else {
      std::sort(spokes.begin(), spokes.end(), less);
    }

    parent.resize(end - begin);
    for (uint32_t i = 0; i < parent.size(); ++i) parent[i] = i;
    std::size_t fans = parent.size();
    for (std::size_t g = 0; g < spokes.size();) {
      std::size_t h = g + 1;
      while (h < spokes.size() && spokes[h].w == spokes[g].w) ++h;
      // Faces sharing the edge (u, w) belong to the same fan.
      for (std::size_t i = g + 1; i < h; ++i) {
        const uint32_t a = find(spokes[g].local), b = find(spokes[i].local);
        if (a != b) parent[a] = b, --fans;
      }
      if (spokes[g].w > u) {
        uses.clear();
        for (std::size_t i = g; i < h; ++i) uses.push_back({spokes[i].face, spokes[i].forward});
        on_edge(u, spokes[g].w, uses.data(), uses.size());
      }
      g = h;
    }
    on_vertex(u, fans);
  }
}

template <class OnEdge, class OnVertex>
void walk_vertex_stars(const FlatMesh& mesh, const VertexCorners& adjacency, OnEdge&& on_edge,
                       OnVertex&& on_vertex) {
  walk_vertex_stars_in(mesh, adjacency, 0, mesh.num_vertices(), on_edge, on_vertex);
}

}  // namespace ninety
