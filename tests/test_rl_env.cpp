// rl: the remeshing MDP — rewards follow the seed report, the budget ends an
// episode with -100 and a fresh mesh, features are bounded, and the
// environment's bookkeeping matches the engine's own driver.
#include <catch2/catch.hpp>

#include "engine/remesher.h"
#include "generate/implicit_shapes.h"
#include "mesh/random_stream.h"
#include "rl/features.h"
#include "rl/remesh_env.h"

using namespace ninety;
using namespace ninety::rl;

namespace {
std::shared_ptr<const std::vector<TrainingMesh>> one_mesh() {
  return std::make_shared<const std::vector<TrainingMesh>>(
      std::vector<TrainingMesh>{{"sphere", generate::shape_by_triangle_count(generate::Shape::Sphere, 300, 3)}});
}
}  // namespace

TEST_CASE("rl: environment rewards and step budget") {
  EnvOptions opt;
  opt.min_budget = opt.max_budget = 4;  // four passes, then -100 and a new episode
  opt.remesh.quiet = true;
  RemeshEnv env(one_mesh(), opt, 1);
  int64_t solved = 0, ends = 0;
  for (int step = 1; step <= 12; ++step) {
    const Vector& f = env.observation();
    REQUIRE(f.size() == StateFeatures::kSize);
    for (Eigen::Index i = 0; i < f.size(); ++i) {
      CHECK(f[i] >= 0.0);
      CHECK(f[i] <= 1.0);
    }
    // Injection removes bad triangles on this mesh at first, relocation less so.
    const StepOutcome o = env.step(Operator::Relocation);
    const double base = o.reward - (o.solved ? 100.0 : 0.0) - (o.episode_end && !o.solved ? -100.0 : 0.0);
    CHECK((base == 0.0 || base == 1.0));
    if (o.episode_end) {
      ++ends;
      solved += o.solved;
      if (!o.solved) CHECK(o.reward <= -99.0);
    }
  }
  CHECK(ends >= 2);  // the 4-pass budget ended (or solved) episodes at least twice in 12 steps
  CHECK(env.episodes() == ends);
}

TEST_CASE("rl: the environment makes the same passes as Remesher::run with the fixed order") {
  const auto meshes = one_mesh();
  EnvOptions opt;
  opt.min_budget = opt.max_budget = 10;
  opt.remesh.quiet = true;
  RemeshEnv env(meshes, opt, 2);
  // The env re-draws the engine seed per episode; replay that seed in a plain run.
  std::vector<int64_t> env_obtuse;
  for (int k = 0; k < 10; ++k) {
    const StepOutcome o = env.step(static_cast<Operator>(k % kOperatorCount));
    env_obtuse.push_back(o.obtuse_after);
    if (o.episode_end) break;
  }
  // The same engine seed the env drew for episode 0 (see RemeshEnv::start_episode).
  RandomStream rng(2, 0xe915, 0);
  rng.next();
  RemeshOptions plain = opt.remesh;
  plain.seed = rng.next();
  plain.max_passes = 2;  // two rounds = 10 passes
  Remesher remesher(meshes->front().mesh, plain);
  std::vector<int64_t> run_obtuse;
  remesher.on_pass = [&](const PassResult& pass, const ScheduleState&) { run_obtuse.push_back(pass.obtuse_after); };
  FixedSchedule fixed;
  remesher.run(fixed);
  CHECK(run_obtuse == env_obtuse);
  CHECK(step_budget(opt, 100000) == 10);
  EnvOptions scaled;
  CHECK(step_budget(scaled, 400) == 40);  // 0.1 passes per vertex
  CHECK(step_budget(scaled, 10) == scaled.min_budget);
  CHECK(step_budget(scaled, 1000000) == scaled.max_budget);
  CHECK(!env_obtuse.empty());
  for (std::size_t i = 1; i < env_obtuse.size(); ++i) CHECK(env_obtuse[i] <= env_obtuse[i - 1]);
}

TEST_CASE("rl: features see the last pass through the counters") {
  StateFeatures f;
  f.reset();
  ScheduleState s;
  s.obtuse = s.obtuse_initial = 100;
  s.vertices = 500;
  Vector first = f.observe(s);
  CHECK(first[0] == Approx(1.0));
  f.chose(Operator::Injection);
  s.counters[2].attempts = 10;
  s.counters[2].successes = 4;
  s.obtuse = 90;
  s.operator_pass = 1;
  Vector second = f.observe(s);
  CHECK(second[0] == Approx(0.9));
  CHECK(second[5 + 2] == Approx(6.0 / 11.0));           // failed / (attempts + 1)
  CHECK(second[5 + kOperatorCount + 2] == Approx(0.4));  // last injection pass: 4 of 10
  CHECK(second[5 + 2 * kOperatorCount + 2] == 1.0);      // last operator one-hot
  CHECK(second[StateFeatures::kSize - 1] == 1.0);        // improved
  CHECK(second[4] == Approx(0.5));                       // vertex count unchanged
  s.vertices = 480;                                      // 4% fewer: at the ejection floor
  CHECK(f.observe(s)[4] == Approx(0.0));
}

TEST_CASE("rl: an operator whose pass could not attempt anything is masked until the vertex count moves") {
  StateFeatures f;
  f.reset();
  ScheduleState s;
  s.obtuse = s.obtuse_initial = 10;
  s.vertices = 100;
  f.observe(s);
  CHECK(f.allowed().sum() == kOperatorCount);
  f.chose(Operator::Ejection);  // at the vertex floor: zero attempts
  s.operator_pass = 1;
  f.observe(s);
  CHECK(f.allowed()[1] == 0.0);
  CHECK(f.allowed().sum() == kOperatorCount - 1);
  f.chose(Operator::Injection);  // adds a vertex
  s.counters[2].attempts = 3;
  s.counters[2].successes = 1;
  s.vertices = 101;
  s.operator_pass = 2;
  f.observe(s);
  CHECK(f.allowed()[1] == 1.0);
}
