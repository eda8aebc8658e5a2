// train_per_patch: trains the per-patch scheduler (patch_schedule.h) as a
// contextual bandit. Every attempt of an operator on a bad triangle is one
// sample: context = the triangle's PatchFeatures, action = the operator,
// reward = 1 when the attempt fixed the triangle, else 0, minus a work cost
// per thousand darts the attempt threw, and (optionally) minus a cost for
// spending the vertex budget: an ejection below the input's vertex count or
// an injection above it costs balance_cost times how far the count already
// is toward the limit, so the budget stays open for the end game. The net regresses the reward of the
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
  double balance_cost = 0.0;                 // see above; 0 = pure fix-or-not
  int minibatch = 128;
  int max_updates_per_pass = 16;
  int max_samples_per_pass = 2000;  // a big mesh's pass is subsampled into the replay buffer
  int replay = 50000;
  std::vector<int> hidden = {32, 32};
  EnvOptions env;  // step budget per episode (as in eval) and engine options
};

struct PatchTrainResult {
  // Per pass index (summed over runs): rewards, successes and attempts of
  // its attempts, and the episodes that ended with it (and were solved).
  struct PassPoint {
    double reward = 0;
    int64_t successes = 0, attempts = 0, episodes_ended = 0, episodes_solved = 0;
  };
  std::vector<PassPoint> curve;
  int64_t episodes = 0, solved = 0, samples = 0;
  std::array<int64_t, kOperatorCount> attempts{}, successes{}, darts{};  // over all runs
  std::vector<double> run_score;  // per run: mean reward per attempt over its last quarter of passes
  int best_run = 0;
  Policy policy;
  double seconds = 0;
};

// The per-patch reward of one attempt of `op` at vertex_balance `balance`
// (the PatchFeatures value: 0 at the ejection floor, 0.5 at the input's
// vertex count, 1 at the injection ceiling).
double patch_reward(bool ok, int64_t darts, Operator op, double balance, const PatchTrainOptions& options);

PatchTrainResult train_per_patch(const PatchTrainOptions& options,
                                 std::shared_ptr<const std::vector<TrainingMesh>> meshes,
                                 const std::function<void(const std::string&)>& progress);

}  // namespace ninety::rl
