// Greedy coloring of candidate patches for parallel passes (see patch_selection.h).
#include "engine/patch_selection.h"

#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <utility>

#include "mesh/sort_distinct.h"
#include "mesh/vertex_rings.h"

namespace ninety {

namespace {

// walk_rings from a triangle with a per-thread visit stamp instead of a search.
struct RingWalker {
  std::vector<uint32_t> stamp;
  uint32_t generation = 0;
  std::vector<int32_t> corners;
  std::vector<int32_t> patch;  // PatchColoring::build's output buffer

  void walk(const CornerMesh& mesh, int32_t t, int rings, std::vector<int32_t>& out) {
    if (stamp.size() < static_cast<std::size_t>(mesh.vertex_slots())) stamp.resize(mesh.vertex_slots(), 0);
    if (++generation == 0) {
      std::fill(stamp.begin(), stamp.end(), 0);
      generation = 1;
    }
    const auto fresh = [this](int32_t u) {
      if (stamp[u] == generation) return false;
      stamp[u] = generation;
      return true;
    };
    out.clear();
    for (int k = 0; k < 3; ++k)
      if (fresh(mesh.V[3 * t + k])) out.push_back(mesh.V[3 * t + k]);
    walk_rings(mesh, out, rings, RingSteps::Both, corners, fresh);
  }
};

tbb::enumerable_thread_specific<RingWalker>& walkers() {
  static tbb::enumerable_thread_specific<RingWalker> w;
  return w;
}

}  // namespace

void patch_vertices(const CornerMesh& mesh, int32_t t, int rings, std::vector<int32_t>& out) {
  walkers().local().walk(mesh, t, rings, out);
  std::sort(out.begin(), out.end());
}

void PatchColoring::build(const CornerMesh& mesh, const std::vector<int32_t>& faces, int rings) {
  const std::size_t n = faces.size();
  // The candidates come worst first, scattered over the mesh: walked in
  // that order, nearly every corner a walk reads was a cache miss, most of
  // the coloring's time (see docs/benchmarks.md, "Why the code is as it is",
  // coloring). So the patches are walked in slot order (the mesh's
  // Morton order), a block of them into one buffer (a vector per candidate
  // cost a pass 118,000 allocations), and then laid out in candidate order.
  // The patches are the same; only the order they are found in changes.
  std::vector<std::pair<int32_t, int32_t>> by_slot(n);  // (face, candidate): distinct pairs
  for (std::size_t i = 0; i < n; ++i) by_slot[i] = {faces[i], static_cast<int32_t>(i)};
  sort_distinct(by_slot);
  constexpr std::size_t kBlock = 256;
  const std::size_t blocks = (n + kBlock - 1) / kBlock;
  std::vector<std::vector<int32_t>> block_vertices(blocks);
  struct Found {
    uint32_t block, start, size;
  };
  std::vector<Found> found(n);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, blocks, 1), [&](const tbb::blocked_range<std::size_t>& range) {
    RingWalker& walker = walkers().local();
    for (std::size_t b = range.begin(); b < range.end(); ++b) {
      std::vector<int32_t>& buffer = block_vertices[b];
      for (std::size_t k = b * kBlock; k < std::min(n, (b + 1) * kBlock); ++k) {
        walker.walk(mesh, by_slot[k].first, rings, walker.patch);
        found[static_cast<std::size_t>(by_slot[k].second)] = {static_cast<uint32_t>(b), static_cast<uint32_t>(buffer.size()),
                                                              static_cast<uint32_t>(walker.patch.size())};
        buffer.insert(buffer.end(), walker.patch.begin(), walker.patch.end());
      }
    }
  });
  offset_.assign(n + 1, 0);
  for (std::size_t i = 0; i < n; ++i) offset_[i + 1] = offset_[i] + found[i].size;
  vertices_.resize(offset_[n]);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 4096), [&](const tbb::blocked_range<std::size_t>& range) {
    for (std::size_t i = range.begin(); i < range.end(); ++i) {
      const int32_t* from = block_vertices[found[i].block].data() + found[i].start;
      std::copy(from, from + found[i].size, vertices_.begin() + static_cast<std::ptrdiff_t>(offset_[i]));
    }
  });
  block_vertices.clear();

  // Greedy: the smallest color no earlier patch sharing a vertex has.
  if (used_.size() < static_cast<std::size_t>(mesh.vertex_slots())) used_.resize(mesh.vertex_slots(), 0);
  color_.assign(n, -1);
  colors_ = 0;
  for (std::size_t i = 0; i < n; ++i) {
    uint64_t taken = 0;
    for (const int32_t* v = patch_begin(i); v != patch_end(i); ++v) taken |= used_[*v];
    if (~taken == 0) continue;
    const int c = __builtin_ctzll(~taken);
    color_[i] = c;
    colors_ = std::max(colors_, c + 1);
    for (const int32_t* v = patch_begin(i); v != patch_end(i); ++v) used_[*v] |= uint64_t{1} << c;
  }
  for (int32_t v : vertices_) used_[v] = 0;
}

}  // namespace ninety
