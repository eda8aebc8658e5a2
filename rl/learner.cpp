// The learner factory: the seed report's seven configurations by name.
#include "rl/learner.h"

#include <stdexcept>

#include "rl/actor_critic.h"
#include "rl/baseline_learner.h"
#include "rl/td_lambda_learner.h"

namespace ninety::rl {

const std::vector<std::string>& algorithm_names() {
  static const std::vector<std::string> names = {"actor-critic",    "sarsa-softmax", "sarsa-eps-const",
                                                 "sarsa-eps-decay", "q-softmax",     "q-eps-const",
                                                 "q-eps-decay"};
  return names;
}

std::unique_ptr<Learner> make_learner(const std::string& algorithm, int features, int actions, int batch,
                                      const LearnerOptions& options, uint64_t seed) {
  using T = TdLambdaLearner::Target;
  if (algorithm == "actor-critic") return std::make_unique<ActorCritic>(features, actions, batch, options, seed);
  if (algorithm == "fixed" || algorithm == "random")
    return std::make_unique<BaselineLearner>(algorithm == "random", features, actions, seed);
  const std::string prefix = algorithm.substr(0, algorithm.find('-'));
  const std::string policy = algorithm.find('-') == std::string::npos ? "" : algorithm.substr(algorithm.find('-') + 1);
  if (prefix != "sarsa" && prefix != "q") throw std::invalid_argument("unknown algorithm '" + algorithm + "'");
  const T target = prefix == "sarsa" ? T::Sarsa : T::QLearning;
  Exploration exploration;
  if (policy == "softmax")
    exploration = Exploration::Softmax;
  else if (policy == "eps-const")
    exploration = Exploration::EpsilonConstant;
  else if (policy == "eps-decay")
    exploration = Exploration::EpsilonDecaying;
  else
    throw std::invalid_argument("unknown algorithm '" + algorithm + "'");
  return std::make_unique<TdLambdaLearner>(target, exploration, features, actions, batch, options, seed);
}

}  // namespace ninety::rl
