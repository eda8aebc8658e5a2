// Learner: one of the seed report's seven configurations, acting on and
// learning from a batch of environments at once. The trainer calls
//   a  = act(s, m)                   for the first states,
//   a' = act(s', m'); learn(s, a, r, end, s', a')   after every batched step,
// so on-policy methods (SARSA, actor-critic) see the action really taken
// next. m are action masks (operators that cannot act right now, see
// StateFeatures::allowed); a learner remembers the masks of the last two
// act() calls for learn(). Each environment keeps its own eligibility trace.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "rl/exploration.h"
#include "rl/mlp.h"

namespace ninety::rl {

struct LearnerOptions {
  double lambda = 0.9;
  double learning_rate = 1e-4;
  double gamma = 0.95;
  // The nets learn rewards divided by 100 (the report's +-100 become +-1),
  // so their outputs and TD errors are O(1); the curves stay in report units.
  double reward_scale = 0.01;
  std::vector<int> hidden = {32, 32};
  ExplorationOptions exploration;
};

class Learner {
 public:
  virtual ~Learner() = default;
  // Actions for the states (columns) among the allowed ones (actions x
  // batch, 1 = allowed; empty = all); `fraction` is training progress in [0, 1].
  virtual std::vector<int> act(const Matrix& states, const Matrix& allowed, double fraction) = 0;
  virtual void learn(const Matrix& states, const std::vector<int>& actions, const Vector& rewards,
                     const std::vector<bool>& episode_end, const Matrix& next_states,
                     const std::vector<int>& next_actions) = 0;
  // The net whose argmax is the learned greedy schedule, and what its
  // outputs are ("q": action values, "actor": action preferences).
  virtual const Mlp& decision_net() const = 0;
  virtual std::string output_kind() const = 0;
};

// The seven configurations, by name.
const std::vector<std::string>& algorithm_names();
// Also accepts "fixed" and "random": the non-learning baselines, for
// reference curves. Throws std::invalid_argument for an unknown name.
std::unique_ptr<Learner> make_learner(const std::string& algorithm, int features, int actions, int batch,
                                      const LearnerOptions& options, uint64_t seed);

}  // namespace ninety::rl
