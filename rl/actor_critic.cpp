// Actor-critic(lambda) (see actor_critic.h).
#include "rl/actor_critic.h"

namespace ninety::rl {

namespace {
std::vector<int> layer_sizes(int features, const std::vector<int>& hidden, int outputs) {
  std::vector<int> sizes = {features};
  sizes.insert(sizes.end(), hidden.begin(), hidden.end());
  sizes.push_back(outputs);
  return sizes;
}
}  // namespace

ActorCritic::ActorCritic(int features, int actions, int batch, const LearnerOptions& options, uint64_t seed)
    : options_(options),
      actor_(layer_sizes(features, options.hidden, actions), seed),
      critic_(layer_sizes(features, options.hidden, 1), seed ^ 0xc41c),
      seed_(seed) {
  actor_traces_ = Matrix::Zero(actor_.parameter_count(), batch);
  critic_traces_ = Matrix::Zero(critic_.parameter_count(), batch);
}

std::vector<int> ActorCritic::act(const Matrix& states, const Matrix& allowed, double /*fraction*/) {
  allowed_states_ = allowed_next_;
  allowed_next_ = allowed;
  const Matrix preferences = actor_.forward(states);
  std::vector<int> actions(static_cast<std::size_t>(states.cols()));
  for (Eigen::Index i = 0; i < states.cols(); ++i) {
    RandomStream rng(seed_, 0xac7, decisions_, static_cast<uint64_t>(i));
    actions[static_cast<std::size_t>(i)] = sample(softmax_column(preferences, i, 1.0, allowed), rng);
  }
  ++decisions_;
  return actions;
}

void ActorCritic::learn(const Matrix& states, const std::vector<int>& actions, const Vector& rewards,
                        const std::vector<bool>& episode_end, const Matrix& next_states,
                        const std::vector<int>& /*next_actions*/) {
  Mlp::Cache actor_cache, critic_cache;
  const Matrix preferences = actor_.forward(states, actor_cache);
  const Matrix value = critic_.forward(states, critic_cache);
  const Matrix value_next = critic_.forward(next_states);
  Vector actor_step = Vector::Zero(actor_.parameter_count());
  Vector critic_step = Vector::Zero(critic_.parameter_count());
  const Matrix one = Matrix::Ones(1, 1);
  for (Eigen::Index i = 0; i < states.cols(); ++i) {
    const auto ui = static_cast<std::size_t>(i);
    double target = options_.reward_scale * rewards[i];
    if (!episode_end[ui]) target += options_.gamma * value_next(0, i);
    const double delta = target - value(0, i);

    Mlp::Cache critic_single, actor_single;
    for (const Matrix& a : critic_cache.activations) critic_single.activations.push_back(a.col(i));
    for (const Matrix& a : actor_cache.activations) actor_single.activations.push_back(a.col(i));
    // d log softmax(a) / d preferences = one_hot(a) - pi (pi over the allowed actions).
    Matrix score = -softmax_column(preferences, i, 1.0, allowed_states_);
    score(actions[ui], 0) += 1.0;
    const double decay = options_.gamma * options_.lambda;
    critic_traces_.col(i) = decay * critic_traces_.col(i) + critic_.backward(critic_single, one);
    actor_traces_.col(i) = decay * actor_traces_.col(i) + actor_.backward(actor_single, score);
    critic_step += delta * critic_traces_.col(i);
    actor_step += delta * actor_traces_.col(i);
    if (episode_end[ui]) {
      critic_traces_.col(i).setZero();
      actor_traces_.col(i).setZero();
    }
  }
  critic_.parameters() += options_.learning_rate * critic_step;
  actor_.parameters() += options_.learning_rate * actor_step;
}

}  // namespace ninety::rl
