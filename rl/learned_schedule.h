// LearnedSchedule: the greedy schedule of a trained policy. It computes the
// same features the training environment did and applies the operator with
// the highest net output among the operators that can act (see
// StateFeatures::allowed); no randomness, so a policy file always makes the
// same choices on the same run.
#pragma once
#include "engine/schedule.h"
#include "rl/features.h"
#include "rl/policy_file.h"

namespace ninety::rl {

class LearnedSchedule : public Schedule {
 public:
  explicit LearnedSchedule(Policy policy, std::string label = "learned")
      : policy_(std::move(policy)), label_(std::move(label)) {}
  Operator next(const ScheduleState& state) override;
  std::string name() const override { return label_; }
  const Policy& policy() const { return policy_; }

 private:
  Policy policy_;
  std::string label_;
  StateFeatures features_;
};

}  // namespace ninety::rl
