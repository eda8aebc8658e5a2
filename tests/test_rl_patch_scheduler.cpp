// rl: the per-patch scheduler. Its features on a hand-made configuration
// (angles, valences, boundary, bad neighbours, failure history, vertex
// budget), a policy file round trip that decides the same, clear errors for
// corrupt per-patch files, the same result with 1 and 2 threads, and the
// engine's per-candidate path giving exactly the single-operator pass when
// every candidate keeps the pass's operator.
#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>

#include "engine/remesher.h"
#include "generate/implicit_shapes.h"
#include "mesh/degrees.h"
#include "mesh/input_error.h"
#include "rl/patch_features.h"
#include "rl/patch_schedule.h"
#include "rl/policy_file.h"
#include "rl/schedule_factory.h"
#include "test_support.h"

using namespace ninety;
using namespace ninety::rl;

namespace {

int feature(const std::string& name) {
  const auto names = PatchFeatures::names();
  for (std::size_t i = 0; i < names.size(); ++i)
    if (names[i] == name) return static_cast<int>(i);
  FAIL("no feature " << name);
  return -1;
}

// Triangle 0 = (A, B, C) with a 146.6 degree angle at C; triangle 1 =
// (B, A, D) below AB with exactly 90 degrees at D (not obtuse).
FlatMesh obtuse_pair() {
  FlatMesh m;
  m.add_vertex(0, 0, 0);     // A
  m.add_vertex(2, 0, 0);     // B
  m.add_vertex(1, 0.3, 0);   // C
  m.add_vertex(1, -1, 0);    // D
  m.add_face(0, 1, 2);
  m.add_face(1, 0, 3);
  return m;
}

struct RunTrace {
  std::vector<std::array<OperatorCounters, kOperatorCount>> passes;
  FlatMesh result;
  int64_t obtuse = 0;
};

RunTrace run(Schedule& schedule, const FlatMesh& mesh, int threads, int max_passes = 4, double vertex_budget = -1) {
  RemeshOptions opt;
  opt.max_passes = max_passes;
  opt.quiet = true;
  opt.threads = threads;
  opt.seed = 3;
  if (vertex_budget > 0) opt.vertex_budget = vertex_budget;
  Remesher remesher(mesh, opt);
  RunTrace trace;
  remesher.on_pass = [&](const PassResult& pass, const ScheduleState&) { trace.passes.push_back(pass.by_operator); };
  const RemeshReport report = remesher.run(schedule);
  trace.result = remesher.result();
  trace.obtuse = report.out.obtuse;
  return trace;
}

bool same(const RunTrace& a, const RunTrace& b) {
  if (a.passes.size() != b.passes.size()) return false;
  for (std::size_t p = 0; p < a.passes.size(); ++p)
    for (int k = 0; k < kOperatorCount; ++k)
      if (a.passes[p][k].attempts != b.passes[p][k].attempts || a.passes[p][k].successes != b.passes[p][k].successes)
        return false;
  return a.result.x == b.result.x && a.result.y == b.result.y && a.result.z == b.result.z &&
         a.result.faces == b.result.faces;
}

// Wraps the fixed order and keeps every candidate's operator as the pass's.
class KeepingSchedule : public Schedule, public PatchChooser {
 public:
  Operator next(const ScheduleState& state) override { return fixed_.next(state); }
  std::string name() const override { return "keeping"; }
  PatchChooser* patch_chooser() override { return this; }
  void choose(const CornerMesh&, const std::vector<int32_t>& candidates, std::vector<Operator>& ops) override {
    chosen += static_cast<int64_t>(candidates.size());
    CHECK(ops.size() == candidates.size());
  }
  void attempted(const CornerMesh&, std::size_t, Operator, bool, int64_t) override { ++reported; }
  int64_t chosen = 0, reported = 0;

 private:
  FixedSchedule fixed_;
};

}  // namespace

TEST_CASE("rl: per-patch features of a hand-made configuration") {
  const FlatMesh flat = obtuse_pair();
  CornerMesh mesh = CornerMesh::from_flat(flat);
  PatchFeatures features;
  features.reset();
  ScheduleState state;
  state.effort = 2;
  state.operator_pass = 10;
  state.obtuse = 1;
  state.obtuse_initial = 4;
  features.begin_pass(state, 4, 0.04);
  Matrix f = features.compute(mesh, {0});
  REQUIRE(f.rows() == PatchFeatures::kSize);
  REQUIRE(f.cols() == 1);
  const double obtuse = std::acos((-1.0 + 0.09) / 1.09) * kDegreesPerRadian;  // at C
  CHECK(f(feature("largest_angle"), 0) == Approx((obtuse - 90.0) / 90.0));
  CHECK(f(feature("smallest_angle"), 0) == Approx((180.0 - obtuse) / 2.0 / 60.0));
  CHECK(f(feature("middle_angle"), 0) == Approx((180.0 - obtuse) / 2.0 / 90.0));
  CHECK(f(feature("edge_ratio"), 0) == Approx(std::sqrt(1.09) / 2.0));
  CHECK(f(feature("valence_obtuse"), 0) == Approx(1.0 / 12.0));  // C has one triangle
  CHECK(f(feature("valence_other_lo"), 0) == Approx(2.0 / 12.0));
  CHECK(f(feature("valence_other_hi"), 0) == Approx(2.0 / 12.0));
  CHECK(f(feature("boundary_vertices"), 0) == 1.0);
  CHECK(f(feature("boundary_edge"), 0) == 1.0);
  CHECK(f(feature("bad_neighbours"), 0) == 0.0);  // the right angle at D is not obtuse
  CHECK(f(feature("effort"), 0) == Approx(0.4));
  CHECK(f(feature("pass"), 0) == Approx(0.1));
  CHECK(f(feature("vertex_balance"), 0) == Approx(0.5));
  CHECK(f(feature("obtuse_fraction"), 0) == Approx(0.25));
  for (int k = 0; k < kOperatorCount; ++k) {
    CHECK(f(14 + k, 0) == 0.0);
    CHECK(f(14 + kOperatorCount + k, 0) == 0.0);
  }

  // A failed ejection is remembered on the triangle and on its vertices.
  features.record(mesh, 0, Operator::Ejection, false);
  features.record(mesh, 0, Operator::Ejection, false);
  features.record(mesh, 0, Operator::Relocation, true);  // a success writes nothing
  f = features.compute(mesh, {0});
  CHECK(f(feature("face_failed_ejection"), 0) == Approx(2.0 / 3.0));
  CHECK(f(feature("vertex_failed_ejection"), 0) == Approx(2.0 / 3.0));
  CHECK(f(feature("face_failed_relocation"), 0) == 0.0);
  // The other triangle shares A and B: their history shows, its own does not.
  Matrix g = features.compute(mesh, {1});
  CHECK(g(feature("face_failed_ejection"), 0) == 0.0);
  CHECK(g(feature("vertex_failed_ejection"), 0) == Approx(2.0 / 3.0));
  CHECK(g(feature("bad_neighbours"), 0) == Approx(1.0 / 3.0));
  // C moves: the triangle's record is void, A's and B's stay.
  mesh.y[2] = 0.31;
  f = features.compute(mesh, {0});
  CHECK(f(feature("face_failed_ejection"), 0) == 0.0);
  CHECK(f(feature("vertex_failed_ejection"), 0) == Approx(2.0 / 3.0));
  features.reset();
  f = features.compute(mesh, {0});
  CHECK(f(feature("vertex_failed_ejection"), 0) == 0.0);

  // The vertex budget: 4 vertices of an input of 4 leave no room either
  // way; of an input of 100, room to add but not to remove.
  CHECK(features.allowed(mesh) == (Vector(5) << 1, 0, 0, 0, 0).finished());
  features.begin_pass(state, 100, 0.04);
  CHECK(features.allowed(mesh) == (Vector(5) << 1, 0, 1, 0, 1).finished());
}

TEST_CASE("rl: a per-patch policy file round-trips and decides the same") {
  const auto dir = test::fresh_temp_dir("rl-patch-policy");
  const std::string path = (dir / "patch.json").string();
  const Policy p = make_patch_policy({16}, 5);
  save_policy(path, p, patch_policy_kind());
  const Policy q = load_policy(path, patch_policy_kind());
  CHECK(q.output_kind == "patch-q");
  CHECK(q.net.sizes() == p.net.sizes());
  CHECK(q.net.parameters() == p.net.parameters());  // bit for bit

  const FlatMesh mesh = generate::shape_by_triangle_count(generate::Shape::Sphere, 600, 2);
  PatchSchedule a(p), b(q);
  auto from_file = make_schedule(path, 1);
  REQUIRE(dynamic_cast<PatchSchedule*>(from_file.get()) != nullptr);
  const RunTrace ta = run(a, mesh, 1);
  REQUIRE(!ta.passes.empty());
  int used = 0;  // an untrained net still mixes operators
  for (int k = 0; k < kOperatorCount; ++k) used += a.chosen[static_cast<std::size_t>(k)] > 0;
  CHECK(used >= 2);
  CHECK(same(run(b, mesh, 1), ta));
  CHECK(same(run(*from_file, mesh, 1), ta));
  CHECK(same(run(a, mesh, 1), ta));  // reusable for another run: the history starts afresh
  // The control: a random operator per triangle, the same for the same seed.
  auto r1 = make_schedule("patch-random", 4), r2 = make_schedule("patch-random", 4);
  CHECK(r1->name() == "patch-random");
  CHECK(same(run(*r1, mesh, 1), run(*r2, mesh, 2)));

  // The global loader refuses a per-patch file and the other way round.
  CHECK_THROWS_WITH(load_policy(path), Catch::Contains("not a ninety policy"));
  const std::string global_path = (dir / "global.json").string();
  save_policy(global_path, Policy{"q-eps-decay", "q", global_policy_kind().features,
                                  Mlp({static_cast<int>(global_policy_kind().features.size()), 8, kOperatorCount}, 1)});
  CHECK_THROWS_WITH(load_policy(global_path, patch_policy_kind()), Catch::Contains("ninety-patch-policy"));
  std::filesystem::remove_all(dir);
}

TEST_CASE("rl: corrupt per-patch policy files give a clear error") {
  const auto dir = test::fresh_temp_dir("rl-patch-corrupt");
  const std::string path = (dir / "bad.json").string();
  auto message_of = [&](const std::string& text) {
    std::ofstream(path, std::ios::binary) << text;
    try {
      make_schedule(path, 1);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::string good = policy_to_json(make_patch_policy({8}, 1), patch_policy_kind());
  CHECK(message_of(good) == "no error");
  CHECK_THAT(message_of(good.substr(0, good.size() / 2)), Catch::Contains("not valid JSON") && Catch::Contains(path));
  std::string renamed = good;
  renamed.replace(renamed.find("bad_neighbours"), 14, "bad_neighbour!");
  CHECK_THAT(message_of(renamed), Catch::Contains("features do not match") && Catch::Contains("patch_features.h"));
  std::string kind = good;
  kind.replace(kind.find("\"patch-q\""), 9, "\"actor\"");
  CHECK_THAT(message_of(kind), Catch::Contains("output_kind must be \"patch-q\""));
  std::string extra = good;
  extra.replace(extra.find("\"parameters\": ["), 15, "\"parameters\": [0.5,");
  CHECK_THAT(message_of(extra), Catch::Contains("parameters"));
  std::string nan = good;
  nan.replace(nan.find("\"parameters\": ["), 15, "\"parameters\": [\"x\",");
  CHECK_THAT(message_of(nan), Catch::Contains("policy file"));
  std::filesystem::remove_all(dir);
}

TEST_CASE("rl: the per-patch scheduler gives the same result with 1 and 2 threads") {
  const FlatMesh mesh = generate::shape_by_triangle_count(generate::Shape::Torus, 800, 4);
  for (double epsilon : {0.0, 0.4}) {
    PatchSchedule schedule(make_patch_policy({16, 16}, 9), 11);
    schedule.epsilon = epsilon;  // exploration is keyed by (seed, pass, triangle), not by thread
    const RunTrace one = run(schedule, mesh, 1, 6);
    const RunTrace two = run(schedule, mesh, 2, 6);
    const RunTrace three = run(schedule, mesh, 3, 6);
    CHECK(same(one, two));
    CHECK(same(one, three));
    CHECK(one.obtuse < static_cast<int64_t>(mesh.num_faces()));
  }
}

TEST_CASE("rl: a chooser that keeps the pass's operator changes nothing") {
  // With a vertex budget that never binds, the per-candidate path of a pass
  // must be exactly the single-operator pass (same coloring, same streams).
  const FlatMesh mesh = generate::shape_by_triangle_count(generate::Shape::Blobs, 800, 3);
  for (int threads : {1, 2}) {
    FixedSchedule fixed;
    KeepingSchedule keeping;
    const RunTrace a = run(fixed, mesh, threads, 4, 0.5);
    const RunTrace b = run(keeping, mesh, threads, 4, 0.5);
    CHECK(same(a, b));
    CHECK(keeping.chosen > 0);
    int64_t attempts = 0;
    for (const auto& pass : b.passes)
      for (const auto& c : pass) attempts += c.attempts;
    CHECK(keeping.reported == attempts);  // every attempt is reported, once
  }
}
