// PatchSelector: picks, among candidate bad triangles in priority order, a
// set whose patches are pairwise disjoint, so that they can be edited in
// parallel. A triangle's patch is every vertex within `rings` edges of its
// corners: enough to hold everything its operator reads or writes. A
// candidate is taken when it has the lowest index among all candidates
// claiming each vertex of its patch (one round of a Jones-Plassmann-style
// independent set with the priority order as the weights). The choice
// depends only on the mesh and the order, never on the thread count, and
// the first candidate is always taken, so repeated rounds finish.
#pragma once
#include <atomic>
#include <cstdint>
#include <memory>
#include <vector>

#include "mesh/corner_mesh.h"

namespace ninety {

// The vertices within `rings` edges of triangle t's corners, sorted.
void patch_vertices(const CornerMesh& mesh, int32_t t, int rings, std::vector<int32_t>& out);

class PatchSelector {
 public:
  // taken[i] = 1 when candidate faces[i] is in the independent set.
  void select(const CornerMesh& mesh, const std::vector<int32_t>& faces, int rings, std::vector<uint8_t>& taken);

 private:
  std::unique_ptr<std::atomic<int32_t>[]> owner_;
  std::size_t size_ = 0;
};

}  // namespace ninety
