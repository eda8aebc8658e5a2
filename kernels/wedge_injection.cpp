// Wedge injection (see wedge_injection.h).
#include "kernels/wedge_injection.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "kernels/surface_domain.h"
#include "mesh/degrees.h"

namespace ninety {

namespace {
// The largest wedge: t and five more triangles round u (p then has up to
// seven triangles; more would make long thin fans).
constexpr int kMostTriangles = 6;
constexpr int kFewestTriangles = 3;  // fewer give p three or four triangles
// The wedge angles at u tried, widest first: near 180 leaves the two new
// triangles at u nearly right-angled, narrower moves u further.
constexpr double kWedgeDegrees[] = {176.0, 168.0, 155.0};

// The corner of triangle f at vertex x, or -1.
int32_t corner_at(const CornerMesh& mesh, int32_t f, int32_t x) {
  for (int k = 0; k < 3; ++k)
    if (mesh.V[3 * f + k] == x) return 3 * f + k;
  return -1;
}

// The vertex every triangle of a wedge shares (the one it turns round).
int32_t wedge_vertex(const CornerMesh& mesh, const std::vector<int32_t>& faces) {
  for (int k = 0; k < 3; ++k) {
    const int32_t u = mesh.V[3 * faces[0] + k];
    if (std::all_of(faces.begin(), faces.end(), [&](int32_t f) { return corner_at(mesh, f, u) >= 0; })) return u;
  }
  return -1;
}

// The triangles of interior vertex u's star outside the wedge, as the open
// fan (ring[i], ring[i+1], u) that moving u reshapes; false when they are
// not one path round u.
bool kept_fan(const CornerMesh& mesh, int32_t u, const std::vector<int32_t>& wedge, VoidRegion& out) {
  std::vector<int32_t> corners, kept;
  mesh.corners_around(u, corners);
  for (int32_t c : corners)
    if (std::find(wedge.begin(), wedge.end(), CornerMesh::face_of(c)) == wedge.end()) kept.push_back(c);
  if (kept.empty()) return false;
  // Triangle (u, V[next c], V[prev c]) is followed round u by the one whose
  // next vertex is this one's previous vertex; the path starts where no
  // kept triangle precedes.
  auto follows = [&](int32_t c, int32_t d) { return mesh.V[CornerMesh::prev(c)] == mesh.V[CornerMesh::next(d)]; };
  int32_t start = -1;
  for (int32_t c : kept)
    if (std::none_of(kept.begin(), kept.end(), [&](int32_t d) { return d != c && follows(d, c); })) start = c;
  if (start < 0) return false;
  out.faces.clear();
  out.ring.clear();
  out.outside.clear();
  out.inner_normal.clear();
  out.interior.assign(1, u);
  out.closed = false;
  for (int32_t c = start;;) {
    out.faces.push_back(CornerMesh::face_of(c));
    out.ring.push_back(mesh.V[CornerMesh::next(c)]);
    out.outside.push_back(mesh.O[c]);
    out.inner_normal.push_back(face_normal(mesh, CornerMesh::face_of(c)));
    int32_t next = -1;
    for (int32_t d : kept)
      if (d != c && follows(c, d)) next = d;
    if (next < 0) {
      out.ring.push_back(mesh.V[CornerMesh::prev(c)]);
      break;
    }
    if (out.faces.size() >= kept.size()) return false;
    c = next;
  }
  return out.faces.size() == kept.size();
}

// The sum of the kept fan's angles at q (the star's angle outside the wedge).
double kept_angle_at(const CornerMesh& mesh, const VoidRegion& fan, Vec3 q) {
  double sum = 0;
  for (std::size_t i = 0; i + 1 < fan.ring.size(); ++i) {
    const Vec3 x = position(mesh, fan.ring[i]) - q, y = position(mesh, fan.ring[i + 1]) - q;
    sum += std::atan2(norm(cross(x, y)), dot(x, y));
  }
  return sum / kRadiansPerDegree;
}

// Moves interior vertex u, keeping its triangles outside the wedge strictly
// within the bounds, to where the wedge's angle at u (which p must split
// into two, both below 90) is at most `wedge_degrees` (taking the best
// smallest angle of those triangles there), then injects; u goes back
// exactly where it was when no such place or no injection is found.
bool move_then_inject(OperatorContext& ctx, int32_t u, const std::vector<int32_t>& wedge, RandomStream& rng) {
  CornerMesh& mesh = ctx.mesh;
  VoidRegion fan;
  if (!kept_fan(mesh, u, wedge, fan)) return false;
  const Vec3 before = position(mesh, u);
  FanConstraints constraints(mesh, fan, ctx.bounds, AcceptMode::Strict);
  double shortest = std::numeric_limits<double>::infinity();
  for (int32_t r : fan.ring) shortest = std::min(shortest, norm(position(mesh, r) - before));
  thread_local SampleDomain domain;
  Vec3 mean{0, 0, 0};
  for (const Vec3& n : fan.inner_normal) mean = mean + n;
  surface_domain(ctx.surface, before, 0.5 * shortest, normalized(mean), domain);
  for (const double wedge_degrees : kWedgeDegrees) {
    auto score = [&](Vec3 q) {
      // The star's angle outside the wedge is 360 less the wedge's (on a
      // flat star; on a curved one the test of the injection decides).
      if (360.0 - kept_angle_at(mesh, fan, q) > wedge_degrees) return -std::numeric_limits<double>::infinity();
      return constraints.score(q);
    };
    SampleResult r = throw_darts(domain, {}, ctx.sampler, rng, score, nullptr);
    ctx.darts += r.darts;
    if (!r.found) continue;
    mesh.x[u] = r.point.x;
    mesh.y[u] = r.point.y;
    mesh.z[u] = r.point.z;
    if (inject_into(ctx, wedge, AcceptMode::Strict, rng)) return true;
    mesh.x[u] = before.x;
    mesh.y[u] = before.y;
    mesh.z[u] = before.z;
  }
  return false;
}

}  // namespace

std::vector<std::vector<int32_t>> wedge_face_sets(const CornerMesh& mesh, int32_t t) {
  std::vector<std::vector<int32_t>> sets;
  const int32_t c = largest_angle_corner(mesh, t);
  const int32_t a = mesh.V[c];
  for (const int32_t cu : {CornerMesh::next(c), CornerMesh::prev(c)}) {
    const int32_t u = mesh.V[cu];
    // The first edge crossed is (u, w), w the third vertex of t.
    int32_t from = mesh.V[cu == CornerMesh::next(c) ? CornerMesh::prev(c) : CornerMesh::next(c)];
    std::vector<int32_t> faces{t};
    int32_t f = t;
    while (static_cast<int>(faces.size()) < kMostTriangles) {
      // The corner of f facing edge (u, from) is the one at neither.
      int32_t facing = -1;
      for (int k = 0; k < 3; ++k)
        if (mesh.V[3 * f + k] != u && mesh.V[3 * f + k] != from) facing = 3 * f + k;
      if (facing < 0 || mesh.O[facing] < 0) break;
      const int32_t g = CornerMesh::face_of(mesh.O[facing]);
      if (std::find(faces.begin(), faces.end(), g) != faces.end() || corner_at(mesh, g, u) < 0) break;
      int32_t next_from = -1;
      for (int k = 0; k < 3; ++k)
        if (mesh.V[3 * g + k] != u && mesh.V[3 * g + k] != from) next_from = mesh.V[3 * g + k];
      // Round to a again: a would lose its edge to u.
      if (next_from < 0 || next_from == a) break;
      faces.push_back(g);
      f = g;
      from = next_from;
      if (static_cast<int>(faces.size()) >= kFewestTriangles) sets.push_back(faces);
    }
  }
  return sets;
}

bool wedge_injection(OperatorContext& ctx, int32_t t, RandomStream& rng) {
  CornerMesh& mesh = ctx.mesh;
  if (!mesh.face_alive(t)) return false;
  const auto sets = wedge_face_sets(mesh, t);
  for (const auto& faces : sets)
    if (inject_into(ctx, faces, AcceptMode::Strict, rng)) return true;
  // The wedge's vertex u may lie on the straight line between a and the
  // wedge's far end (a row of a structured scan): its angle in the wedge is
  // then 180 degrees, which p must split into two, both below 90.
  for (const auto& faces : sets) {
    const int32_t u = wedge_vertex(mesh, faces);
    if (u >= 0 && !mesh.is_boundary_or_pinned(u) && move_then_inject(ctx, u, faces, rng)) return true;
  }
  return false;
}

}  // namespace ninety
