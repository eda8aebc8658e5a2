// Builds and edits the corner table of CornerMesh (see corner_mesh.h).
#include "mesh/corner_mesh.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <limits>

#include "mesh/edge_buckets.h"

namespace ninety {

CornerMesh CornerMesh::from_flat(const FlatMesh& mesh) { return from_flat(mesh, bucket_edges(mesh.faces, mesh.num_vertices())); }

CornerMesh CornerMesh::from_flat(const FlatMesh& mesh, const EdgeBuckets& buckets) {
  CornerMesh m;
  m.x = mesh.x;
  m.y = mesh.y;
  m.z = mesh.z;
  m.V = mesh.faces;
  const int32_t corners = static_cast<int32_t>(m.V.size());
  m.O.assign(m.V.size(), -1);
  m.vertex_corner.assign(m.x.size(), -1);

  // Match each corner's facing edge (from, to) with a corner facing (to, from):
  // uses of one edge are neighbours in its bucket (mesh/edge_buckets.h).
  // Each corner is in one bucket, so buckets pair in parallel.
  const std::size_t n_buckets = buckets.first.size() - 1;
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n_buckets, 4096), [&](const tbb::blocked_range<std::size_t>& range) {
    for (std::size_t v = range.begin(); v < range.end(); ++v) {
      const uint64_t* first = buckets.edges.data() + buckets.first[v];
      const uint64_t* last = buckets.edges.data() + buckets.first[v + 1];
      for (const uint64_t* it = first; it + 1 < last; ++it) {
        if (EdgeBuckets::other_end(*it) == EdgeBuckets::other_end(*(it + 1))) {
          const int32_t a = EdgeBuckets::corner(*it), b = EdgeBuckets::corner(*(it + 1));
          m.O[a] = b;
          m.O[b] = a;
          ++it;
        }
      }
    }
  });
  for (int32_t c = 0; c < corners; ++c) m.vertex_corner[m.V[c]] = c;
  m.live_faces_ = corners / 3;
  m.live_vertices_ = 0;
  for (int32_t v = 0; v < m.vertex_slots(); ++v) {
    if (m.vertex_corner[v] >= 0)
      ++m.live_vertices_;
    else
      m.free_vertices_.push_back(v);
  }
  return m;
}

namespace {

// Dense numbers, in parallel, for the slots `alive` keeps: those `listed`
// names first, in its order (a slot listed twice keeps its first place),
// then the others in slot order; -1 for the rest. The same numbers as one
// serial walk of `listed` and then of the slots. Returns how many.
template <class Alive>
int32_t number_densely(std::size_t slots, const std::vector<int32_t>* listed, const Alive& alive,
                       std::vector<int32_t>& number) {
  constexpr int32_t kUnlisted = std::numeric_limits<int32_t>::max();
  constexpr std::size_t kBlock = 1 << 14;
  const std::size_t n_listed = listed ? listed->size() : 0;
  // Where each slot is first listed: the smallest position, whichever
  // thread gets there first.
  std::vector<std::atomic<int32_t>> first_listed(slots);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, slots, kBlock), [&](const tbb::blocked_range<std::size_t>& r) {
    for (std::size_t v = r.begin(); v < r.end(); ++v) first_listed[v].store(kUnlisted, std::memory_order_relaxed);
  });
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n_listed, kBlock), [&](const tbb::blocked_range<std::size_t>& r) {
    for (std::size_t i = r.begin(); i < r.end(); ++i) {
      const int32_t v = (*listed)[i];
      if (!alive(v)) continue;
      int32_t seen = first_listed[static_cast<std::size_t>(v)].load(std::memory_order_relaxed);
      while (static_cast<int32_t>(i) < seen &&
             !first_listed[static_cast<std::size_t>(v)].compare_exchange_weak(seen, static_cast<int32_t>(i), std::memory_order_relaxed)) {
      }
    }
  });
  // Position k of the walk: listed[k] for k < n_listed, else slot k - n_listed.
  auto kept = [&](std::size_t k) {
    if (k < n_listed) {
      const int32_t v = (*listed)[k];
      return alive(v) && first_listed[static_cast<std::size_t>(v)].load(std::memory_order_relaxed) == static_cast<int32_t>(k);
    }
    const std::size_t v = k - n_listed;
    return alive(static_cast<int32_t>(v)) && first_listed[v].load(std::memory_order_relaxed) == kUnlisted;
  };
  const std::size_t walk = n_listed + slots, blocks = (walk + kBlock - 1) / kBlock;
  std::vector<int32_t> block_first(blocks + 1, 0);
  tbb::parallel_for(std::size_t{0}, blocks, [&](std::size_t b) {
    int32_t count = 0;
    for (std::size_t k = b * kBlock; k < std::min(walk, (b + 1) * kBlock); ++k) count += kept(k);
    block_first[b + 1] = count;
  });
  for (std::size_t b = 0; b < blocks; ++b) block_first[b + 1] += block_first[b];
  number.assign(slots, -1);
  tbb::parallel_for(std::size_t{0}, blocks, [&](std::size_t b) {
    int32_t next = block_first[b];
    for (std::size_t k = b * kBlock; k < std::min(walk, (b + 1) * kBlock); ++k)
      if (kept(k)) number[k < n_listed ? static_cast<std::size_t>((*listed)[k]) : k - n_listed] = next++;
  });
  return block_first[blocks];
}

}  // namespace

FlatMesh CornerMesh::to_flat(const SlotOrder* order) const {
  // The numbering runs in parallel (number_densely), and so do the copies
  // it implies: at a million triangles, writing the result was a serial
  // tenth of a second.
  std::vector<int32_t> new_index, new_face;
  const int32_t vertices = number_densely(x.size(), order ? &order->vertices : nullptr,
                                          [&](int32_t v) { return vertex_alive(v); }, new_index);
  const int32_t faces = number_densely(V.size() / 3, order ? &order->faces : nullptr,
                                       [&](int32_t t) { return face_alive(t); }, new_face);

  FlatMesh out;
  out.x.resize(static_cast<std::size_t>(vertices));
  out.y.resize(static_cast<std::size_t>(vertices));
  out.z.resize(static_cast<std::size_t>(vertices));
  out.faces.resize(3 * static_cast<std::size_t>(faces));
  constexpr std::size_t kGrain = 1 << 14;
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, new_index.size(), kGrain), [&](const tbb::blocked_range<std::size_t>& r) {
    for (std::size_t v = r.begin(); v < r.end(); ++v) {
      const int32_t i = new_index[v];
      if (i < 0) continue;
      out.x[static_cast<std::size_t>(i)] = x[v];
      out.y[static_cast<std::size_t>(i)] = y[v];
      out.z[static_cast<std::size_t>(i)] = z[v];
    }
  });
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, new_face.size(), kGrain), [&](const tbb::blocked_range<std::size_t>& r) {
    for (std::size_t t = r.begin(); t < r.end(); ++t) {
      const int32_t f = new_face[t];
      if (f < 0) continue;
      for (std::size_t k = 0; k < 3; ++k)
        out.faces[3 * static_cast<std::size_t>(f) + k] = new_index[static_cast<std::size_t>(V[3 * t + k])];
    }
  });
  return out;
}

void CornerMesh::corners_around(int32_t v, std::vector<int32_t>& out) const {
  out.clear();
  const int32_t start = vertex_corner[v];
  if (start < 0) return;
  // Most vertices are interior: one walk counter-clockwise, round to the
  // start, gives their corners; the order below begins one step past the
  // start, so rotate. A walk that meets the boundary starts over.
  for (int32_t c = start;;) {
    out.push_back(c);
    c = swing_ccw(c);
    if (c == start) {
      std::rotate(out.begin(), out.begin() + 1, out.end());
      return;
    }
    if (c < 0) break;
  }
  out.clear();
  // Walk clockwise to the boundary (or all the way round).
  int32_t first = start;
  for (;;) {
    int32_t c = swing_cw(first);
    if (c < 0 || c == start) break;
    first = c;
  }
  int32_t c = first;
  do {
    out.push_back(c);
    c = swing_ccw(c);
  } while (c >= 0 && c != first);
}

bool CornerMesh::joined(int32_t u, int32_t w) const {
  // Every neighbour of u is the next or previous vertex of one of its corners.
  thread_local std::vector<int32_t> corners;
  corners_around(u, corners);
  for (int32_t c : corners)
    if (V[next(c)] == w || V[prev(c)] == w) return true;
  return false;
}

bool CornerMesh::edge_is_kept(int32_t a, int32_t b) const {
  if (!is_pinned(a) || !is_pinned(b)) return false;
  if (pinned_by_repair(a) && pinned_by_repair(b)) return true;
  return std::binary_search(kept_edges.begin(), kept_edges.end(), edge_key(a, b));
}

bool CornerMesh::is_boundary_vertex(int32_t v) const {
  const int32_t start = vertex_corner[v];
  int32_t c = start;
  do {
    if (O[next(c)] < 0) return true;
    c = next(O[next(c)]);
  } while (c != start);
  return false;
}

int32_t CornerMesh::valence(int32_t v, int32_t cap) const {
  // corners_around's walk, counting instead of collecting (no allocation:
  // void building asks this of every ring vertex). Counter-clockwise from
  // the stored corner; only a boundary vertex needs the clockwise rest.
  const int32_t start = vertex_corner[v];
  if (start < 0) return 0;
  int32_t count = 1;
  for (int32_t c = swing_ccw(start); c != start && count < cap; c = swing_ccw(c)) {
    if (c < 0) {
      for (int32_t d = swing_cw(start); d >= 0 && count < cap; d = swing_cw(d)) ++count;
      break;
    }
    ++count;
  }
  return count;
}

int32_t CornerMesh::allocate_face() {
  ++live_faces_;
  if (!free_faces_.empty()) {
    int32_t t = free_faces_.back();
    free_faces_.pop_back();
    return t;
  }
  V.resize(V.size() + 3, -1);
  O.resize(O.size() + 3, -1);
  return face_slots() - 1;
}

int32_t CornerMesh::allocate_vertex() {
  ++live_vertices_;
  if (!free_vertices_.empty()) {
    int32_t v = free_vertices_.back();
    free_vertices_.pop_back();
    return v;
  }
  x.push_back(0);
  y.push_back(0);
  z.push_back(0);
  vertex_corner.push_back(-1);
  return vertex_slots() - 1;
}

void CornerMesh::clear_face(int32_t t) {
  for (int k = 0; k < 3; ++k) {
    V[3 * t + k] = -1;
    O[3 * t + k] = -1;
  }
}

void CornerMesh::free_face(int32_t t) {
  --live_faces_;
  clear_face(t);
  free_faces_.push_back(t);
}

std::vector<int32_t> CornerMesh::take_dead_faces(int32_t count) {
  std::vector<int32_t> out;
  out.reserve(count);
  while (static_cast<int32_t>(out.size()) < count && !free_faces_.empty()) {
    out.push_back(free_faces_.back());
    free_faces_.pop_back();
  }
  const int32_t missing = count - static_cast<int32_t>(out.size());
  const int32_t first = face_slots();
  V.resize(V.size() + 3 * static_cast<std::size_t>(missing), -1);
  O.resize(O.size() + 3 * static_cast<std::size_t>(missing), -1);
  for (int32_t i = 0; i < missing; ++i) out.push_back(first + i);
  return out;
}

std::vector<int32_t> CornerMesh::take_dead_vertices(int32_t count) {
  std::vector<int32_t> out;
  out.reserve(count);
  while (static_cast<int32_t>(out.size()) < count && !free_vertices_.empty()) {
    out.push_back(free_vertices_.back());
    free_vertices_.pop_back();
  }
  const int32_t missing = count - static_cast<int32_t>(out.size());
  const int32_t first = vertex_slots();
  const std::size_t n = x.size() + static_cast<std::size_t>(missing);
  x.resize(n, 0);
  y.resize(n, 0);
  z.resize(n, 0);
  vertex_corner.resize(n, -1);
  for (int32_t i = 0; i < missing; ++i) out.push_back(first + i);
  return out;
}

void CornerMesh::free_vertex(int32_t v) {
  --live_vertices_;
  clear_vertex(v);
  free_vertices_.push_back(v);
}

void CornerMesh::reserve_slots(int32_t faces, int32_t vertices) {
  V.reserve(static_cast<std::size_t>(faces) * 3);
  O.reserve(static_cast<std::size_t>(faces) * 3);
  x.reserve(vertices);
  y.reserve(vertices);
  z.reserve(vertices);
  vertex_corner.reserve(vertices);
}

}  // namespace ninety
