// train: runs one learning configuration for a number of independent runs
// (different seeds) over a batch of environments stepped side by side, and
// records the learning curve (reward per environment step, averaged over
// the batch and over runs) and the policy of the best run.
#pragma once
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "rl/learner.h"
#include "rl/policy_file.h"
#include "rl/remesh_env.h"

namespace ninety::rl {

struct TrainOptions {
  std::string algorithm = "q-eps-decay";
  int64_t steps = 2000;  // environment steps (operator passes) per run, over the whole batch
  int runs = 1;
  int batch = 4;  // environments stepped together, one forward pass per decision
  uint64_t seed = 1;
  LearnerOptions learner;
  EnvOptions env;
};

struct TrainResult {
  std::vector<double> curve;  // per batched iteration: mean reward per env step, averaged over runs
  int batch = 1;
  int64_t episodes = 0, solved = 0;  // finished episodes over all runs, and how many reached zero obtuse
  std::vector<double> run_score;     // per run: mean reward per step over its last quarter
  int best_run = 0;
  Policy policy;  // the decision net of the best run
  double seconds = 0;
};

// `progress` (may be null) gets one line per run.
TrainResult train(const TrainOptions& options, std::shared_ptr<const std::vector<TrainingMesh>> meshes,
                  const std::function<void(const std::string&)>& progress);

}  // namespace ninety::rl
