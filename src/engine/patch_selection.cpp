// Independent sets of patches for parallel passes (see patch_selection.h).
#include "engine/patch_selection.h"

#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <limits>

namespace ninety {

namespace {

// Breadth-first rings with a per-thread visit stamp instead of sorting.
struct RingWalker {
  std::vector<uint32_t> stamp;
  uint32_t generation = 0;
  std::vector<int32_t> corners;

  void walk(const CornerMesh& mesh, int32_t t, int rings, std::vector<int32_t>& out) {
    if (stamp.size() < static_cast<std::size_t>(mesh.vertex_slots())) stamp.resize(mesh.vertex_slots(), 0);
    if (++generation == 0) {
      std::fill(stamp.begin(), stamp.end(), 0);
      generation = 1;
    }
    out.clear();
    for (int k = 0; k < 3; ++k) {
      const int32_t v = mesh.V[3 * t + k];
      if (stamp[v] != generation) {
        stamp[v] = generation;
        out.push_back(v);
      }
    }
    std::size_t begin = 0;
    for (int r = 0; r < rings; ++r) {
      const std::size_t end = out.size();
      for (std::size_t i = begin; i < end; ++i) {
        mesh.corners_around(out[i], corners);
        for (int32_t c : corners)
          for (int32_t u : {mesh.V[CornerMesh::next(c)], mesh.V[CornerMesh::prev(c)]})
            if (stamp[u] != generation) {
              stamp[u] = generation;
              out.push_back(u);
            }
      }
      begin = end;
    }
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

void PatchSelector::select(const CornerMesh& mesh, const std::vector<int32_t>& faces, int rings,
                           std::vector<uint8_t>& taken) {
  const std::size_t nv = static_cast<std::size_t>(mesh.vertex_slots());
  constexpr int32_t kFree = std::numeric_limits<int32_t>::max();
  if (size_ < nv) {
    owner_.reset(new std::atomic<int32_t>[nv]);
    size_ = nv;
    for (std::size_t v = 0; v < nv; ++v) owner_[v].store(kFree, std::memory_order_relaxed);
  }
  const int32_t n = static_cast<int32_t>(faces.size());
  taken.assign(faces.size(), 0);
  // The patches are walked once and kept for the three sweeps.
  std::vector<std::vector<int32_t>> patches(faces.size());
  tbb::parallel_for(tbb::blocked_range<int32_t>(0, n, 256), [&](const tbb::blocked_range<int32_t>& range) {
    RingWalker& walker = walkers().local();
    for (int32_t i = range.begin(); i < range.end(); ++i) {
      walker.walk(mesh, faces[i], rings, patches[i]);
      for (int32_t v : patches[i]) {
        int32_t cur = owner_[v].load(std::memory_order_relaxed);
        while (i < cur && !owner_[v].compare_exchange_weak(cur, i, std::memory_order_relaxed)) {
        }
      }
    }
  });
  tbb::parallel_for(tbb::blocked_range<int32_t>(0, n, 256), [&](const tbb::blocked_range<int32_t>& range) {
    for (int32_t i = range.begin(); i < range.end(); ++i) {
      bool all = true;
      for (int32_t v : patches[i]) all = all && owner_[v].load(std::memory_order_relaxed) == i;
      taken[i] = all;
    }
  });
  tbb::parallel_for(tbb::blocked_range<int32_t>(0, n, 256), [&](const tbb::blocked_range<int32_t>& range) {
    for (int32_t i = range.begin(); i < range.end(); ++i)
      for (int32_t v : patches[i]) owner_[v].store(kFree, std::memory_order_relaxed);
  });
}

}  // namespace ninety
