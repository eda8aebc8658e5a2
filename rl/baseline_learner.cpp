// The non-learning baselines (see baseline_learner.h).
#include "rl/baseline_learner.h"

#include "mesh/random_stream.h"
#include "rl/features.h"

namespace ninety::rl {

BaselineLearner::BaselineLearner(bool random, int features, int actions, uint64_t seed)
    : random_(random), actions_(actions), seed_(seed), none_({features, actions}, seed) {}

std::vector<int> BaselineLearner::act(const Matrix& states, const Matrix& /*allowed*/, double /*fraction*/) {
  std::vector<int> out(static_cast<std::size_t>(states.cols()));
  // Where StateFeatures puts the one-hot of the last operator.
  const Eigen::Index last_op = 5 + 2 * static_cast<Eigen::Index>(actions_);
  for (Eigen::Index i = 0; i < states.cols(); ++i) {
    int a = 0;
    if (random_) {
      RandomStream rng(seed_, 0xba5e, decisions_, static_cast<uint64_t>(i));
      a = static_cast<int>(rng.next() % static_cast<uint64_t>(actions_));
    } else {
      for (int k = 0; k < actions_; ++k)
        if (states(last_op + k, i) > 0.5) a = (k + 1) % actions_;
    }
    out[static_cast<std::size_t>(i)] = a;
  }
  ++decisions_;
  return out;
}

}  // namespace ninety::rl
