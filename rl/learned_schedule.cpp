// The greedy learned schedule (see learned_schedule.h).
#include "rl/learned_schedule.h"

#include "rl/exploration.h"

namespace ninety::rl {

Operator LearnedSchedule::next(const ScheduleState& state) {
  // A run starts at pass 0: forget the previous run's history.
  if (state.operator_pass == 0) features_.reset();
  const Vector f = features_.observe(state);
  const Matrix out = policy_.net.forward(f);
  const Matrix allowed = features_.allowed();
  const auto op = static_cast<Operator>(argmax_column(out, 0, allowed));
  features_.chose(op);
  return op;
}

}  // namespace ninety::rl
