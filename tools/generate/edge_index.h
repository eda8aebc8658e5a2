// EdgeIndex: numbers the undirected edges of a triangle list 0..E-1 without a
// hash map. Half-edges are bucketed by their smaller endpoint (a CSR over the
// vertices), each bucket is sorted and deduplicated; edge e joins
// smaller(e) and larger(e), and edges of one vertex are contiguous. Memory is
// about 4 bytes per half-edge plus 4 per vertex, and the build is linear
// apart from sorting the small buckets.
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

namespace ninety::generate {

class EdgeIndex {
 public:
  // Throws std::invalid_argument when a face index is out of range.
  EdgeIndex(const std::vector<int32_t>& faces, std::size_t num_vertices);

  std::size_t num_edges() const { return larger_.size(); }
  // The edge joining a and b, or -1 when there is none.
  int32_t id(int32_t a, int32_t b) const;
  // Edges whose smaller endpoint is v are [first_edge(v), first_edge(v + 1)).
  std::size_t first_edge(std::size_t v) const { return begin_[v]; }
  int32_t larger(std::size_t e) const { return larger_[e]; }

 private:
  std::vector<uint32_t> begin_;  // num_vertices + 1
  std::vector<int32_t> larger_;  // per edge, sorted within each vertex's range
};

}  // namespace ninety::generate
