// The fixed order, then a per-patch policy (see hybrid_schedule.h).
#include "rl/hybrid_schedule.h"

namespace ninety::rl {

Operator HybridSchedule::next(const ScheduleState& state) {
  const Operator learned_op = learned_->next(state);  // keeps its per-run state in step
  learned_phase_ = state.operator_pass >= fixed_rounds_ * kOperatorCount;
  return learned_phase_ ? learned_op : fixed_.next(state);
}

}  // namespace ninety::rl
