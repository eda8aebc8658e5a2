// The effort ladder's plans (see effort_ladder.h).
#include "engine/effort_ladder.h"

#include <algorithm>

namespace ninety {

EffortPlan effort_plan(int effort, const RemeshOptions& options, const AngleBounds& bounds,
                       const SurfaceIndex* input) {
  EffortPlan plan;
  plan.sampler = options.sampler;
  const int boost = std::min(effort, kSamplerDoublings);
  plan.sampler.darts <<= boost;
  plan.sampler.levels += boost;
  plan.sampler.successes += boost;
  plan.flip = effort >= options.stuck_rounds_before_flipping;
  plan.relax = effort >= options.stuck_rounds_before_relaxing;
  plan.shake = effort >= options.stuck_rounds_before_shaking;
  // The longer a triangle resists, the wider the shaken neighbourhood.
  plan.shake_rings = effort >= options.stuck_rounds_before_shaking + kWiderShakeAfterShaking ? 2 : 1;
  plan.wide = effort >= kWideVoidsFrom;
  // Off with the clean-up's collapse.
  plan.sliver_degrees = plan.shake_rings >= 2 && options.sliver_degrees > 0 ? kResistingSliverDegrees : 0.0;
  // The attractor and repeller pull a whole ring for every void they try,
  // so their wider voids (three times as many) wait one level more.
  plan.wide_pulls = effort >= kWidePullsFrom;
  // Stuck triangles sit on sharp features more often than not: allow the new
  // triangles to turn further from the removed ones (never a flip), and at
  // the top to be as sharp against a neighbour as the input itself is there
  // (thin needles and gyroid saddles; AngleBounds::input_creases).
  plan.bounds = bounds;
  if (effort >= kLooseFoldFrom) {
    const bool top = effort >= kInputCreasesFrom;
    plan.bounds.fold_angle = top ? kTopFold : kLooseFold;
    plan.bounds.crease_angle = top ? kTopCrease : kLooseCrease;
    if (top) plan.bounds.input_creases = input;
    plan.bounds.finalize();
  }
  return plan;
}

int top_effort(const RemeshOptions& options) {
  return std::max({kInputCreasesFrom, options.stuck_rounds_before_flipping, options.stuck_rounds_before_relaxing,
                   options.stuck_rounds_before_shaking + kWiderShakeAfterShaking});
}

}  // namespace ninety
