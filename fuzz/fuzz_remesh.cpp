// libFuzzer target: the whole remesh pipeline on tiny meshes read from
// arbitrary OBJ bytes: read, validate, remesh with small limits, check the
// corner table after the run. Only InputError may escape the readers.
#include <cstdlib>

#include "engine/remesher.h"
#include "fuzz/fuzz_target.h"
#include "mesh/corner_mesh_integrity.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  if (size > 4096) return 0;  // tiny meshes only: the pipeline, not the throughput
  const std::optional<ninety::FlatMesh> mesh = ninety::fuzz::read_valid_mesh(data, size, "fuzz.obj");
  if (!mesh) return 0;
  ninety::RemeshOptions options;
  options.quiet = true;
  options.threads = 1;
  options.max_passes = 2;
  options.time_limit = 2;
  ninety::Remesher remesher(*mesh, options);
  ninety::FixedSchedule schedule;
  remesher.run(schedule);
  if (!ninety::check_corner_mesh(remesher.mesh()).empty()) std::abort();
  return 0;
}
