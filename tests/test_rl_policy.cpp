// rl: policy files round-trip exactly (same parameters, same decisions on
// a whole remesh run), corrupt files give a clear InputError, and the
// --schedule factory knows fixed, random and policy paths.
#include <catch2/catch.hpp>

#include <fstream>

#include "engine/remesher.h"
#include "generate/implicit_shapes.h"
#include "mesh/input_error.h"
#include "rl/features.h"
#include "rl/learned_schedule.h"
#include "rl/policy_file.h"
#include "rl/schedule_factory.h"
#include "test_support.h"

using namespace ninety;
using namespace ninety::rl;

namespace {
Policy some_policy(uint64_t seed) {
  return Policy{"q-eps-decay", "q", StateFeatures::names(), Mlp({StateFeatures::kSize, 16, kOperatorCount}, seed)};
}
void write(const std::string& path, const std::string& text) { std::ofstream(path, std::ios::binary) << text; }

// The operators a schedule picks on a whole (short) remesh run.
std::vector<Operator> decisions(Schedule& schedule, const FlatMesh& mesh) {
  RemeshOptions opt;
  opt.max_passes = 3;
  opt.quiet = true;
  Remesher remesher(mesh, opt);
  std::vector<Operator> ops;
  remesher.on_pass = [&](const PassResult& pass, const ScheduleState&) { ops.push_back(pass.op); };
  remesher.run(schedule);
  return ops;
}
}  // namespace

TEST_CASE("rl: a policy file round-trips and decides the same") {
  const auto dir = test::fresh_temp_dir("rl-policy");
  const std::string path = (dir / "p.json").string();
  const Policy p = some_policy(5);
  save_policy(path, p);
  const Policy q = load_policy(path);
  CHECK(q.algorithm == p.algorithm);
  CHECK(q.net.sizes() == p.net.sizes());
  CHECK(q.net.parameters() == p.net.parameters());  // bit for bit

  const FlatMesh mesh = generate::shape_by_triangle_count(generate::Shape::Sphere, 300, 2);
  LearnedSchedule a(p), b(q);
  auto from_file = make_schedule(path, 1);
  const auto ops = decisions(a, mesh);
  REQUIRE(!ops.empty());
  CHECK(decisions(b, mesh) == ops);
  CHECK(decisions(*from_file, mesh) == ops);
  CHECK(decisions(a, mesh) == ops);  // a schedule object can be reused for another run

  // An actor-critic policy samples its softmax: the same file and seed decide the same.
  Policy actor = p;
  actor.output_kind = "actor";
  const std::string actor_path = (dir / "actor.json").string();
  save_policy(actor_path, actor);
  auto c = make_schedule(actor_path, 7), d = make_schedule(actor_path, 7);
  CHECK(decisions(*c, mesh) == decisions(*d, mesh));
  std::filesystem::remove_all(dir);
}

TEST_CASE("rl: corrupt or missing policy files give a clear error") {
  const auto dir = test::fresh_temp_dir("rl-corrupt");
  const std::string path = (dir / "bad.json").string();
  auto message_of = [&](const std::string& text) {
    write(path, text);
    try {
      load_policy(path);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::string good = policy_to_json(some_policy(1));
  CHECK_THAT(message_of("{ not json"), Catch::Contains("not valid JSON") && Catch::Contains(path));
  CHECK_THAT(message_of("{\"format\": \"something\"}"), Catch::Contains("not a ninety policy"));
  CHECK_THAT(message_of(good.substr(0, good.size() / 2)), Catch::Contains("not valid JSON"));
  std::string fewer = good;
  fewer.replace(fewer.find("\"parameters\": ["), 15, "\"parameters\": [1.5,");
  CHECK_THAT(message_of(fewer), Catch::Contains("parameters"));
  std::string renamed = good;
  renamed.replace(renamed.find("obtuse_fraction"), 15, "something_else!");
  CHECK_THAT(message_of(renamed), Catch::Contains("features do not match"));
  std::string version = good;
  version.replace(version.find("\"version\": 1"), 12, "\"version\": 7");
  CHECK_THAT(message_of(version), Catch::Contains("version 7"));

  CHECK_THROWS_WITH(load_policy((dir / "missing.json").string()), Catch::Contains("does not exist"));
  CHECK_THROWS_AS(make_schedule((dir / "missing.json").string(), 1), InputError);
  CHECK_THROWS_WITH(make_schedule("fixd", 1), Catch::Contains("neither fixed, random, learned"));
  CHECK(make_schedule("fixed", 1)->name() == "fixed");
  CHECK(make_schedule("random", 1)->name() == "random");
  std::filesystem::remove_all(dir);
}
