// libFuzzer target: the whole pipeline on tiny meshes with defects, as
// remesh runs it by default: read OBJ bytes, repair (split non-manifold
// vertices, seams, reorientation, degenerate faces), remesh with small
// limits with the repair's vertices pinned, check the corner table, weld
// the copies back. Aborts when a pinned vertex moved or the welded result
// indexes a vertex it does not have; only InputError may escape.
#include <cstdlib>

#include "engine/remesher.h"
#include "fuzz/fuzz_target.h"
#include "mesh/corner_mesh_integrity.h"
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
  const ninety::FlatMesh welded = ninety::weld_repaired(result, index, repaired);
  for (int32_t v : welded.faces)
    if (v < 0 || static_cast<std::size_t>(v) >= welded.num_vertices()) std::abort();
  return 0;
}
