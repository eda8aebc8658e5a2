// StateFeatures: turns the engine's ScheduleState into the fixed-length,
// roughly unit-scaled vector the nets see. It is stateful on purpose: it
// watches the counters change between calls to learn how the last pass went,
// so the same tracker gives the same features during training (inside the
// environment) and at remesh time (inside the learned schedule), from
// nothing but what the Schedule interface hands over.
#pragma once
#include <array>
#include <string>
#include <vector>

#include "engine/schedule.h"
#include "rl/mlp.h"

namespace ninety::rl {

class StateFeatures {
 public:
  static constexpr int kSize = 5 + 3 * kOperatorCount + 1;
  static std::vector<std::string> names();

  // Starts a fresh episode (a new mesh or a reset).
  void reset();
  // Records that `op` is about to be applied (so the next observe() can
  // credit the counters' change to it).
  void chose(Operator op);
  // The feature vector for `state` (call once per decision, in order).
  Vector observe(const ScheduleState& state);
  // 1 per operator that may be chosen now, 0 for one whose last pass could
  // not attempt a single triangle (the engine's vertex budget blocks
  // ejections at the floor and injections at the ceiling) while the vertex
  // count has not moved since: it would be a wasted pass again.
  Vector allowed() const;

 private:
  bool has_previous_ = false;
  int last_op_ = -1;
  int64_t last_obtuse_ = 0;
  int64_t initial_vertices_ = 0;
  std::array<OperatorCounters, kOperatorCount> previous_{};
  std::array<double, kOperatorCount> last_success_rate_{};
  std::array<int64_t, kOperatorCount> blocked_at_vertices_{};  // -1: not blocked
};

}  // namespace ninety::rl
