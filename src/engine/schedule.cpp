// The built-in schedules (see schedule.h).
#include "engine/schedule.h"

#include "kernels/random_stream.h"

namespace ninety {

Operator RandomSchedule::next(const ScheduleState& state) {
  RandomStream rng(seed_, 0x5c4ed, static_cast<uint64_t>(state.operator_pass));
  return static_cast<Operator>(rng.next() % kOperatorCount);
}

}  // namespace ninety
