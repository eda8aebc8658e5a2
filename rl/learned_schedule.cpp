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
  int choice = argmax_column(out, 0, allowed);
  if (policy_.output_kind == "actor") {
    RandomStream rng(seed_, 0x1ea7, static_cast<uint64_t>(state.operator_pass));
    choice = sample(softmax_column(out, 0, 1.0, allowed), rng);
  }
  const auto op = static_cast<Operator>(choice);
  features_.chose(op);
  return op;
}

}  // namespace ninety::rl
