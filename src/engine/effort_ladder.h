// The effort ladder: what an attempt on a bad triangle may do, by effort
// level. A triangle's effort is the round's (it rises when a round fixes
// under a tenth of its attempts) or more when the triangle itself has
// failed often (Remesher::effort_for). One attempt, at its level's plan:
//
//   try the pass's operator (strict: every new triangle within the bounds)
//   if failed and plan.flip:   flip-then-relocate
//   if failed and plan.relax:  the operator again, improving mode
//                              (commit when the patch's obtuse count drops)
//   if failed and plan.shake:
//     in a pass's first sweep only (RemeshOptions::escapes_every_sweep):
//       wedge injection, assisted relocation, joint relocation,
//       valence transfer (shake_rings >= 2),
//       the sliver collapse beside it (sliver_degrees > 0)
//     last: shake the neighbourhood (random non-worsening moves)
//
// The levels, with the default options (the three `stuck_rounds_before_*`
// options hold effort levels and move their rows):
//
//   effort | darts, levels, successes | voids               | flip | relax | shake, rings | fold / crease
//   0      | x1, +0, +0               | small               | -    | yes   | -            | 40 / 60
//   1      | x2, +1, +1               | wide                | yes  | yes   | -            | 40 / 60
//   2      | x4, +2, +2               | wide, wide pulls    | yes  | yes   | -            | 40 / 60
//   3      | x8, +3, +3               | wide, wide pulls    | yes  | yes   | -            | 65 / 75
//   4-6    | x8, +3, +3               | wide, wide pulls    | yes  | yes   | yes, 1       | 65 / 75
//   7      | x8, +3, +3               | wide, wide pulls    | yes  | yes   | yes, 2 + slivers | 65 / 75
//   8 (top)| x8, +3, +3               | wide, wide pulls    | yes  | yes   | yes, 2 + slivers | 80 / 85 and the input's own creases
#pragma once
#include "engine/remesh_options.h"
#include "kernels/dart_sampler.h"
#include "kernels/fan_constraints.h"
#include "kernels/operator.h"

namespace ninety {

// The levels at which the fixed rungs turn on.
constexpr int kSamplerDoublings = 3;      // darts doubled (and a level and a success added) per level, up to this
constexpr int kWideVoidsFrom = 1;         // the diamond of the longest edge, ejection with every neighbour
constexpr int kWidePullsFrom = 2;         // the attractor's and repeller's wide voids pull three times the rings
constexpr int kLooseFoldFrom = 3;         // new triangles may turn further from the removed ones
constexpr int kInputCreasesFrom = 8;      // ... and be as sharp as the input is there; the top of the ladder
constexpr int kWiderShakeAfterShaking = 3;  // levels after the first shaking one before two-ring shakes
constexpr double kLooseFold = 65.0, kLooseCrease = 75.0;  // degrees, from kLooseFoldFrom
constexpr double kTopFold = 80.0, kTopCrease = 85.0;      // degrees, from kInputCreasesFrom
// The sliver collapse as a last resort, on wider triangles than the
// clean-up's slivers: 15 degrees, where 6 left the 27 generated meshes'
// survivors as they were (docs/benchmarks.md).
constexpr double kResistingSliverDegrees = 15.0;

// What an attempt may do at a given effort.
struct EffortPlan {
  SamplerOptions sampler;
  AngleBounds bounds;
  bool flip = false, relax = false, shake = false, wide = false;
  bool wide_pulls = false;  // wide voids, and dart-thrown pulls, for the attractor and repeller
  int shake_rings = 1;
  // Collapse the short edges of thin triangles beside it whose smallest
  // angle is below this (0: not); reach three rings, so only with
  // shake_rings >= 2.
  double sliver_degrees = 0;
  // Whether `op` uses wide voids at this level (the pulls have their own).
  bool wide_for(Operator op) const {
    return op == Operator::AttractorEjection || op == Operator::RepellerInjection ? wide_pulls : wide;
  }
};

// The plan at `effort` for a run with `options`, whose bounds are `bounds`;
// `input` gives the input's own creases at the top.
EffortPlan effort_plan(int effort, const RemeshOptions& options, const AngleBounds& bounds,
                       const SurfaceIndex* input);

// Every rung is reached at this effort; higher plans are the same.
int top_effort(const RemeshOptions& options);

}  // namespace ninety
