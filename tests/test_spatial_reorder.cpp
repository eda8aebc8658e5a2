// The engine's spatial reordering (mesh/spatial_reorder.h): a permutation of
// vertices and faces that keeps every face and its orientation, in Morton
// order, undone exactly by CornerMesh::to_flat with the slot order.
#include <catch2/catch.hpp>

#include <algorithm>
#include <numeric>
#include <utility>

#include "engine/remesher.h"
#include "generate/implicit_shapes.h"
#include "mesh/corner_mesh.h"
#include "mesh/morton.h"
#include "mesh/spatial_reorder.h"
#include "test_support.h"

using namespace ninety;

namespace {

// The mesh with vertex i renamed to (i * step) mod n: the same faces, the
// vertices in an order unrelated to space (step coprime to n).
FlatMesh with_vertices_scattered(const FlatMesh& m, std::size_t step) {
  const std::size_t n = m.num_vertices();
  REQUIRE(std::gcd(n, step) == 1);
  FlatMesh out;
  out.x.resize(n);
  out.y.resize(n);
  out.z.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t j = (i * step) % n;
    out.x[j] = m.x[i];
    out.y[j] = m.y[i];
    out.z[j] = m.z[i];
  }
  for (int32_t v : m.faces) out.faces.push_back(static_cast<int32_t>((static_cast<std::size_t>(v) * step) % n));
  return out;
}

bool is_permutation_of_indices(const std::vector<int32_t>& p) {
  std::vector<int32_t> sorted = p;
  std::sort(sorted.begin(), sorted.end());
  for (std::size_t i = 0; i < sorted.size(); ++i)
    if (sorted[i] != static_cast<int32_t>(i)) return false;
  return true;
}

bool same_mesh(const FlatMesh& a, const FlatMesh& b) {
  return a.x == b.x && a.y == b.y && a.z == b.z && a.faces == b.faces;
}

// A reordered copy and where each vertex and face went.
struct Reordered {
  FlatMesh mesh;
  std::vector<int32_t> vertex_slot, face_slot;
};
Reordered reordered(const FlatMesh& input) {
  Reordered r;
  r.mesh = input;
  SpatialReorder slots = spatially_reorder(r.mesh);
  r.vertex_slot = std::move(slots.vertex_slot);
  r.face_slot = std::move(slots.face_slot);
  return r;
}

FlatMesh scattered_sphere() {
  const FlatMesh sphere = generate::isosurface(generate::Shape::Sphere, 12, 1);
  std::size_t step = sphere.num_vertices() / 3 + 1;
  while (std::gcd(step, sphere.num_vertices()) != 1) ++step;
  return with_vertices_scattered(sphere, step);
}

}  // namespace

TEST_CASE("spatial reorder: the same faces, each with its corners in order, on vertices in Morton order") {
  const FlatMesh input = scattered_sphere();
  REQUIRE(input.num_faces() > 500);
  Reordered r = reordered(input);
  REQUIRE(r.vertex_slot.size() == input.num_vertices());
  REQUIRE(r.face_slot.size() == input.num_faces());
  CHECK(is_permutation_of_indices(r.vertex_slot));
  CHECK(is_permutation_of_indices(r.face_slot));
  for (std::size_t i = 0; i < input.num_vertices(); ++i) {
    const auto s = static_cast<std::size_t>(r.vertex_slot[i]);
    CHECK(r.mesh.x[s] == input.x[i]);
    CHECK(r.mesh.y[s] == input.y[i]);
    CHECK(r.mesh.z[s] == input.z[i]);
  }
  for (std::size_t f = 0; f < input.num_faces(); ++f)
    for (int k = 0; k < 3; ++k)
      CHECK(r.mesh.faces[3 * static_cast<std::size_t>(r.face_slot[f]) + k] ==
            r.vertex_slot[static_cast<std::size_t>(input.faces[3 * f + k])]);

  // Morton keys never decrease along the new order, nor faces' smallest vertex.
  const MortonGrid grid = MortonGrid::over_points(input.num_vertices(), [&](std::size_t i, double* p) {
    p[0] = input.x[i];
    p[1] = input.y[i];
    p[2] = input.z[i];
  });
  int decreasing_keys = 0, decreasing_faces = 0;
  for (std::size_t j = 1; j < r.mesh.num_vertices(); ++j)
    decreasing_keys += grid.key(r.mesh.x[j], r.mesh.y[j], r.mesh.z[j]) <
                       grid.key(r.mesh.x[j - 1], r.mesh.y[j - 1], r.mesh.z[j - 1]);
  auto smallest = [&](std::size_t g) {
    return std::min({r.mesh.faces[3 * g], r.mesh.faces[3 * g + 1], r.mesh.faces[3 * g + 2]});
  };
  for (std::size_t g = 1; g < r.mesh.num_faces(); ++g) decreasing_faces += smallest(g) < smallest(g - 1);
  CHECK(decreasing_keys == 0);
  CHECK(decreasing_faces == 0);
  // The scattering was undone: most neighbours in a face are now near in the order.
  int64_t spread_before = 0, spread_after = 0;
  for (std::size_t f = 0; f < input.num_faces(); ++f) {
    const int32_t* a = &input.faces[3 * f];
    const int32_t* b = &r.mesh.faces[3 * f];
    spread_before += std::max({a[0], a[1], a[2]}) - std::min({a[0], a[1], a[2]});
    spread_after += std::max({b[0], b[1], b[2]}) - std::min({b[0], b[1], b[2]});
  }
  CHECK(spread_after * 4 < spread_before);
}

TEST_CASE("spatial reorder: vertices in one Morton cell keep their input order") {
  // Vertices 1 and 2 are 1e-9 apart, far below a cell (2^-21 of the box).
  FlatMesh m;
  m.add_vertex(1, 1, 0);
  m.add_vertex(0, 0, 0);
  m.add_vertex(1e-9, 0, 0);
  m.add_vertex(0, 1, 0);
  m.add_face(1, 2, 3);
  m.add_face(2, 0, 3);
  const Reordered r = reordered(m);
  CHECK(r.vertex_slot[1] == 0);
  CHECK(r.vertex_slot[2] == 1);
  CHECK(r.face_slot[0] == 0);  // both faces' smallest vertex is slot 0 or 1: input order
  CHECK(r.face_slot[1] == 1);
}

TEST_CASE("spatial reorder: the corner table lists the mesh back in the input's order") {
  const FlatMesh input = scattered_sphere();
  const Reordered r = reordered(input);
  const CornerMesh mesh = CornerMesh::from_flat(r.mesh);
  CornerMesh::SlotOrder order{r.vertex_slot, r.face_slot};
  CHECK(same_mesh(mesh.to_flat(&order), input));
  CHECK(same_mesh(mesh.to_flat(), r.mesh));
}

TEST_CASE("spatial reorder: an input the engine need not change comes back exactly") {
  // Equilateral triangles: nothing obtuse, nothing to do.
  const FlatMesh lattice = test::triangle_lattice(9, 11);
  const FlatMesh input = with_vertices_scattered(lattice, 7);
  RemeshOptions options;
  options.quiet = true;
  Remesher remesher(input, options);
  FixedSchedule schedule;
  const RemeshReport report = remesher.run(schedule);
  CHECK(report.in.obtuse == 0);
  CHECK(same_mesh(remesher.result(), input));
}

namespace {

// to_flat's numbering as one serial walk: the listed slots first, each
// once, then the rest in slot order, dead slots left out.
FlatMesh to_flat_serially(const CornerMesh& m, const CornerMesh::SlotOrder& order) {
  FlatMesh out;
  std::vector<int32_t> index(static_cast<std::size_t>(m.vertex_slots()), -1);
  auto vertex = [&](int32_t v) {
    if (!m.vertex_alive(v) || index[v] >= 0) return;
    index[v] = static_cast<int32_t>(out.num_vertices());
    out.add_vertex(m.x[v], m.y[v], m.z[v]);
  };
  for (int32_t v : order.vertices) vertex(v);
  for (int32_t v = 0; v < m.vertex_slots(); ++v) vertex(v);
  std::vector<uint8_t> listed(static_cast<std::size_t>(m.face_slots()), 0);
  auto face = [&](int32_t t) {
    if (!m.face_alive(t) || listed[t]) return;
    listed[t] = 1;
    out.add_face(index[m.V[3 * t]], index[m.V[3 * t + 1]], index[m.V[3 * t + 2]]);
  };
  for (int32_t t : order.faces) face(t);
  for (int32_t t = 0; t < m.face_slots(); ++t) face(t);
  return out;
}

}  // namespace

TEST_CASE("corner table: to_flat lists the named slots first, each once, then the rest in slot order") {
  // Big enough for several of the parallel numbering's blocks.
  CornerMesh mesh = CornerMesh::from_flat(test::triangle_lattice(150, 130));
  // Dead slots at the end, named in the order too.
  const std::vector<int32_t> dead_vertices = mesh.take_dead_vertices(3);
  const std::vector<int32_t> dead_faces = mesh.take_dead_faces(2);
  CornerMesh::SlotOrder order;
  for (int32_t v = mesh.vertex_slots() - 1; v >= 0; v -= 3) order.vertices.push_back(v);  // backwards, a third
  order.vertices.insert(order.vertices.begin() + 5, order.vertices[100]);                 // one named twice
  order.vertices.push_back(dead_vertices[1]);
  for (int32_t t = 0; t < mesh.face_slots(); t += 7) order.faces.push_back((t * 7919) % mesh.face_slots());
  order.faces.push_back(order.faces[3]);
  order.faces.push_back(dead_faces[0]);
  const FlatMesh expected = to_flat_serially(mesh, order);
  const FlatMesh got = mesh.to_flat(&order);
  CHECK(got.x == expected.x);
  CHECK(got.y == expected.y);
  CHECK(got.z == expected.z);
  CHECK(got.faces == expected.faces);
  CHECK(got.num_vertices() == static_cast<std::size_t>(mesh.live_vertices()));
  CHECK(got.num_faces() == static_cast<std::size_t>(mesh.live_faces()));
  const CornerMesh::SlotOrder none;
  CHECK(mesh.to_flat().faces == to_flat_serially(mesh, none).faces);
}
