// Per-triangle failure counts and the effort they buy (engine/failure_history.h,
// Remesher::effort_for): a record belongs to the triangle a slot holds, and a
// triangle that has failed a round of attempts on its own gets more effort
// than the round's.
#include <catch2/catch.hpp>

#include "engine/failure_history.h"
#include "engine/remesher.h"
#include "generate/implicit_shapes.h"
#include "test_support.h"

using namespace ninety;

TEST_CASE("failure history: counts per triangle, forgets a rewritten slot", "[effort]") {
  CornerMesh mesh = CornerMesh::from_flat(test::triangle_lattice(3, 3));
  FailureHistory history;
  CHECK(history.failures(mesh, 0) == 0);
  history.failed(mesh, 0);
  history.failed(mesh, 0);
  history.failed(mesh, 1);
  CHECK(history.failures(mesh, 0) == 2);
  CHECK(history.failures(mesh, 1) == 1);
  CHECK(history.failures(mesh, 2) == 0);

  // The slot now holds another triangle (a topology edit wrote it): no history.
  std::swap(mesh.V[0], mesh.V[1]);
  CHECK(history.failures(mesh, 0) == 0);
  history.failed(mesh, 0);
  CHECK(history.failures(mesh, 0) == 1);
  std::swap(mesh.V[0], mesh.V[1]);
  CHECK(history.failures(mesh, 0) == 0);

  history.forget(1);
  CHECK(history.failures(mesh, 1) == 0);
  history.failed(mesh, 1);
  mesh.clear_face(1);
  CHECK(history.failures(mesh, 1) == 0);
  // Pruning drops the dead slot and face 0's stale record, keeps a live one.
  history.failed(mesh, 2);
  history.prune(mesh);
  CHECK(history.size() == 1);
  CHECK(history.failures(mesh, 2) == 1);
}

TEST_CASE("failure history: a triangle that fails a round gets the next effort on its own", "[effort]") {
  const FlatMesh input = generate::isosurface(generate::Shape::Sphere, 10, 3);
  RemeshOptions options;
  options.quiet = true;
  // Without the opening clean-up and smoothing: with them, the first round
  // fixes every triangle of this sphere, and nothing fails to escalate.
  options.smoothing_sweeps = 0;
  Remesher remesher(input, options);
  for (int k = 0; k < kOperatorCount; ++k) remesher.run_pass(static_cast<Operator>(k));
  // The round's effort is still the first one's (end_pass was not called).
  REQUIRE(remesher.state().effort == 0);
  const CornerMesh& mesh = remesher.mesh();
  int escalated = 0, checked = 0;
  for (int32_t t = 0; t < mesh.face_slots(); ++t) {
    if (!mesh.face_alive(t)) continue;
    const int failures = remesher.failure_history().failures(mesh, t);
    if (failures == 0) continue;
    ++checked;
    // The default options plan efforts up to 8 (shaking at 4, its second ring at 7).
    CHECK(remesher.effort_for(t) == std::min(failures / options.failures_per_effort, 8));
    escalated += remesher.effort_for(t) > 0;
  }
  INFO(checked << " triangles with failures, " << escalated << " escalated");
  CHECK(escalated > 0);

  // Off: every triangle gets the round's effort.
  RemeshOptions global = options;
  global.failures_per_effort = 0;
  Remesher plain(input, global);
  for (int k = 0; k < kOperatorCount; ++k) plain.run_pass(static_cast<Operator>(k));
  for (int32_t t = 0; t < plain.mesh().face_slots(); ++t)
    if (plain.mesh().face_alive(t)) CHECK(plain.effort_for(t) == 0);
}

TEST_CASE("failure history: past the top effort a triangle stays there, then starts again from the cheapest plan", "[effort]") {
  const FlatMesh input = generate::isosurface(generate::Shape::Sphere, 10, 3);
  RemeshOptions options;
  options.quiet = true;
  Remesher remesher(input, options);
  const CornerMesh& mesh = remesher.mesh();
  int32_t t = 0;
  while (!mesh.face_alive(t) || remesher.failure_history().failures(mesh, t) != 0) ++t;
  // The round's effort stands for a triangle without failures of its own.
  std::vector<int> seen;
  for (int effort = 0; effort <= 40; ++effort) {
    remesher.state().effort = effort;
    seen.push_back(remesher.effort_for(t));
  }
  // The climb 0..8, the top for eight more levels, then again from 0.
  for (int e = 0; e <= 8; ++e) CHECK(seen[e] == e);
  for (int e = 9; e <= 16; ++e) CHECK(seen[e] == 8);
  for (int e = 17; e <= 25; ++e) CHECK(seen[e] == e - 17);
  for (int e = 26; e <= 33; ++e) CHECK(seen[e] == 8);
  CHECK(seen[34] == 0);
  for (int s : seen) CHECK((s >= 0 && s <= 8));
}
