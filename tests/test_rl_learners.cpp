// rl: the seven learners on a toy problem where one action is always right:
// each must come to prefer it, which exercises the traces, the TD targets,
// the exploration schedules and the actor-critic score function end to end.
#include <catch2/catch.hpp>

#include "rl/features.h"
#include "rl/learner.h"

using namespace ninety::rl;

TEST_CASE("rl: every configuration learns a one-state bandit") {
  // State: a constant feature vector; action 2 pays 1 and ends the episode,
  // the others pay 0 and continue. The greedy choice must become action 2.
  const int features = 3, actions = 5, batch = 4;
  for (const std::string& algo : algorithm_names()) {
    LearnerOptions opt;
    opt.learning_rate = 0.05;
    opt.reward_scale = 1.0;
    opt.hidden = {8};
    auto learner = make_learner(algo, features, actions, batch, opt, 7);
    Matrix s = Matrix::Ones(features, batch);
    std::vector<int> a = learner->act(s, Matrix(), 0.0);
    const int steps = 600;
    for (int t = 0; t < steps; ++t) {
      Vector r(batch);
      std::vector<bool> end(batch);
      for (int i = 0; i < batch; ++i) {
        r[i] = a[static_cast<std::size_t>(i)] == 2 ? 1.0 : 0.0;
        end[static_cast<std::size_t>(i)] = a[static_cast<std::size_t>(i)] == 2;
      }
      std::vector<int> next = learner->act(s, Matrix(), static_cast<double>(t + 1) / steps);
      learner->learn(s, a, r, end, s, next);
      a = next;
    }
    const Matrix out = learner->decision_net().forward(Matrix::Ones(features, 1));
    INFO(algo);
    Eigen::Index best = 0;
    out.col(0).maxCoeff(&best);
    CHECK(best == 2);
  }
}

TEST_CASE("rl: an unknown algorithm name is refused") {
  CHECK_THROWS_AS(make_learner("sarsa-greedy", 3, 5, 1, LearnerOptions{}, 1), std::invalid_argument);
  CHECK_THROWS_AS(make_learner("ppo", 3, 5, 1, LearnerOptions{}, 1), std::invalid_argument);
}

TEST_CASE("rl: learners never choose a masked operator") {
  const int features = 3, actions = 5, batch = 3;
  Matrix allowed = Matrix::Ones(actions, batch);
  allowed(1, 0) = allowed(3, 0) = 0;  // env 0: no ejections
  allowed.col(2).setZero();
  allowed(4, 2) = 1;  // env 2: only repeller injection
  for (const std::string& algo : algorithm_names()) {
    auto learner = make_learner(algo, features, actions, batch, LearnerOptions{}, 3);
    for (int t = 0; t < 200; ++t) {
      const auto a = learner->act(Matrix::Random(features, batch), allowed, t / 200.0);
      for (int i = 0; i < batch; ++i) CHECK(allowed(a[static_cast<std::size_t>(i)], i) == 1.0);
    }
  }
}

TEST_CASE("rl: the fixed baseline replays the engine's fixed order from the features") {
  auto fixed = make_learner("fixed", StateFeatures::kSize, ninety::kOperatorCount, 1, LearnerOptions{}, 1);
  StateFeatures f;
  f.reset();
  ninety::ScheduleState s;
  s.obtuse = s.obtuse_initial = 10;
  s.vertices = 100;
  for (int pass = 0; pass < 12; ++pass) {
    s.operator_pass = pass;
    const Matrix x = f.observe(s);
    const int a = fixed->act(x, Matrix(), 0.0)[0];
    CHECK(a == pass % ninety::kOperatorCount);
    f.chose(static_cast<ninety::Operator>(a));
    s.counters[static_cast<std::size_t>(a)].attempts += 1;
  }
}
