// The built-in schedules (see schedule.h).
#include "engine/schedule.h"

#include "mesh/random_stream.h"

namespace ninety {

void ScheduleState::end_pass() {
  ++operator_pass;
  if (operator_pass % kOperatorCount != 0) return;
  if (obtuse * 2 <= obtuse_at_round_start)
    effort = effort > 0 ? effort - 1 : 0;
  else if (obtuse * 10 > obtuse_at_round_start * 9)
    ++effort;
  obtuse_at_round_start = obtuse;
}

Operator RandomSchedule::next(const ScheduleState& state) {
  RandomStream rng(seed_, 0x5c4ed, static_cast<uint64_t>(state.operator_pass));
  return static_cast<Operator>(rng.next() % kOperatorCount);
}

}  // namespace ninety
