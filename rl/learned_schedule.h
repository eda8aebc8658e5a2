// LearnedSchedule: the schedule of a trained policy. It computes the same
// features the training environment did and, among the operators that can
// act (see StateFeatures::allowed), applies the one with the highest action
// value (Q-learning, SARSA) or draws from the actor's softmax (actor-critic:
// its policy is stochastic by design, and its argmax is not what was
// trained), from a stream keyed by (seed, pass) — so a policy file and a
// seed always give the same choices.
#pragma once
#include "engine/schedule.h"
#include "rl/features.h"
#include "rl/policy_file.h"

namespace ninety::rl {

class LearnedSchedule : public Schedule {
 public:
  explicit LearnedSchedule(Policy policy, uint64_t seed = 1, std::string label = "learned")
      : policy_(std::move(policy)), seed_(seed), label_(std::move(label)) {}
  Operator next(const ScheduleState& state) override;
  std::string name() const override { return label_; }
  const Policy& policy() const { return policy_; }

 private:
  Policy policy_;
  uint64_t seed_;
  std::string label_;
  StateFeatures features_;
};

}  // namespace ninety::rl
