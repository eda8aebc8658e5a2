// Builds the vertex-to-corner adjacency with a counting sort over corners.
#include "quality/mesh_adjacency.h"

#include <stdexcept>
#include <string>

namespace ninety {

VertexCorners build_vertex_corners(const FlatMesh& mesh) {
  const std::size_t n = mesh.num_vertices();
  const std::size_t corner_count = 3 * mesh.num_faces();
  if (corner_count > UINT32_MAX)
    throw std::invalid_argument("build_vertex_corners: too many faces for 32-bit corners");
  VertexCorners adjacency;
  adjacency.offsets.assign(n + 1, 0);
  for (std::size_t c = 0; c < corner_count; ++c) {
    const int32_t v = mesh.faces[c];
    if (v < 0 || static_cast<std::size_t>(v) >= n)
      throw std::invalid_argument("build_vertex_corners: face " + std::to_string(c / 3) +
                                  " refers to vertex " + std::to_string(v) + " of " +
                                  std::to_string(n));
    ++adjacency.offsets[static_cast<std::size_t>(v) + 1];
  }
  for (std::size_t v = 0; v < n; ++v) adjacency.offsets[v + 1] += adjacency.offsets[v];
  // Filling in corner order keeps each vertex's corners sorted.
  std::vector<uint32_t> cursor(adjacency.offsets.begin(), adjacency.offsets.end() - 1);
  adjacency.corners.resize(corner_count);
  for (std::size_t c = 0; c < corner_count; ++c)
    adjacency.corners[cursor[static_cast<std::size_t>(mesh.faces[c])]++] = static_cast<uint32_t>(c);
  return adjacency;
}

}  // namespace ninety
