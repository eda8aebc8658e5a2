// The topological clean-up before the centroid smoothing (see
// Remesher::collapse_slivers and Remesher::flip_rigid_vertices). No vertex
// move fixes the triangles of a vertex with four neighbours on a flat part
// of the surface (at a 90-degree bound; rigid_valence in general), nor
// those beside two almost coincident vertices: both
// need a change of topology, and marching-cubes meshes are full of both.
// The steps are serial (each changes the topology a neighbour's step
// reads), but find their few candidates in parallel; on the 1M sphere
// they take about 0.3 s together.
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "engine/remesher.h"
#include "kernels/short_edge_collapse.h"
#include "kernels/valence_raising_flip.h"

namespace ninety {

namespace {

// The slots in [0, n) for which `keep` holds, in order; `keep` runs in parallel.
template <class Keep>
std::vector<int32_t> select_slots(int32_t n, const Keep& keep) {
  std::vector<uint8_t> kept(static_cast<std::size_t>(n), 0);
  tbb::parallel_for(tbb::blocked_range<int32_t>(0, n, 4096), [&](const tbb::blocked_range<int32_t>& r) {
    for (int32_t i = r.begin(); i < r.end(); ++i) kept[static_cast<std::size_t>(i)] = keep(i);
  });
  std::vector<int32_t> out;
  for (int32_t i = 0; i < n; ++i)
    if (kept[static_cast<std::size_t>(i)]) out.push_back(i);
  return out;
}

// A time limit or an interrupt is honoured every this many candidates: on
// the 20M sphere each step takes seconds.
constexpr std::size_t kStopCheckEvery = 4096;

}  // namespace

int64_t Remesher::collapse_slivers(const std::vector<uint8_t>& on_bad, std::vector<int32_t>& changed, int64_t& tried) {
  const double degrees = options_.sliver_degrees;
  if (!(degrees > 0)) return 0;
  // The slivers with a vertex on a bad triangle: the ones that lock it.
  const std::vector<int32_t> slivers = select_slots(mesh_.face_slots(), [&](int32_t t) {
    if (!mesh_.face_alive(t)) return false;
    bool near_bad = false;
    for (int k = 0; k < 3; ++k) near_bad |= on_bad[static_cast<std::size_t>(mesh_.V[3 * t + k])] != 0;
    return near_bad && sliver_edge(mesh_, t, degrees)[0] >= 0;
  });
  OperatorContext ctx{mesh_, *surface_, boundary_, bounds_, options_.sampler, AcceptMode::NonWorsening,
                      false, 0, nullptr};
  std::vector<int32_t> corners;
  int64_t collapsed = 0;
  for (std::size_t i = 0; i < slivers.size(); ++i) {
    if (i % kStopCheckEvery == 0 && (out_of_time() || (should_stop && should_stop()))) break;
    const int32_t t = slivers[i];
    // An earlier collapse may have removed or changed this one.
    const std::array<int32_t, 2> edge = sliver_edge(mesh_, t, degrees);
    if (edge[0] < 0) continue;
    ++tried;
    const int32_t v = collapse_short_edge(ctx, edge[0], edge[1]);
    if (v < 0) continue;
    ++collapsed;
    changed.push_back(v);
    mesh_.corners_around(v, corners);
    for (int32_t c : corners) changed.push_back(mesh_.V[CornerMesh::next(c)]);
  }
  return collapsed;
}

int64_t Remesher::flip_rigid_vertices(const std::vector<uint8_t>& on_bad, std::vector<int32_t>& changed, int64_t& tried) {
  // One triangle more as well: a flip before it comes may take one from it.
  const int32_t rigid = rigid_valence(bounds_);
  const std::vector<int32_t> candidates = select_slots(mesh_.vertex_slots(), [&](int32_t v) {
    return on_bad[static_cast<std::size_t>(v)] && mesh_.vertex_alive(v) && !mesh_.is_boundary_vertex(v) &&
           mesh_.valence(v, rigid + 2) <= rigid + 1;
  });
  OperatorContext ctx{mesh_, *surface_, boundary_, bounds_, options_.sampler, AcceptMode::NonWorsening,
                      false, 0, nullptr};
  std::array<int32_t, 4> quad{};
  int64_t flipped = 0;
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    if (i % kStopCheckEvery == 0 && (out_of_time() || (should_stop && should_stop()))) break;
    const int32_t v = candidates[i];
    if (mesh_.valence(v, rigid + 1) > rigid) continue;
    ++tried;
    if (!raise_valence_by_flip(ctx, v, &quad)) continue;
    ++flipped;
    changed.insert(changed.end(), quad.begin(), quad.end());
  }
  return flipped;
}

}  // namespace ninety
