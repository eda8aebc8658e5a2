// Greedy coloring of vertex blocks by disjoint closed one-rings (see vertex_coloring.h).
#include "engine/vertex_coloring.h"

#include <algorithm>

namespace ninety {

void VertexBlockColoring::build(const CornerMesh& mesh, const std::vector<int32_t>& vertices, std::size_t block_size) {
  const std::size_t blocks = (vertices.size() + block_size - 1) / block_size;
  // Per vertex slot, the classes whose blocks' rings hold it; a block's
  // rings may not meet a class that already holds any vertex of them.
  std::vector<uint64_t> used(static_cast<std::size_t>(mesh.vertex_slots()), 0);
  std::vector<int8_t> color(blocks, -1);
  std::vector<int32_t> corners, rings;
  int32_t colors = 0;
  for (std::size_t b = 0; b < blocks; ++b) {
    rings.clear();
    for (std::size_t i = b * block_size; i < std::min(vertices.size(), (b + 1) * block_size); ++i) {
      const int32_t v = vertices[i];
      mesh.corners_around(v, corners);
      rings.push_back(v);
      for (int32_t c : corners) {
        rings.push_back(mesh.V[CornerMesh::next(c)]);
        rings.push_back(mesh.V[CornerMesh::prev(c)]);  // a boundary fan's last vertex
      }
    }
    uint64_t taken = 0;
    for (int32_t u : rings) taken |= used[static_cast<std::size_t>(u)];
    if (~taken == 0) continue;
    const int c = __builtin_ctzll(~taken);
    color[b] = static_cast<int8_t>(c);
    colors = std::max(colors, c + 1);
    for (int32_t u : rings) used[static_cast<std::size_t>(u)] |= uint64_t{1} << c;
  }
  // Counting sort by color, keeping block order within a class.
  class_start_.assign(static_cast<std::size_t>(colors) + 1, 0);
  for (int8_t c : color)
    if (c >= 0) ++class_start_[static_cast<std::size_t>(c) + 1];
  for (std::size_t c = 0; c + 1 < class_start_.size(); ++c) class_start_[c + 1] += class_start_[c];
  blocks_.resize(class_start_.back());
  std::vector<std::size_t> fill(class_start_.begin(), class_start_.end() - 1);
  for (std::size_t b = 0; b < blocks; ++b)
    if (color[b] >= 0) blocks_[fill[static_cast<std::size_t>(color[b])]++] = static_cast<int32_t>(b);
}

}  // namespace ninety
