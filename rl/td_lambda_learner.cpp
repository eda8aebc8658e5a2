// SARSA(lambda) and Watkins' Q(lambda) with an MLP (see td_lambda_learner.h).
// Per environment i: delta_i = r_i + gamma * Q(s'_i, a'_i or argmax) - Q(s_i, a_i),
// e_i = gamma * lambda * e_i + grad Q(s_i, a_i), theta += alpha * sum_i delta_i e_i.
// Watkins cuts the trace after an exploratory action, since the greedy
// target no longer describes what the agent does.
#include "rl/td_lambda_learner.h"

namespace ninety::rl {

TdLambdaLearner::TdLambdaLearner(Target target, Exploration exploration, int features, int actions, int batch,
                                 const LearnerOptions& options, uint64_t seed)
    : target_(target), exploration_(exploration), options_(options), seed_(seed) {
  std::vector<int> sizes = {features};
  sizes.insert(sizes.end(), options.hidden.begin(), options.hidden.end());
  sizes.push_back(actions);
  q_ = Mlp(sizes, seed);
  traces_ = Matrix::Zero(q_.parameter_count(), batch);
  last_greedy_.assign(static_cast<std::size_t>(batch), true);
}

std::vector<int> TdLambdaLearner::act(const Matrix& states, const Matrix& allowed, double fraction) {
  allowed_states_ = allowed_next_;
  allowed_next_ = allowed;
  const Matrix q = q_.forward(states);  // one batched forward for every environment
  std::vector<int> actions(static_cast<std::size_t>(states.cols()));
  for (Eigen::Index i = 0; i < states.cols(); ++i) {
    RandomStream rng(seed_, 0xac7, decisions_, static_cast<uint64_t>(i));
    bool greedy = true;
    actions[static_cast<std::size_t>(i)] = explore(exploration_, options_.exploration, q, allowed, i, fraction, rng, greedy);
    last_greedy_[static_cast<std::size_t>(i)] = greedy;
  }
  ++decisions_;
  return actions;
}

void TdLambdaLearner::learn(const Matrix& states, const std::vector<int>& actions, const Vector& rewards,
                            const std::vector<bool>& episode_end, const Matrix& next_states,
                            const std::vector<int>& next_actions) {
  Mlp::Cache cache;
  const Matrix q = q_.forward(states, cache);
  const Matrix q_next = q_.forward(next_states);
  const Eigen::Index batch = states.cols();
  Vector step = Vector::Zero(q_.parameter_count());
  Matrix one_hot = Matrix::Zero(q.rows(), 1);
  for (Eigen::Index i = 0; i < batch; ++i) {
    const auto ui = static_cast<std::size_t>(i);
    double target = options_.reward_scale * rewards[i];
    if (!episode_end[ui]) {
      const double next = target_ == Target::Sarsa ? q_next(next_actions[ui], i)
                                                   : q_next(argmax_column(q_next, i, allowed_next_), i);
      target += options_.gamma * next;
    }
    const double delta = target - q(actions[ui], i);
    // The gradient of Q(s_i, a_i) alone: backward through column i only.
    Mlp::Cache single;
    for (const Matrix& a : cache.activations) single.activations.push_back(a.col(i));
    one_hot.setZero();
    one_hot(actions[ui], 0) = 1.0;
    traces_.col(i) = options_.gamma * options_.lambda * traces_.col(i) + q_.backward(single, one_hot);
    step += delta * traces_.col(i);
    const bool cut = target_ == Target::QLearning && !last_greedy_[ui];
    if (episode_end[ui] || cut) traces_.col(i).setZero();
  }
  q_.parameters() += options_.learning_rate * step;
}

}  // namespace ninety::rl
