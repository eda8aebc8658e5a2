// The costly escapes of a resisting triangle (wedge injection, assisted and
// joint relocation, valence transfer, the sliver collapse) run in a pass's
// first sweep only, unless RemeshOptions::escapes_every_sweep asks for them in
// the later sweeps too; shaking, and the operator with its cheap retries, run
// in every sweep either way. Both ways keep the contract.
#include <catch2/catch.hpp>

#include "engine/remesher.h"
#include "generate/implicit_shapes.h"
#include "test_support.h"

using namespace ninety;

namespace {
struct EscapeRuns {
  int64_t first = 0, later = 0, attempts = 0;
};

EscapeRuns relocation_passes(bool every_sweep) {
  const FlatMesh input = generate::isosurface(generate::Shape::Sphere, 10, 3);
  RemeshOptions options;
  options.quiet = true;
  options.smoothing_sweeps = 0;
  // Every failed attempt goes on to the escapes and the shaking at once.
  options.stuck_rounds_before_shaking = 0;
  options.escapes_every_sweep = every_sweep;
  Remesher remesher(input, options);
  EscapeRuns runs;
  for (int k = 0; k < 3; ++k) {
    const PassResult pass = remesher.run_pass(Operator::Relocation);
    runs.first += pass.escape_runs_first_sweep;
    runs.later += pass.escape_runs_later_sweeps;
    runs.attempts += pass.counters.attempts;
    CHECK(pass.obtuse_after <= pass.obtuse_before);
  }
  return runs;
}
}  // namespace

TEST_CASE("escapes: the costly ones run in a pass's first sweep only", "[effort]") {
  const EscapeRuns once = relocation_passes(false);
  INFO(once.attempts << " attempts, escapes " << once.first << " in first sweeps, " << once.later << " later");
  CHECK(once.first > 0);
  CHECK(once.later == 0);
  // Asked for, the later sweeps run them too (this sphere sweeps again).
  const EscapeRuns every = relocation_passes(true);
  INFO(every.attempts << " attempts, escapes " << every.first << " in first sweeps, " << every.later << " later");
  CHECK(every.first > 0);
  CHECK(every.later > 0);
}
