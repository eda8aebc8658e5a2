// PatchColoring: groups candidate bad triangles into color classes whose
// patches are pairwise disjoint, so that each class can be edited in
// parallel. A triangle's patch is every vertex within `rings` edges of its
// corners: enough to hold everything its operator reads or writes (see
// patch_rings in remesher.cpp). Colors are assigned greedily in the
// candidates' priority order (worst triangle first), so the classes depend
// only on the mesh and the order, never on the thread count.
//
// After a class has run, topology edits may have changed the patches of
// later classes; the engine marks the patches of committed edits dirty and
// defers every later candidate whose patch touches a dirty vertex.
#pragma once
#include <cstdint>
#include <vector>

#include "mesh/corner_mesh.h"

namespace ninety {

// The vertices within `rings` edges of triangle t's corners.
void patch_vertices(const CornerMesh& mesh, int32_t t, int rings, std::vector<int32_t>& out);

class PatchColoring {
 public:
  static constexpr int kMaxColors = 64;

  // Patches of faces[i] and their colors; color -1 when all kMaxColors
  // classes were taken around it (it waits for the next coloring).
  void build(const CornerMesh& mesh, const std::vector<int32_t>& faces, int rings);

  int32_t colors() const { return colors_; }
  int32_t color(std::size_t i) const { return color_[i]; }
  const int32_t* patch_begin(std::size_t i) const { return vertices_.data() + offset_[i]; }
  const int32_t* patch_end(std::size_t i) const { return vertices_.data() + offset_[i + 1]; }

 private:
  std::vector<std::size_t> offset_;
  std::vector<int32_t> vertices_;
  std::vector<int32_t> color_;
  std::vector<uint64_t> used_;  // per vertex slot: colors of patches holding it
  int32_t colors_ = 0;
};

}  // namespace ninety
