// TdLambdaLearner: action values Q(s, .) from one MLP (one output per
// operator), learned with SARSA(lambda) or Watkins' Q(lambda) under
// softmax or epsilon-greedy exploration.
#pragma once
#include "rl/learner.h"

namespace ninety::rl {

class TdLambdaLearner : public Learner {
 public:
  enum class Target { Sarsa, QLearning };
  TdLambdaLearner(Target target, Exploration exploration, int features, int actions, int batch,
                  const LearnerOptions& options, uint64_t seed);

  std::vector<int> act(const Matrix& states, const Matrix& allowed, double fraction) override;
  void learn(const Matrix& states, const std::vector<int>& actions, const Vector& rewards,
             const std::vector<bool>& episode_end, const Matrix& next_states,
             const std::vector<int>& next_actions) override;
  const Mlp& decision_net() const override { return q_; }
  std::string output_kind() const override { return "q"; }

 private:
  Target target_;
  Exploration exploration_;
  LearnerOptions options_;
  Mlp q_;
  Matrix traces_;  // parameters x batch
  uint64_t seed_;
  uint64_t decisions_ = 0;
  Matrix allowed_states_, allowed_next_;  // masks of the last two act() calls
  std::vector<bool> last_greedy_;
};

}  // namespace ninety::rl
