// libFuzzer target: the whole pipeline on tiny meshes with defects, as
// remesh runs it by default: read OBJ bytes, repair (split non-manifold
// vertices, seams, reorientation, degenerate faces), remesh with small
// limits with the repair's vertices pinned, check the corner table, weld
// the copies back; for inputs of odd length with the feature edges at 60
// degrees kept. Aborts when a pinned vertex moved, a feature edge is not an
// edge of the result or the welded result indexes a vertex it does not
// have; only InputError may escape.
#include <algorithm>
#include <cstdlib>
#include <utility>
#include <vector>

#include "engine/remesher.h"
#include "fuzz/fuzz_target.h"
#include "mesh/corner_mesh_integrity.h"
#include "mesh/feature_edges.h"
#include "quality/mesh_repair.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  if (size > 4096) return 0;  // tiny meshes only: the pipeline, not the throughput
  ninety::RepairedMesh repaired;
  try {
    repaired = ninety::repair_mesh(
        ninety::read_mesh_buffer(reinterpret_cast<const char*>(data), size, "fuzz.obj"), "fuzz.obj");
  } catch (const ninety::InputError&) {
    return 0;
  }
  if (repaired.counts.zero_area_left > 0) return 0;  // the engine's precondition
  ninety::RemeshOptions options;
  options.quiet = true;
  options.threads = 1;
  options.max_passes = 2;
  options.time_limit = 2;
  if (repaired.counts.any()) options.min_angle = repaired.min_angle;
  options.feature_angle = size % 2 ? 60.0 : 180.0;
  const auto features = ninety::feature_edges(ninety::CornerMesh::from_flat(repaired.mesh), options.feature_angle);
  ninety::Remesher remesher(repaired.mesh, options, repaired.pinned);
  ninety::FixedSchedule schedule;
  remesher.run(schedule);
  if (!ninety::check_corner_mesh(remesher.mesh()).empty()) std::abort();
  const ninety::FlatMesh result = remesher.result();
  const std::vector<int32_t> index = remesher.result_index_of_input_vertices();
  for (std::size_t v = 0; v < repaired.pinned.size(); ++v) {
    if (!repaired.pinned[v]) continue;
    const int32_t i = index[v];
    if (i < 0 || result.x[i] != repaired.mesh.x[v] || result.y[i] != repaired.mesh.y[v] ||
        result.z[i] != repaired.mesh.z[v])
      std::abort();
  }
  std::vector<std::pair<int32_t, int32_t>> edges;
  for (std::size_t f = 0; f < result.num_faces(); ++f)
    for (int k = 0; k < 3; ++k) {
      const int32_t a = result.faces[3 * f + k], b = result.faces[3 * f + (k + 1) % 3];
      edges.emplace_back(std::min(a, b), std::max(a, b));
    }
  std::sort(edges.begin(), edges.end());
  for (const auto& [a, b] : features) {
    const int32_t i = index[static_cast<std::size_t>(a)], j = index[static_cast<std::size_t>(b)];
    if (i < 0 || j < 0 || !std::binary_search(edges.begin(), edges.end(), std::make_pair(std::min(i, j), std::max(i, j))))
      std::abort();
  }
  const ninety::FlatMesh welded = ninety::weld_repaired(result, index, repaired);
  for (int32_t v : welded.faces)
    if (v < 0 || static_cast<std::size_t>(v) >= welded.num_vertices()) std::abort();
  return 0;
}
