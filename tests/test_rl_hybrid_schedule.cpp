// rl: the hybrid schedule (rl/hybrid_schedule.h) is the fixed order, pass
// for pass, during its fixed rounds, then hands every bad triangle to the
// per-patch policy; it is deterministic across thread counts, and
// `--schedule hybrid` is the built-in policy after one fixed round.
#include <catch2/catch.hpp>

#include <numeric>

#include "engine/remesher.h"
#include "generate/implicit_shapes.h"
#include "rl/hybrid_schedule.h"
#include "rl/schedule_factory.h"

using namespace ninety;
using namespace ninety::rl;

namespace {

struct Trace {
  std::vector<Operator> ops;
  std::vector<std::array<OperatorCounters, kOperatorCount>> passes;
  std::vector<double> x;
};

bool same_pass(const std::array<OperatorCounters, kOperatorCount>& a,
               const std::array<OperatorCounters, kOperatorCount>& b) {
  for (int k = 0; k < kOperatorCount; ++k)
    if (a[k].attempts != b[k].attempts || a[k].successes != b[k].successes) return false;
  return true;
}

Trace run(Schedule& schedule, const FlatMesh& mesh, int threads, int max_passes) {
  RemeshOptions opt;
  opt.max_passes = max_passes;
  opt.quiet = true;
  opt.threads = threads;
  opt.seed = 4;
  Remesher remesher(mesh, opt);
  Trace t;
  remesher.on_pass = [&](const PassResult& pass, const ScheduleState&) {
    t.ops.push_back(pass.op);
    t.passes.push_back(pass.by_operator);
  };
  remesher.run(schedule);
  t.x = remesher.result().x;
  return t;
}

int64_t chosen(const HybridSchedule& s) {
  if (!s.learned()) return 0;  // never reached the handoff
  const auto& c = s.learned()->chosen;
  return std::accumulate(c.begin(), c.end(), int64_t{0});
}

}  // namespace

TEST_CASE("rl: the hybrid schedule runs the fixed order for its fixed rounds, then the per-patch policy") {
  const FlatMesh mesh = generate::shape_by_triangle_count(generate::Shape::GyroidBall, 3000, 2);
  FixedSchedule fixed;
  const Trace reference = run(fixed, mesh, 1, 4);
  REQUIRE(reference.passes.size() > static_cast<std::size_t>(kOperatorCount));  // not solved in one round

  auto hybrid_ptr = make_schedule("hybrid", 4);
  auto& hybrid = dynamic_cast<HybridSchedule&>(*hybrid_ptr);
  CHECK(hybrid.name() == "hybrid");
  const Trace mixed = run(hybrid, mesh, 1, 4);
  REQUIRE(mixed.passes.size() > static_cast<std::size_t>(kOperatorCount));
  for (int p = 0; p < kOperatorCount * kHybridFixedRounds; ++p) {
    CHECK(mixed.ops[p] == reference.ops[p]);
    CHECK(same_pass(mixed.passes[p], reference.passes[p]));
  }
  // After the handoff the policy chooses per triangle, several operators in one pass.
  CHECK(chosen(hybrid) > 0);
  bool several = false;
  for (std::size_t p = kOperatorCount * kHybridFixedRounds; p < mixed.passes.size(); ++p) {
    int used = 0;
    for (const auto& c : mixed.passes[p]) used += c.attempts > 0;
    several = several || used > 1;
  }
  CHECK(several);

  // Within the fixed rounds nothing is chosen: one round only is the fixed run.
  auto one_round = make_schedule("hybrid", 4);
  const Trace short_run = run(*one_round, mesh, 1, 1);
  CHECK(chosen(dynamic_cast<HybridSchedule&>(*one_round)) == 0);
  CHECK(short_run.x == run(fixed, mesh, 1, 1).x);

  CHECK(dynamic_cast<HybridSchedule&>(*one_round).learned() == nullptr);  // the policy is made at the handoff

  // Deterministic: the same run with 2 threads, with a fresh schedule, and
  // with the same schedule object again (a second run starts afresh).
  const Trace two = run(*make_schedule("hybrid", 4), mesh, 2, 4);
  CHECK(two.x == mixed.x);
  CHECK(two.ops == mixed.ops);
  CHECK(run(hybrid, mesh, 1, 4).x == mixed.x);
}
