// rl: read-outs of a per-patch policy beyond the argmax. The softmax
// read-out (`FILE.json@softmax=T`) gives the same run with 1, 2 and 3
// threads and for the same seed, mixes operators more than the argmax at a
// high temperature and is the argmax at a vanishing one; bad suffixes give
// a clear error. An averaged policy file (`ninety average`, rl/mlp_average.h)
// of one net with itself decides exactly as that net.
#include <catch2/catch.hpp>

#include <algorithm>
#include <fstream>
#include <iterator>

#include "engine/remesher.h"
#include "generate/implicit_shapes.h"
#include "mesh/input_error.h"
#include "rl/builtin_policy.h"
#include "rl/mlp_average.h"
#include "rl/patch_schedule.h"
#include "rl/policy_file.h"
#include "rl/schedule_factory.h"
#include "test_support.h"

using namespace ninety;
using namespace ninety::rl;

namespace {

struct Trace {
  std::vector<std::array<OperatorCounters, kOperatorCount>> passes;
  std::vector<double> x;
  int64_t obtuse = 0;
  bool operator==(const Trace& o) const {
    if (passes.size() != o.passes.size() || x != o.x || obtuse != o.obtuse) return false;
    for (std::size_t p = 0; p < passes.size(); ++p)
      for (int k = 0; k < kOperatorCount; ++k)
        if (passes[p][k].attempts != o.passes[p][k].attempts || passes[p][k].successes != o.passes[p][k].successes)
          return false;
    return true;
  }
};

Trace run(Schedule& schedule, const FlatMesh& mesh, int threads) {
  RemeshOptions opt;
  opt.max_passes = 5;
  opt.quiet = true;
  opt.threads = threads;
  opt.seed = 2;
  Remesher remesher(mesh, opt);
  Trace t;
  remesher.on_pass = [&](const PassResult& pass, const ScheduleState&) { t.passes.push_back(pass.by_operator); };
  t.obtuse = remesher.run(schedule).out.obtuse;
  t.x = remesher.result().x;
  return t;
}

// How many operators were chosen at least once.
int operators_used(const Schedule& s) {
  const auto& chosen = dynamic_cast<const PatchSchedule&>(s).chosen;
  return static_cast<int>(std::count_if(chosen.begin(), chosen.end(), [](int64_t n) { return n > 0; }));
}

}  // namespace

TEST_CASE("rl: the softmax read-out of a per-patch policy is deterministic and ends in the argmax") {
  const auto dir = test::fresh_temp_dir("rl-patch-readout");
  const std::string path = (dir / "p.json").string();
  save_policy(path, make_patch_policy({16, 16}, 9), patch_policy_kind());
  const FlatMesh mesh = generate::shape_by_triangle_count(generate::Shape::Torus, 800, 4);

  auto hot = make_schedule(path + "@softmax=10", 7);
  CHECK(hot->name() == "p@softmax=10");
  const Trace one = run(*hot, mesh, 1);
  CHECK(run(*hot, mesh, 2) == one);
  CHECK(run(*hot, mesh, 3) == one);
  CHECK(run(*make_schedule(path + "@softmax=10", 7), mesh, 1) == one);

  auto argmax = make_schedule(path, 7);
  auto cold = make_schedule(path + "@softmax=1e-12", 7);
  CHECK(run(*cold, mesh, 1) == run(*argmax, mesh, 1));
  CHECK(operators_used(*hot) >= operators_used(*argmax));
  CHECK(operators_used(*hot) == kOperatorCount);  // nearly uniform at temperature 10 (values are O(1))

  CHECK_THROWS_WITH(make_schedule(path + "@softmax=0", 1), Catch::Contains("positive number"));
  CHECK_THROWS_WITH(make_schedule(path + "@softmax=x", 1), Catch::Contains("positive number"));
  CHECK_THROWS_WITH(make_schedule(path + "@softmax=0.1x", 1), Catch::Contains("positive number"));
  CHECK_THROWS_WITH(make_schedule((dir / "none.json").string() + "@softmax=0.1", 1), Catch::Contains("no policy file"));
  const std::string global_path = (dir / "global.json").string();
  save_policy(global_path, Policy{"q-eps-decay", "q", global_policy_kind().features,
                                  Mlp({static_cast<int>(global_policy_kind().features.size()), 8, kOperatorCount}, 1)});
  CHECK_THROWS_AS(make_schedule(global_path + "@softmax=0.1", 1), InputError);
  std::filesystem::remove_all(dir);
}

TEST_CASE("rl: a per-patch policy averaged with itself, saved and loaded, decides as the policy") {
  const auto dir = test::fresh_temp_dir("rl-patch-average");
  const Policy p = make_patch_policy({16, 8}, 3);
  Policy twice = p;
  twice.net = average_nets({p.net, p.net});
  CHECK(twice.net.sizes() == std::vector<int>({p.net.inputs(), 32, 16, kOperatorCount}));
  const std::string a = (dir / "a.json").string(), b = (dir / "b.json").string();
  save_policy(a, p, patch_policy_kind());
  save_policy(b, twice, patch_policy_kind());
  const FlatMesh mesh = generate::shape_by_triangle_count(generate::Shape::Sphere, 600, 2);
  const Trace ta = run(*make_schedule(a, 1), mesh, 1);
  CHECK(run(*make_schedule(b, 1), mesh, 1) == ta);
  CHECK(run(*make_schedule(b, 1), mesh, 2) == ta);
  std::filesystem::remove_all(dir);
}

TEST_CASE("rl: the built-in policy is the committed avg5 file read out at temperature 0.2") {
  // Byte for byte the file CMake embedded, and as a schedule it decides as
  // that file with @softmax=0.2 does (same passes, same positions).
  const std::string committed = std::string(NINETY_SOURCE_DIR) + "/rl/per-patch-engine-2026-12-14-avg5.json";
  std::ifstream in(committed, std::ios::binary);
  REQUIRE(in);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  CHECK(builtin_policy_json() == text);
  CHECK(kBuiltinPolicyTemperature == 0.2);

  const FlatMesh mesh = generate::shape_by_triangle_count(generate::Shape::Blobs, 800, 5);
  auto learned = make_schedule("learned", 3);
  CHECK(learned->name() == "learned");
  auto from_file = make_schedule(committed + "@softmax=0.2", 3);
  const Trace built_in = run(*learned, mesh, 1);
  CHECK(built_in == run(*from_file, mesh, 1));
  CHECK(built_in == run(*make_schedule("learned", 3), mesh, 2));
}
