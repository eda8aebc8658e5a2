// The training loop (see trainer.h).
#include "rl/trainer.h"

#include <algorithm>
#include <chrono>
#include <cstdio>

#include "rl/features.h"

namespace ninety::rl {

TrainResult train(const TrainOptions& options, std::shared_ptr<const std::vector<TrainingMesh>> meshes,
                  const std::function<void(const std::string&)>& progress) {
  const auto start = std::chrono::steady_clock::now();
  const int batch = std::max(1, options.batch);
  const int64_t iterations = std::max<int64_t>(1, options.steps / batch);
  TrainResult result;
  result.batch = batch;
  result.curve.assign(static_cast<std::size_t>(iterations), 0.0);
  double best_score = -1e300;

  for (int run = 0; run < options.runs; ++run) {
    const uint64_t run_seed = options.seed * 1000003ULL + static_cast<uint64_t>(run);
    std::vector<RemeshEnv> envs;
    for (int i = 0; i < batch; ++i) envs.emplace_back(meshes, options.env, run_seed * 7919ULL + static_cast<uint64_t>(i));
    auto learner =
        make_learner(options.algorithm, StateFeatures::kSize, kOperatorCount, batch, options.learner, run_seed);

    auto observe_all = [&] {
      Matrix s(StateFeatures::kSize, batch);
      for (int i = 0; i < batch; ++i) s.col(i) = envs[static_cast<std::size_t>(i)].observation();
      return s;
    };
    auto allowed_all = [&] {
      Matrix m(kOperatorCount, batch);
      for (int i = 0; i < batch; ++i) m.col(i) = envs[static_cast<std::size_t>(i)].allowed();
      return m;
    };
    Matrix states = observe_all();
    std::vector<int> actions = learner->act(states, allowed_all(), 0.0);
    int64_t episodes = 0, solved = 0;
    double tail_reward = 0;
    int64_t tail_steps = 0;
    for (int64_t it = 0; it < iterations; ++it) {
      Vector rewards(batch);
      std::vector<bool> ends(static_cast<std::size_t>(batch));
      for (int i = 0; i < batch; ++i) {
        const auto ui = static_cast<std::size_t>(i);
        const StepOutcome o = envs[ui].step(static_cast<Operator>(actions[ui]));
        rewards[i] = o.reward;
        ends[ui] = o.episode_end;
        episodes += o.episode_end;
        solved += o.solved;
      }
      const double fraction = static_cast<double>(it + 1) / static_cast<double>(iterations);
      Matrix next_states = observe_all();
      std::vector<int> next_actions = learner->act(next_states, allowed_all(), fraction);
      learner->learn(states, actions, rewards, ends, next_states, next_actions);
      states = std::move(next_states);
      actions = std::move(next_actions);
      const double mean = rewards.mean();
      result.curve[static_cast<std::size_t>(it)] += mean / options.runs;
      if (4 * it >= 3 * iterations) {
        tail_reward += mean;
        ++tail_steps;
      }
    }
    const double score = tail_reward / static_cast<double>(std::max<int64_t>(1, tail_steps));
    result.run_score.push_back(score);
    result.episodes += episodes;
    result.solved += solved;
    if (score > best_score) {
      best_score = score;
      result.best_run = run;
      result.policy = Policy{options.algorithm, learner->output_kind(), StateFeatures::names(), learner->decision_net()};
    }
    if (progress) {
      char line[256];
      std::snprintf(line, sizeof line, "%s run %d/%d: %lld episodes, %lld solved, last-quarter reward/step %.3f",
                    options.algorithm.c_str(), run + 1, options.runs, static_cast<long long>(episodes),
                    static_cast<long long>(solved), score);
      progress(line);
    }
  }
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace ninety::rl
