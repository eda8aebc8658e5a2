// EdgeIndex construction and lookup; see edge_index.h.
#include "generate/edge_index.h"

#include <algorithm>
#include <limits>
#include <stdexcept>
#include <utility>

namespace ninety::generate {

EdgeIndex::EdgeIndex(const std::vector<int32_t>& faces, std::size_t num_vertices) {
  if (faces.size() % 3 != 0) throw std::invalid_argument("EdgeIndex: face array length is not a multiple of 3");
  if (faces.size() > std::numeric_limits<uint32_t>::max())
    throw std::invalid_argument("EdgeIndex: too many faces");
  for (int32_t v : faces) {
    if (v < 0 || static_cast<std::size_t>(v) >= num_vertices)
      throw std::invalid_argument("EdgeIndex: face index out of range");
  }
  std::vector<uint32_t> begin(num_vertices + 1, 0);
  const std::size_t nf = faces.size() / 3;
  for (std::size_t f = 0; f < nf; ++f) {
    for (int k = 0; k < 3; ++k) {
      const int32_t a = faces[3 * f + k], b = faces[3 * f + (k + 1) % 3];
      if (a != b) ++begin[static_cast<std::size_t>(std::min(a, b)) + 1];
    }
  }
  for (std::size_t v = 0; v < num_vertices; ++v) begin[v + 1] += begin[v];
  std::vector<int32_t> other(begin[num_vertices]);
  {
    std::vector<uint32_t> fill(begin.begin(), begin.end() - 1);
    for (std::size_t f = 0; f < nf; ++f) {
      for (int k = 0; k < 3; ++k) {
        const int32_t a = faces[3 * f + k], b = faces[3 * f + (k + 1) % 3];
        if (a != b) other[fill[static_cast<std::size_t>(std::min(a, b))]++] = std::max(a, b);
      }
    }
  }
  // Sort and deduplicate each bucket, compacting in place.
  begin_.assign(num_vertices + 1, 0);
  uint32_t out = 0;
  for (std::size_t v = 0; v < num_vertices; ++v) {
    auto first = other.begin() + begin[v], last = other.begin() + begin[v + 1];
    std::sort(first, last);
    begin_[v] = out;
    for (auto it = first; it != last; ++it) {
      if (it == first || *it != *(it - 1)) other[out++] = *it;
    }
  }
  begin_[num_vertices] = out;
  other.resize(out);
  other.shrink_to_fit();
  larger_ = std::move(other);
}

int32_t EdgeIndex::id(int32_t a, int32_t b) const {
  if (a > b) std::swap(a, b);
  if (a < 0 || static_cast<std::size_t>(b) + 1 >= begin_.size() || a == b) return -1;
  const auto first = larger_.begin() + begin_[a], last = larger_.begin() + begin_[a + 1];
  const auto it = std::lower_bound(first, last, b);
  if (it == last || *it != b) return -1;
  return static_cast<int32_t>(it - larger_.begin());
}

}  // namespace ninety::generate
