// train_per_patch: trains the per-patch scheduler (patch_schedule.h) as a
// contextual bandit. Every attempt of an operator on a bad triangle is one
// sample: context = the triangle's PatchFeatures, action = the operator,
// reward = 1 when the attempt fixed the triangle, else 0, minus a work cost
// per thousand darts the attempt threw. The net regresses the reward of the
// action taken (squared error on that output only, Adam, minibatches drawn
// from a replay buffer after every pass), while episodes run through the
// engine's own driver (Remesher::run) exactly as an evaluation run does,
// with epsilon-greedy exploration decaying over the run.
//
// Why a bandit and not the MDP: one pass yields hundreds of decisions with
// their own immediate outcomes, instead of one decision and one reward per
// pass; a triangle's fix is what the run is made of. What it cannot see is
// the longer-term effect of a fix on its neighbours (a fix never makes them
// worse: the operators keep the quality contract) or on the vertex budget.
#pragma once
#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "rl/policy_file.h"
#include "rl/remesh_env.h"

namespace ninety::rl {

struct PatchTrainOptions {
  int64_t steps = 2000;  // engine passes per run, over all its episodes
  int runs = 1;
  uint64_t seed = 1;
  double learning_rate = 1e-3;  // Adam
  double epsilon = 0.5, epsilon_end = 0.05;  // linear decay over the run
  double cost_per_kilodart = 0.05;           // reward -= this * darts / 1000
  int minibatch = 128;
  int max_updates_per_pass = 16;
  int max_samples_per_pass = 2000;  // a big mesh's pass is subsampled into the replay buffer
  int replay = 50000;
  std::vector<int> hidden = {32, 32};
  EnvOptions env;  // step budget per episode (as in eval) and engine options
};

struct PatchTrainResult {
  std::vector<double> curve;  // per pass: mean sample reward of that pass, averaged over runs
  int64_t episodes = 0, solved = 0, samples = 0;
  std::array<int64_t, kOperatorCount> attempts{}, successes{}, darts{};  // over all runs
  std::vector<double> run_score;  // per run: mean reward per attempt over its last quarter of passes
  int best_run = 0;
  Policy policy;
  double seconds = 0;
};

// The per-patch reward of one attempt.
double patch_reward(bool ok, int64_t darts, double cost_per_kilodart);

PatchTrainResult train_per_patch(const PatchTrainOptions& options,
                                 std::shared_ptr<const std::vector<TrainingMesh>> meshes,
                                 const std::function<void(const std::string&)>& progress);

}  // namespace ninety::rl
