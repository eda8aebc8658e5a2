// ActorCritic: a softmax actor (one MLP giving a preference per operator)
// and a state-value critic (a second MLP), both with eligibility traces:
// delta = r + gamma V(s') - V(s); the critic follows grad V, the actor
// grad log pi(a | s), each scaled by delta.
#pragma once
#include "rl/learner.h"

namespace ninety::rl {

class ActorCritic : public Learner {
 public:
  ActorCritic(int features, int actions, int batch, const LearnerOptions& options, uint64_t seed);

  std::vector<int> act(const Matrix& states, const Matrix& allowed, double fraction) override;
  void learn(const Matrix& states, const std::vector<int>& actions, const Vector& rewards,
             const std::vector<bool>& episode_end, const Matrix& next_states,
             const std::vector<int>& next_actions) override;
  const Mlp& decision_net() const override { return actor_; }
  std::string output_kind() const override { return "actor"; }

 private:
  LearnerOptions options_;
  Mlp actor_, critic_;
  Matrix actor_traces_, critic_traces_;  // parameters x batch
  uint64_t seed_;
  uint64_t decisions_ = 0;
  Matrix allowed_states_, allowed_next_;  // masks of the last two act() calls
};

}  // namespace ninety::rl
