// The fixed order, then a per-patch policy (see hybrid_schedule.h).
#include "rl/hybrid_schedule.h"

namespace ninety::rl {

Operator HybridSchedule::next(const ScheduleState& state) {
  if (state.operator_pass == 0) {  // a new run
    input_vertices_ = state.vertices;
    if (learned_) learned_->begin_run(input_vertices_);
  }
  learned_phase_ = state.operator_pass >= fixed_rounds_ * kOperatorCount;
  if (!learned_phase_) return fixed_.next(state);
  if (!learned_) {
    learned_ = make_learned_();
    learned_->begin_run(input_vertices_);
  }
  return learned_->next(state);
}

}  // namespace ninety::rl
