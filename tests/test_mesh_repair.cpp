// The repair of meshes as they come (quality/mesh_repair.h): each defect on
// a small hand-made mesh, the engine keeping pinned vertices in place, and
// whole runs on non-manifold meshes checked against the contract.
#include <catch2/catch.hpp>

#include <map>
#include <tuple>

#include "engine/remesher.h"
#include "generate/open_surfaces.h"
#include "io/read_mesh.h"
#include "mesh/corner_mesh.h"
#include "mesh/degrees.h"
#include "quality/contract_check.h"
#include "quality/mesh_repair.h"
#include "quality/mesh_stats.h"
#include "quality/mesh_validation.h"
#include "test_support.h"

using namespace ninety;

namespace {

FlatMesh mesh_of(const std::vector<std::array<double, 3>>& points, const std::vector<std::array<int32_t, 3>>& faces) {
  FlatMesh m;
  for (const auto& p : points) m.add_vertex(p[0], p[1], p[2]);
  for (const auto& f : faces) m.add_face(f[0], f[1], f[2]);
  return m;
}

// The repaired mesh is what the engine accepts: an oriented manifold
// without zero-area faces.
void require_engine_ready(const RepairedMesh& r) {
  REQUIRE_NOTHROW(validate_mesh(r.mesh, "repaired"));
  REQUIRE(r.source_vertex.size() == r.mesh.num_vertices());
  if (!r.pinned.empty()) REQUIRE(r.pinned.size() == r.mesh.num_vertices());
}

// Vertices at the same position become one (the sheets of a book share
// their spine this way).
FlatMesh weld_by_position(const FlatMesh& m) {
  std::map<std::tuple<double, double, double>, int32_t> index;
  std::vector<int32_t> to(m.num_vertices());
  FlatMesh out;
  for (std::size_t v = 0; v < m.num_vertices(); ++v) {
    const auto key = std::make_tuple(m.x[v], m.y[v], m.z[v]);
    auto it = index.find(key);
    if (it == index.end()) {
      it = index.emplace(key, static_cast<int32_t>(out.num_vertices())).first;
      out.add_vertex(m.x[v], m.y[v], m.z[v]);
    }
    to[v] = it->second;
  }
  for (int32_t v : m.faces) out.faces.push_back(to[static_cast<std::size_t>(v)]);
  return out;
}

// Three domes on one equator: the hemisphere, its mirror image below and a
// flatter dome inside the first; every equator edge has three faces.
FlatMesh three_domes(int resolution) {
  const FlatMesh dome = generate::hemisphere(resolution, 1);
  FlatMesh book;
  const double scale[3] = {1.0, -1.0, 0.5};
  for (double s : scale) {
    const auto base = static_cast<int32_t>(book.num_vertices());
    for (std::size_t v = 0; v < dome.num_vertices(); ++v) book.add_vertex(dome.x[v], dome.y[v], s * dome.z[v]);
    for (std::size_t f = 0; f < dome.num_faces(); ++f) {
      const int32_t a = dome.faces[3 * f] + base, b = dome.faces[3 * f + 1] + base, c = dome.faces[3 * f + 2] + base;
      if (s < 0) book.add_face(a, c, b);  // the mirror image, still facing out
      else book.add_face(a, b, c);
    }
  }
  return weld_by_position(book);
}

// Runs the engine on the repaired mesh and welds the result back; checks
// that no pinned vertex moved after any pass.
FlatMesh remesh_repaired(const FlatMesh& input, RemeshReport& report) {
  RepairedMesh repaired = repair_mesh(input, "test");
  RemeshOptions options;
  options.quiet = true;
  options.threads = 2;
  if (repaired.counts.any()) options.min_angle = repaired.min_angle;
  std::vector<std::array<double, 3>> pinned_at;
  for (std::size_t v = 0; v < repaired.pinned.size(); ++v)
    if (repaired.pinned[v]) pinned_at.push_back({repaired.mesh.x[v], repaired.mesh.y[v], repaired.mesh.z[v]});
  Remesher remesher(repaired.mesh, options, repaired.pinned);
  int moved = 0;
  remesher.on_pass = [&](const PassResult&, const ScheduleState&) {
    const FlatMesh now = remesher.result();
    const std::vector<int32_t> index = remesher.result_index_of_input_vertices();
    std::size_t k = 0;
    for (std::size_t v = 0; v < repaired.pinned.size(); ++v) {
      if (!repaired.pinned[v]) continue;
      const int32_t i = index[v];
      const auto& p = pinned_at[k++];
      moved += i < 0 || now.x[static_cast<std::size_t>(i)] != p[0] || now.y[static_cast<std::size_t>(i)] != p[1] ||
               now.z[static_cast<std::size_t>(i)] != p[2];
    }
  };
  FixedSchedule schedule;
  report = remesher.run(schedule);
  CHECK(moved == 0);
  return weld_repaired(remesher.result(), remesher.result_index_of_input_vertices(), repaired);
}

}  // namespace

TEST_CASE("repair: a clean mesh comes back unchanged, nothing pinned", "[repair]") {
  const FlatMesh cube = test::unit_cube();
  const RepairedMesh r = repair_mesh(cube, "cube");
  CHECK_FALSE(r.counts.any());
  CHECK(r.pinned.empty());
  CHECK(r.mesh.faces == cube.faces);
  CHECK(r.mesh.x == cube.x);
}

TEST_CASE("repair: a bow tie's vertex is split into one copy per fan, both pinned", "[repair]") {
  const FlatMesh bow = mesh_of({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {-1, 0, 0}, {-1, -1, 0}}, {{0, 1, 2}, {0, 3, 4}});
  const RepairedMesh r = repair_mesh(bow, "bow");
  require_engine_ready(r);
  CHECK(r.counts.split_vertices == 1);
  CHECK(r.counts.vertex_copies == 1);
  CHECK(r.counts.pinned_vertices == 2);
  CHECK(r.mesh.num_vertices() == 6);
  CHECK(r.source_vertex[5] == 0);
  CHECK(r.pinned[0] == 1);
  CHECK(r.pinned[5] == 1);
  // Welded back (every vertex kept, in place), it is the input again.
  std::vector<int32_t> identity(r.mesh.num_vertices());
  for (std::size_t i = 0; i < identity.size(); ++i) identity[i] = static_cast<int32_t>(i);
  const FlatMesh welded = weld_repaired(r.mesh, identity, r);
  CHECK(welded.faces == bow.faces);
  CHECK(welded.num_vertices() == bow.num_vertices());
}

TEST_CASE("repair: an edge of three faces becomes a seam of three sheets, its ends pinned", "[repair]") {
  const FlatMesh book =
      mesh_of({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}}, {{0, 1, 2}, {1, 0, 3}, {0, 1, 4}});
  const RepairedMesh r = repair_mesh(book, "book");
  require_engine_ready(r);
  CHECK(r.counts.non_manifold_edges == 1);
  CHECK(r.counts.pinned_vertices == 6);  // both ends, three copies each
  CHECK(compute_stats(r.mesh).components == 3);
}

TEST_CASE("repair: duplicate faces and faces with a repeated vertex are dropped", "[repair]") {
  FlatMesh cube = test::unit_cube();
  const std::size_t faces = cube.num_faces();
  cube.add_face(cube.faces[0], cube.faces[1], cube.faces[2]);  // the same face again
  cube.add_face(cube.faces[3], cube.faces[5], cube.faces[4]);  // another, reversed
  cube.add_face(0, 0, 1);
  cube.add_vertex(5, 5, 5);  // unreferenced
  const RepairedMesh r = repair_mesh(cube, "cube");
  require_engine_ready(r);
  CHECK(r.counts.duplicate_faces == 2);
  CHECK(r.counts.repeated_vertex_faces == 1);
  CHECK(r.counts.unreferenced_vertices == 1);
  CHECK(r.mesh.num_faces() == faces);
}

TEST_CASE("repair: a flipped face is reoriented as the rest of its sheet", "[repair]") {
  FlatMesh cube = test::unit_cube();
  std::swap(cube.faces[0], cube.faces[1]);
  const RepairedMesh r = repair_mesh(cube, "cube");
  require_engine_ready(r);
  CHECK(r.counts.reoriented_faces == 1);
  CHECK(r.pinned.empty());
  // The flipped face walks its corners as before the flip (from another one).
  const std::vector<int32_t>& was = test::unit_cube().faces;
  const int32_t* now = &r.mesh.faces[0];
  const bool same_cycle = (now[0] == was[0] && now[1] == was[1] && now[2] == was[2]) ||
                          (now[0] == was[1] && now[1] == was[2] && now[2] == was[0]) ||
                          (now[0] == was[2] && now[1] == was[0] && now[2] == was[1]);
  CHECK(same_cycle);
  CHECK(std::equal(r.mesh.faces.begin() + 3, r.mesh.faces.end(), was.begin() + 3));
}

TEST_CASE("repair: a Moebius band gets an orientation seam", "[repair]") {
  // A strip of 2 x 6 vertices whose ends are joined with a half twist.
  FlatMesh band;
  constexpr int kSteps = 6;
  for (int i = 0; i < kSteps; ++i) {
    const double t = 2 * kPi * i / kSteps, w = 0.3;
    for (int side : {-1, 1}) {
      const double r = 1 + side * w * std::cos(t / 2), z = side * w * std::sin(t / 2);
      band.add_vertex(r * std::cos(t), r * std::sin(t), z);
    }
  }
  for (int i = 0; i < kSteps; ++i) {
    const int32_t a = 2 * i, b = 2 * i + 1;
    const bool last = i + 1 == kSteps;
    const int32_t c = last ? 1 : 2 * i + 2, d = last ? 0 : 2 * i + 3;  // the twist swaps the sides
    band.add_face(a, c, b);
    band.add_face(b, c, d);
  }
  const RepairedMesh r = repair_mesh(band, "band");
  require_engine_ready(r);
  CHECK(r.counts.orientation_seams == 1);
  CHECK(r.counts.pinned_vertices >= 2);
}

TEST_CASE("repair: a zero-area cap is flipped away, a needle collapsed, no hole left", "[repair]") {
  SECTION("cap: a vertex on the long side of its face") {
    // a b c collinear (c the midpoint) under the triangle a b d; e below.
    const FlatMesh m = mesh_of({{0, 0, 0}, {2, 0, 0}, {1, 0, 0}, {1, 1, 0}, {1, -1, 0}},
                               {{0, 1, 3}, {0, 4, 2}, {2, 4, 1}, {0, 2, 1}});
    const RepairedMesh r = repair_mesh(m, "cap");
    require_engine_ready(r);
    CHECK(r.counts.zero_area_faces == 1);
    CHECK(r.counts.caps_flipped == 1);
    CHECK(r.mesh.num_faces() == 4);
    CHECK(compute_stats(r.mesh).boundary_loops == 1);
    CHECK(r.min_angle == Approx(45.0));
  }
  SECTION("needle: two vertices at one place") {
    const FlatMesh m = mesh_of({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}, {1, 0, 0}},
                               {{0, 1, 2}, {4, 3, 2}, {2, 1, 4}});
    const RepairedMesh r = repair_mesh(m, "needle");
    require_engine_ready(r);
    CHECK(r.counts.needles_collapsed == 1);
    CHECK(r.mesh.num_faces() == 2);
    CHECK(compute_stats(r.mesh).boundary_loops == 1);
  }
}

TEST_CASE("repair: meaningless meshes are still refused with the validation's messages", "[repair]") {
  FlatMesh m = test::unit_cube();
  m.x[3] = std::nan("");
  CHECK_THROWS_WITH(repair_mesh(m, "m.obj"), Catch::Contains("m.obj: vertex 4: coordinate is NaN or infinite"));
  FlatMesh out_of_range = test::unit_cube();
  out_of_range.faces[4] = 99;
  CHECK_THROWS_WITH(repair_mesh(out_of_range, "m.obj"), Catch::Contains("out of range"));
  CHECK_THROWS_WITH(repair_mesh(FlatMesh{}, "m.obj"), Catch::Contains("no faces"));
}

TEST_CASE("repair: three domes on one equator reach zero with the seam kept exactly", "[repair][end-to-end]") {
  const FlatMesh book = three_domes(10);
  const MeshStats before = compute_stats(book);
  REQUIRE(before.non_manifold_edges > 0);
  RemeshReport report;
  const FlatMesh out = remesh_repaired(book, report);
  INFO(report.in.obtuse << " obtuse -> " << report.out.obtuse);
  CHECK(report.out.obtuse == 0);
  const MeshStats after = compute_stats(out);
  CHECK(after.non_manifold_edges == before.non_manifold_edges);
  const ContractCheck check = check_contract(book, out);
  for (const auto& v : check.violations) INFO(v);
  CHECK(check.ok);
}

TEST_CASE("repair: the refused real meshes pass the contract", "[repair][end-to-end]") {
  for (const char* name : {"suzanne.obj", "cube_40k.obj"}) {
    const std::string path = std::string(NINETY_SOURCE_DIR) + "/../shared/data/real/" + name;
    if (!test::exists(path)) {
      WARN("skipped: " << path << " is absent");
      continue;
    }
    const FlatMesh input = read_mesh(path);
    RemeshReport report;
    const FlatMesh out = remesh_repaired(input, report);
    INFO(name << ": " << report.in.obtuse << " obtuse -> " << report.out.obtuse);
    CHECK(report.out.obtuse == 0);
    const ContractCheck check = check_contract(input, out);
    for (const auto& v : check.violations) INFO(v);
    CHECK(check.ok);
  }
}

namespace {

// dr_femur with `caps` zero-area caps (an edge split at its midpoint in one
// of its faces, the cap closing the T-junction) and `needles` pairs of
// needles (an interior vertex split into two at the same place, half its
// fan each, the two needles closing the gaps), at vertices far apart.
FlatMesh femur_with_degenerate_faces(int caps, int needles) {
  FlatMesh m = read_mesh(test::bundled("dr_femur.obj"));
  const CornerMesh cm = CornerMesh::from_flat(m);
  std::vector<uint8_t> used(m.num_vertices(), 0);
  auto far_from_others = [&](std::initializer_list<int32_t> vs) {
    for (int32_t v : vs) {
      std::vector<int32_t> corners;
      cm.corners_around(v, corners);
      if (used[static_cast<std::size_t>(v)]) return false;
      for (int32_t c : corners)
        if (used[static_cast<std::size_t>(cm.V[CornerMesh::next(c)])]) return false;
    }
    return true;
  };
  auto mark = [&](int32_t v) {
    std::vector<int32_t> corners;
    cm.corners_around(v, corners);
    used[static_cast<std::size_t>(v)] = 1;
    for (int32_t c : corners) used[static_cast<std::size_t>(cm.V[CornerMesh::next(c)])] = 1;
  };
  const int32_t step = cm.face_slots() / (caps + needles + 1);
  int made_caps = 0, made_needles = 0;
  for (int32_t t = 0; t < cm.face_slots() && (made_caps < caps || made_needles < needles); t += step) {
    const int32_t a = cm.V[3 * t], b = cm.V[3 * t + 1], c = cm.V[3 * t + 2];
    if (!far_from_others({a, b, c})) continue;
    mark(a), mark(b), mark(c);
    if (made_caps < caps) {  // face t = (a, b, c): split ab at its midpoint m
      const auto mid = static_cast<int32_t>(m.num_vertices());
      m.add_vertex(0.5 * (m.x[a] + m.x[b]), 0.5 * (m.y[a] + m.y[b]), 0.5 * (m.z[a] + m.z[b]));
      m.faces[3 * t + 1] = mid;  // (a, m, c)
      m.add_face(mid, b, c);
      m.add_face(a, b, mid);  // the cap
      ++made_caps;
    } else {  // vertex a split into a and a2, half its fan each
      std::vector<int32_t> corners;
      cm.corners_around(a, corners);
      const std::size_t k = corners.size(), h = k / 2;
      const auto a2 = static_cast<int32_t>(m.num_vertices());
      m.add_vertex(m.x[a], m.y[a], m.z[a]);
      for (std::size_t i = h; i < k; ++i) m.faces[corners[i]] = a2;
      // Corner i's face is (a, r_i, r_i+1); the gaps are at r_h and r_0.
      const int32_t rh = cm.V[CornerMesh::next(corners[h])], r0 = cm.V[CornerMesh::next(corners[0])];
      m.add_face(a, rh, a2);
      m.add_face(r0, a2, a);
      ++made_needles;
    }
  }
  return m;
}

}  // namespace

TEST_CASE("repair: caps and needles in a real mesh are removed and it reaches zero, nothing dropped",
          "[repair][end-to-end]") {
  const FlatMesh input = femur_with_degenerate_faces(12, 8);
  const RepairedMesh r = repair_mesh(input, "femur");
  require_engine_ready(r);
  CHECK(r.counts.zero_area_faces == 12 + 2 * 8);
  CHECK(r.counts.caps_flipped == 12);
  CHECK(r.counts.needles_collapsed == 8);
  CHECK(r.counts.zero_area_left == 0);
  CHECK(r.pinned.empty());
  RemeshReport report;
  const FlatMesh out = remesh_repaired(input, report);
  CHECK(report.out.obtuse == 0);
  const ContractCheck check = check_contract(input, out);
  for (const auto& v : check.violations) INFO(v);
  CHECK(check.ok);
  CHECK(check.max_reverse_distance < 1e-2);
}
