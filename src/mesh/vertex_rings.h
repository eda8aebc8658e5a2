// The k-ring walk: the vertices within k edges of some seed vertices, found
// breadth first. Patch selection (engine/patch_selection.cpp), the shake,
// the joint move's movable vertices, the valence transfer's region and the
// assisted relocation's watched faces all walk their reach with it.
#pragma once
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "mesh/corner_mesh.h"

namespace ninety {

// Where a walk steps from vertex u. Both: to both other vertices of every
// triangle at u, i.e. all of u's neighbours. NextOnly: to the next vertex of
// each corner at u; that is every neighbour of an interior vertex but one
// boundary neighbour fewer of a boundary vertex. The shake and the joint
// move have always walked NextOnly, and their outputs depend on it.
enum class RingSteps { Both, NextOnly };

// Appends to `out`, which holds the seeds (distinct), the vertices up to
// `rings` edges from them, ring by ring; within a ring in the order first
// reached (the ring before's order, corners_around's order, a corner's next
// vertex before its previous one). A vertex w is listed, and walked on from,
// when fresh(w) says so; fresh must say no for every vertex already listed
// (it marks w as seen, or searches `out`). `corners` is scratch.
template <class Fresh>
void walk_rings(const CornerMesh& mesh, std::vector<int32_t>& out, int rings, RingSteps steps,
                std::vector<int32_t>& corners, Fresh&& fresh) {
  std::size_t begin = 0;
  for (int r = 0; r < rings; ++r) {
    const std::size_t end = out.size();
    for (std::size_t i = begin; i < end; ++i) {
      mesh.corners_around(out[i], corners);
      for (int32_t c : corners) {
        if (const int32_t w = mesh.V[CornerMesh::next(c)]; fresh(w)) out.push_back(w);
        if (steps == RingSteps::NextOnly) continue;
        if (const int32_t w = mesh.V[CornerMesh::prev(c)]; fresh(w)) out.push_back(w);
      }
    }
    begin = end;
  }
}

// walk_rings where a vertex is fresh when it is not in `out` yet (a linear
// search: for the few rings around one vertex or triangle).
inline void walk_rings(const CornerMesh& mesh, std::vector<int32_t>& out, int rings, RingSteps steps) {
  std::vector<int32_t> corners;
  walk_rings(mesh, out, rings, steps, corners,
             [&out](int32_t w) { return std::find(out.begin(), out.end(), w) == out.end(); });
}

}  // namespace ninety
