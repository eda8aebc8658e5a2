// BaselineLearner: the fixed order and the uniformly random order run
// through the training loop without learning, so the learning curves can be
// read against what the non-learned schedules earn in the same episodes.
// Fixed follows the last-operator feature (next = last + 1, relocation at
// an episode's start), exactly the engine's FixedSchedule; neither looks
// at masks, as the engine's schedules do not.
#pragma once
#include "rl/learner.h"

namespace ninety::rl {

class BaselineLearner : public Learner {
 public:
  BaselineLearner(bool random, int features, int actions, uint64_t seed);

  std::vector<int> act(const Matrix& states, const Matrix& allowed, double fraction) override;
  void learn(const Matrix&, const std::vector<int>&, const Vector&, const std::vector<bool>&, const Matrix&,
             const std::vector<int>&) override {}
  const Mlp& decision_net() const override { return none_; }
  std::string output_kind() const override { return "baseline"; }

 private:
  bool random_;
  int actions_;
  uint64_t seed_, decisions_ = 0;
  Mlp none_;
};

}  // namespace ninety::rl
