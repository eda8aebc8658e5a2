// The centroid smoothing that opens the first pass (see
// Remesher::smooth_bad_neighbourhoods and kernels/centroid_smoothing.h).
#include <tbb/parallel_for.h>

#include <algorithm>

#include "engine/remesher.h"
#include "engine/vertex_coloring.h"
#include "kernels/centroid_smoothing.h"

namespace ninety {

void Remesher::smooth_bad_neighbourhoods() {
  smoothed_ = true;
  if (options_.smoothing_sweeps <= 0 || bad_faces_.empty()) return;
  // The vertices of the bad triangles, in slot order, colored once (after
  // the clean-up): a move changes no topology. A later sweep takes those of
  // them that are still on a bad triangle.
  std::vector<uint8_t> on_bad(static_cast<std::size_t>(mesh_.vertex_slots()), 0);
  auto mark_vertices_of_bad_faces = [&] {
    std::fill(on_bad.begin(), on_bad.end(), 0);
    for (int32_t t : bad_faces_)
      for (int k = 0; k < 3; ++k) on_bad[static_cast<std::size_t>(mesh_.V[3 * t + k])] = 1;
  };
  mark_vertices_of_bad_faces();
  // The clean-up first: it changes the topology the coloring is built on,
  // and the sweeps then move the vertices it changed.
  CleanupProgress cleanup;
  std::vector<int32_t> changed;
  auto refresh_after = [&](int64_t moves) {
    if (moves == 0) return;
    mark_touched(changed.data(), changed.data() + changed.size());
    changed.clear();
    refresh_bad_faces();
    on_bad.resize(static_cast<std::size_t>(mesh_.vertex_slots()));
    mark_vertices_of_bad_faces();
  };
  cleanup.collapsed = collapse_slivers(on_bad, changed, cleanup.slivers);
  refresh_after(cleanup.collapsed);
  cleanup.flipped = flip_rigid_vertices(on_bad, changed, cleanup.rigid);
  refresh_after(cleanup.flipped);
  cleanup.obtuse = static_cast<int64_t>(bad_faces_.size());
  report_.sliver_collapses += cleanup.collapsed;
  report_.rigid_flips += cleanup.flipped;
  if (on_cleanup) on_cleanup(cleanup);
  if (bad_faces_.empty() || out_of_time() || (should_stop && should_stop())) return;

  std::vector<int32_t> vertices;
  for (int32_t v = 0; v < mesh_.vertex_slots(); ++v)
    if (on_bad[static_cast<std::size_t>(v)]) vertices.push_back(v);
  constexpr std::size_t kBlock = 512;
  VertexBlockColoring coloring;
  coloring.build(mesh_, vertices, kBlock);

  std::vector<uint8_t> moved(vertices.size(), 0);
  std::vector<int32_t> tried_at(static_cast<std::size_t>(mesh_.vertex_slots()), -1), moved_at(tried_at);
  for (int sweep = 0; sweep < options_.smoothing_sweeps; ++sweep) {
    SmoothingProgress progress;
    progress.sweep = sweep;
    std::fill(moved.begin(), moved.end(), 0);
    for (int32_t c = 0; c < coloring.colors(); ++c) {
      if (out_of_time() || (should_stop && should_stop())) break;
      const int32_t* first = coloring.class_begin(c);
      const auto count = static_cast<std::size_t>(coloring.class_end(c) - first);
      // Blocks of a class are three edges apart: none reads what another
      // writes. Within a block the moves go in list order.
      tbb::parallel_for(std::size_t{0}, count, [&](std::size_t k) {
        OperatorContext ctx{mesh_, *surface_, boundary_, bounds_, options_.sampler, AcceptMode::NonWorsening,
                            false, 0, nullptr};
        SmoothingStamps stamps{tried_at.data(), moved_at.data(), sweep * VertexBlockColoring::kMaxColors + c};
        const std::size_t b = static_cast<std::size_t>(first[k]);
        for (std::size_t i = b * kBlock; i < std::min(vertices.size(), (b + 1) * kBlock); ++i)
          if (on_bad[static_cast<std::size_t>(vertices[i])]) moved[i] = smooth_toward_centroid(ctx, vertices[i], &stamps) ? 2 : 1;
      });
    }
    std::vector<int32_t> moved_vertices;
    for (std::size_t i = 0; i < vertices.size(); ++i) {
      progress.tried += moved[i] != 0;
      if (moved[i] == 2) moved_vertices.push_back(vertices[i]);
    }
    progress.moved = static_cast<int64_t>(moved_vertices.size());
    report_.smoothing_moves += progress.moved;
    mark_touched(moved_vertices.data(), moved_vertices.data() + moved_vertices.size());
    refresh_bad_faces();
    progress.obtuse = static_cast<int64_t>(bad_faces_.size());
    if (on_smoothing) on_smoothing(progress);
    if (progress.moved == 0 || bad_faces_.empty() || out_of_time() || (should_stop && should_stop())) break;
    mark_vertices_of_bad_faces();
  }
}

}  // namespace ninety
