// The per-patch bandit trainer (see patch_trainer.h).
#include "rl/patch_trainer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "engine/remesher.h"
#include "mesh/random_stream.h"
#include "rl/patch_schedule.h"

namespace ninety::rl {

namespace {

// Adam over the net's flat parameter vector.
struct Adam {
  Vector m, v;
  int64_t t = 0;
  void step(Vector& params, const Vector& gradient, double lr) {
    constexpr double b1 = 0.9, b2 = 0.999, eps = 1e-8;
    if (m.size() != params.size()) {
      m = Vector::Zero(params.size());
      v = Vector::Zero(params.size());
    }
    ++t;
    m = b1 * m + (1 - b1) * gradient;
    v = b2 * v + (1 - b2) * gradient.cwiseProduct(gradient);
    const double c1 = 1 - std::pow(b1, static_cast<double>(t)), c2 = 1 - std::pow(b2, static_cast<double>(t));
    params.array() -= lr * (m.array() / c1) / ((v.array() / c2).sqrt() + eps);
  }
};

const int kBalance = [] {
  const auto names = PatchFeatures::names();
  return static_cast<int>(std::find(names.begin(), names.end(), "vertex_balance") - names.begin());
}();

struct Replay {
  Matrix x;
  std::vector<int> action;
  std::vector<double> reward;
  int64_t size = 0, next = 0;
  explicit Replay(int capacity) : x(PatchFeatures::kSize, capacity), action(capacity), reward(capacity) {}
  void add(const Vector& f, int a, double r) {
    const auto i = static_cast<Eigen::Index>(next);
    x.col(i) = f;
    action[static_cast<std::size_t>(i)] = a;
    reward[static_cast<std::size_t>(i)] = r;
    next = (next + 1) % x.cols();
    size = std::min<int64_t>(size + 1, x.cols());
  }
};

}  // namespace

double patch_reward(bool ok, int64_t darts, Operator op, double balance, const PatchTrainOptions& options) {
  double r = (ok ? 1.0 : 0.0) - options.cost_per_kilodart * static_cast<double>(darts) / 1000.0;
  // Only a committed edit spends budget.
  const bool removes = op == Operator::Ejection || op == Operator::AttractorEjection;
  const bool adds = op == Operator::Injection || op == Operator::RepellerInjection;
  if (ok && removes) r -= options.balance_cost * std::max(0.0, 1.0 - 2.0 * balance);
  if (ok && adds) r -= options.balance_cost * std::max(0.0, 2.0 * balance - 1.0);
  return r;
}

PatchTrainResult train_per_patch(const PatchTrainOptions& options,
                                 std::shared_ptr<const std::vector<TrainingMesh>> meshes,
                                 const std::function<void(const std::string&)>& progress) {
  const auto start = std::chrono::steady_clock::now();
  PatchTrainResult result;
  const int64_t steps = std::max<int64_t>(1, options.steps);
  result.curve.assign(static_cast<std::size_t>(steps), PatchTrainResult::PassPoint{});
  double best_score = -1e300;

  for (int run = 0; run < options.runs; ++run) {
    const uint64_t run_seed = options.seed * 1000003ULL + static_cast<uint64_t>(run);
    PatchSchedule schedule(make_patch_policy(options.hidden, run_seed), run_seed, "per-patch");
    Mlp& net = schedule.policy().net;
    Adam adam;
    Replay replay(std::max(options.minibatch, options.replay));
    int64_t pass = 0, episodes = 0, solved = 0, updates = 0;
    double tail_reward = 0;
    int64_t tail_samples = 0;
    // This pass's samples, subsampled into the replay buffer.
    std::vector<std::pair<Vector, std::pair<int, double>>> fresh;
    double pass_reward = 0;
    int64_t pass_samples = 0, pass_successes = 0;
    schedule.on_sample = [&](const Vector& f, Operator op, bool ok, int64_t darts) {
      const double r = patch_reward(ok, darts, op, f[kBalance], options);
      fresh.push_back({f, {static_cast<int>(op), r}});
      pass_reward += r;
      ++pass_samples;
      pass_successes += ok;
      result.attempts[static_cast<std::size_t>(op)] += 1;
      result.successes[static_cast<std::size_t>(op)] += ok;
      result.darts[static_cast<std::size_t>(op)] += darts;
    };

    while (pass < steps) {
      RandomStream rng(run_seed, 0xe915, static_cast<uint64_t>(episodes));
      const TrainingMesh& m = (*meshes)[static_cast<std::size_t>(rng.next() % meshes->size())];
      RemeshOptions opt = options.env.remesh;
      opt.seed = rng.next();
      const int budget = step_budget(options.env, static_cast<int64_t>(m.mesh.num_vertices()));
      opt.max_passes = (budget + kOperatorCount - 1) / kOperatorCount;
      Remesher remesher(m.mesh, opt);
      remesher.should_stop = [&] { return pass >= steps; };
      remesher.on_pass = [&](const PassResult&, const ScheduleState&) {
        // Into the replay buffer: all of a small pass, an even sample of a big one.
        const std::size_t n = fresh.size(), keep = static_cast<std::size_t>(options.max_samples_per_pass);
        for (std::size_t i = 0; i < n; ++i)
          if (n <= keep || (i * keep) / n != ((i + 1) * keep) / n) replay.add(fresh[i].first, fresh[i].second.first,
                                                                                fresh[i].second.second);
        fresh.clear();
        auto& point = result.curve[static_cast<std::size_t>(pass)];
        point.reward += pass_reward;
        point.successes += pass_successes;
        point.attempts += pass_samples;
        if (4 * pass >= 3 * steps) {
          tail_reward += pass_reward;
          tail_samples += pass_samples;
        }
        result.samples += pass_samples;
        const int64_t wanted = (pass_samples + options.minibatch - 1) / options.minibatch;
        const int64_t count = std::min<int64_t>(options.max_updates_per_pass, wanted);
        pass_reward = 0;
        pass_samples = 0;
        pass_successes = 0;
        for (int64_t u = 0; u < count && replay.size >= options.minibatch; ++u, ++updates) {
          RandomStream pick(run_seed, 0xb0f, static_cast<uint64_t>(updates));
          Matrix x(PatchFeatures::kSize, options.minibatch);
          std::vector<std::pair<int, double>> target(static_cast<std::size_t>(options.minibatch));
          for (int b = 0; b < options.minibatch; ++b) {
            const auto i = static_cast<Eigen::Index>(pick.next() % static_cast<uint64_t>(replay.size));
            x.col(b) = replay.x.col(i);
            target[static_cast<std::size_t>(b)] = {replay.action[static_cast<std::size_t>(i)],
                                                   replay.reward[static_cast<std::size_t>(i)]};
          }
          Mlp::Cache cache;
          const Matrix q = net.forward(x, cache);
          // Squared error on the taken action's output, averaged over the minibatch.
          Matrix g = Matrix::Zero(q.rows(), q.cols());
          for (int b = 0; b < options.minibatch; ++b) {
            const auto& [a, r] = target[static_cast<std::size_t>(b)];
            g(a, b) = (q(a, b) - r) / options.minibatch;
          }
          adam.step(net.parameters(), net.backward(cache, g), options.learning_rate);
        }
        ++pass;
        const double fraction = static_cast<double>(pass) / static_cast<double>(steps);
        schedule.epsilon = options.epsilon + (options.epsilon_end - options.epsilon) * fraction;
      };
      schedule.epsilon =
          options.epsilon + (options.epsilon_end - options.epsilon) * static_cast<double>(pass) / static_cast<double>(steps);
      const RemeshReport report = remesher.run(schedule);
      ++episodes;
      solved += report.out.obtuse == 0;
      if (pass > 0 && report.stop_reason != "interrupted") {
        auto& point = result.curve[static_cast<std::size_t>(pass - 1)];
        ++point.episodes_ended;
        point.episodes_solved += report.out.obtuse == 0;
      }
      if (progress && episodes % 10 == 0) {
        std::string line = "per-patch run " + std::to_string(run + 1) + ": " + std::to_string(pass) + " passes, " +
                           std::to_string(episodes) + " episodes, " + std::to_string(solved) + " solved; attempts/success/darts:";
        for (int k = 0; k < kOperatorCount; ++k) {
          const auto uk = static_cast<std::size_t>(k);
          char cell[96];
          std::snprintf(cell, sizeof cell, " %s %lld/%.2f/%.0f", operator_name(static_cast<Operator>(k)),
                        static_cast<long long>(result.attempts[uk]),
                        result.attempts[uk] ? static_cast<double>(result.successes[uk]) / static_cast<double>(result.attempts[uk]) : 0.0,
                        result.attempts[uk] ? static_cast<double>(result.darts[uk]) / static_cast<double>(result.attempts[uk]) : 0.0);
          line += cell;
        }
        progress(line);
      }
    }
    const double score = tail_reward / static_cast<double>(std::max<int64_t>(1, tail_samples));
    result.run_score.push_back(score);
    result.episodes += episodes;
    result.solved += solved;
    if (score > best_score) {
      best_score = score;
      result.best_run = run;
      result.policy = schedule.policy();
    }
    if (progress) {
      char line[256];
      std::snprintf(line, sizeof line,
                    "per-patch run %d/%d: %lld passes, %lld episodes, %lld solved, %lld updates, last-quarter "
                    "reward/attempt %.3f",
                    run + 1, options.runs, static_cast<long long>(pass), static_cast<long long>(episodes),
                    static_cast<long long>(solved), static_cast<long long>(updates), score);
      progress(line);
    }
  }
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace ninety::rl
