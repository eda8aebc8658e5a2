// VertexBlockColoring: a list of vertices cut into blocks of consecutive
// entries, and classes of blocks whose vertices' closed one-rings are
// disjoint from every other block's of the class: any two vertices of
// different blocks of a class are at least three edges apart. A move that
// writes only its vertex and reads within two edges of it
// (centroid_smoothing.h) can then run on the blocks of a class at once,
// each block's vertices one after the other. Given in slot order (the
// mesh's Morton order), a block is a compact patch of the surface, so a
// class needs few colors and a block's moves stay in cache (a coloring of
// single vertices had each class jump across the whole mesh, at twice the
// cost per move). Colors are given greedily in block order, so the classes
// depend only on the mesh, the list and the block size, never on the
// thread count.
#pragma once
#include <cstdint>
#include <vector>

#include "mesh/corner_mesh.h"

namespace ninety {

class VertexBlockColoring {
 public:
  static constexpr int kMaxColors = 64;

  // A block whose rings already meet all kMaxColors classes gets none.
  void build(const CornerMesh& mesh, const std::vector<int32_t>& vertices, std::size_t block_size);

  int32_t colors() const { return static_cast<int32_t>(class_start_.size()) - 1; }
  // The blocks of class c, by index (block b holds entries
  // [b * block_size, (b + 1) * block_size) of the list), in block order.
  const int32_t* class_begin(int32_t c) const { return blocks_.data() + class_start_[static_cast<std::size_t>(c)]; }
  const int32_t* class_end(int32_t c) const { return blocks_.data() + class_start_[static_cast<std::size_t>(c) + 1]; }

 private:
  std::vector<std::size_t> class_start_{0};
  std::vector<int32_t> blocks_;
};

}  // namespace ninety
