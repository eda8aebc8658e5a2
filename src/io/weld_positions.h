// PositionWelder: turns a soup of triangle corners (STL has no shared
// vertices) into indexed vertices, one per distinct position. Positions are
// equal when their x, y and z are equal doubles -- no tolerance: a weld by
// distance would merge what the file keeps apart and depend on a threshold.
// Vertices are numbered in order of first appearance, so the result depends
// only on the file. An open-addressing hash table over the positions makes
// it O(1) per corner.
#pragma once
#include <cmath>
#include <cstdint>
#include <cstring>
#include <vector>

#include "mesh/flat_mesh.h"

namespace ninety {

class PositionWelder {
 public:
  // Appends new vertices to `mesh` (which must start without any);
  // `expected_vertices` only sizes the table up front.
  PositionWelder(FlatMesh& mesh, std::size_t expected_vertices) : mesh_(mesh) {
    std::size_t size = 1024;
    while (size < 2 * expected_vertices) size *= 2;
    slots_.assign(size, kEmpty);
  }

  // The index of the vertex at (x, y, z), added when the position is new,
  // or -1 when the mesh already holds INT32_MAX vertices. -0.0 and 0.0 are
  // the same position (they compare equal); the vertex keeps the first
  // spelling met.
  int32_t index_of(double x, double y, double z) {
    const uint64_t h = hash(x, y, z);
    std::size_t mask = slots_.size() - 1;
    for (std::size_t s = h & mask;; s = (s + 1) & mask) {
      const int32_t v = slots_[s];
      if (v == kEmpty) break;
      const std::size_t i = static_cast<std::size_t>(v);
      if (mesh_.x[i] == x && mesh_.y[i] == y && mesh_.z[i] == z) return v;
    }
    if (mesh_.num_vertices() >= static_cast<std::size_t>(INT32_MAX)) return -1;
    const int32_t v = static_cast<int32_t>(mesh_.num_vertices());
    mesh_.add_vertex(x, y, z);
    // Grow at half full, so probe runs stay short.
    if (2 * mesh_.num_vertices() > slots_.size()) {
      grow();
      return v;
    }
    mask = slots_.size() - 1;
    std::size_t s = h & mask;
    while (slots_[s] != kEmpty) s = (s + 1) & mask;
    slots_[s] = v;
    return v;
  }

 private:
  static constexpr int32_t kEmpty = -1;

  static uint64_t bits(double value) {
    value += 0.0;  // -0.0 becomes 0.0: equal values must hash alike
    uint64_t b;
    std::memcpy(&b, &value, sizeof b);
    return b;
  }
  // A multiply-xorshift mix of the three coordinates' bits (their low bits
  // alone are often all zero: floats widened to doubles).
  static uint64_t hash(double x, double y, double z) {
    uint64_t h = bits(x) * 0x9E3779B97F4A7C15ull;
    h = (h ^ (h >> 29) ^ bits(y)) * 0xBF58476D1CE4E5B9ull;
    h = (h ^ (h >> 32) ^ bits(z)) * 0x94D049BB133111EBull;
    return h ^ (h >> 31);
  }

  void grow() {
    slots_.assign(2 * slots_.size(), kEmpty);
    const std::size_t mask = slots_.size() - 1;
    for (std::size_t i = 0; i < mesh_.num_vertices(); ++i) {
      std::size_t s = hash(mesh_.x[i], mesh_.y[i], mesh_.z[i]) & mask;
      while (slots_[s] != kEmpty) s = (s + 1) & mask;
      slots_[s] = static_cast<int32_t>(i);
    }
  }

  FlatMesh& mesh_;
  std::vector<int32_t> slots_;
};

}  // namespace ninety
