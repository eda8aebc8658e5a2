// The corner-table rows (V and O) of two triangles as they were, for the
// edits on trial that rewrite two triangles (an edge flip, a boundary vertex
// removal) and must put them back exactly when the move does not commit.
#pragma once
#include <array>
#include <cstdint>

#include "mesh/corner_mesh.h"

namespace ninety {

struct TrianglePairRows {
  std::array<int32_t, 6> V{}, O{};  // of the first triangle, then of the second

  void save(const CornerMesh& mesh, int32_t first, int32_t second) {
    for (int k = 0; k < 3; ++k) {
      V[k] = mesh.V[3 * first + k];
      O[k] = mesh.O[3 * first + k];
      V[3 + k] = mesh.V[3 * second + k];
      O[3 + k] = mesh.O[3 * second + k];
    }
  }
  // Writes the rows back into the same two slots; the corners outside that
  // pointed at them are the caller's to restore.
  void restore(CornerMesh& mesh, int32_t first, int32_t second) const {
    for (int k = 0; k < 3; ++k) {
      mesh.V[3 * first + k] = V[k];
      mesh.O[3 * first + k] = O[k];
      mesh.V[3 * second + k] = V[3 + k];
      mesh.O[3 * second + k] = O[3 + k];
    }
  }
};

}  // namespace ninety
