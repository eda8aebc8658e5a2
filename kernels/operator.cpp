// Operator names, the candidate voids of a bad triangle, and the dispatch
// from an operator to its kernel (see operator.h).
#include "kernels/operator.h"

#include <algorithm>
#include <cmath>

#include "kernels/edge_flip.h"

namespace ninety {

namespace {
const char* const kNames[kOperatorCount] = {"relocation", "ejection", "injection", "attractor_ejection",
                                            "repeller_injection"};
}

const char* operator_name(Operator op) { return kNames[static_cast<int>(op)]; }

bool parse_operator(const std::string& name, Operator& op) {
  for (int i = 0; i < kOperatorCount; ++i)
    if (name == kNames[i]) {
      op = static_cast<Operator>(i);
      return true;
    }
  return false;
}

int32_t largest_angle_corner(const CornerMesh& mesh, int32_t t) {
  // The largest angle faces the longest edge.
  int32_t best = 3 * t;
  double best_len = -1;
  for (int k = 0; k < 3; ++k) {
    int32_t c = 3 * t + k;
    double len = norm2(position(mesh, mesh.V[CornerMesh::next(c)]) - position(mesh, mesh.V[CornerMesh::prev(c)]));
    if (len > best_len) {
      best_len = len;
      best = c;
    }
  }
  return best;
}

std::array<int32_t, 3> vertices_worst_first(const CornerMesh& mesh, int32_t t) {
  const int32_t c = largest_angle_corner(mesh, t);
  return {mesh.V[c], mesh.V[CornerMesh::next(c)], mesh.V[CornerMesh::prev(c)]};
}

std::vector<std::array<int32_t, 2>> ejection_pairs(const CornerMesh& mesh, int32_t t, bool wide) {
  const int32_t c = largest_angle_corner(mesh, t);
  const int32_t a = mesh.V[c], b = mesh.V[CornerMesh::next(c)], d = mesh.V[CornerMesh::prev(c)];
  std::vector<std::array<int32_t, 2>> pairs{{a, b}, {a, d}, {b, d}};
  if (wide) {
    // The obtuse vertex with each of its other neighbours.
    std::vector<int32_t> corners;
    mesh.corners_around(a, corners);
    for (int32_t k : corners) {
      const int32_t w = mesh.V[CornerMesh::next(k)];
      if (w != b && w != d) pairs.push_back({a, w});
    }
  }
  return pairs;
}

std::vector<std::vector<int32_t>> injection_face_sets(const CornerMesh& mesh, int32_t t, bool wide) {
  const int32_t c = largest_angle_corner(mesh, t);
  auto across = [&](int32_t corner) { return mesh.O[corner] < 0 ? -1 : CornerMesh::face_of(mesh.O[corner]); };
  const int32_t n0 = across(c), n1 = across(CornerMesh::next(c)), n2 = across(CornerMesh::prev(c));
  std::vector<std::vector<int32_t>> sets;
  // Pentagons first (a 5-valent new vertex), then the hexagon, then the quad.
  if (n0 >= 0 && n1 >= 0) sets.push_back({t, n0, n1});
  if (n0 >= 0 && n2 >= 0) sets.push_back({t, n0, n2});
  if (n0 >= 0 && n1 >= 0 && n2 >= 0) sets.push_back({t, n0, n1, n2});
  if (n0 >= 0) sets.push_back({t, n0});
  if (n0 < 0 && n1 >= 0 && n2 >= 0) sets.push_back({t, n1, n2});
  if (wide && n0 >= 0) {
    // The diamond of the longest edge grown across the far triangle's other
    // edges: the obtuse vertex then gains a neighbour.
    const int32_t far = mesh.O[c];
    const int32_t f1 = across(CornerMesh::next(far)), f2 = across(CornerMesh::prev(far));
    if (f1 >= 0) sets.push_back({t, n0, f1});
    if (f2 >= 0) sets.push_back({t, n0, f2});
    if (f1 >= 0 && f2 >= 0) sets.push_back({t, n0, f1, f2});
    if (f1 >= 0 && n1 >= 0) sets.push_back({t, n0, f1, n1});
    if (f2 >= 0 && n2 >= 0) sets.push_back({t, n0, f2, n2});
    if (f1 >= 0 && f2 >= 0 && n1 >= 0 && n2 >= 0) sets.push_back({t, n0, f1, f2, n1, n2});
  }
  return sets;
}

bool attractor_eject(OperatorContext& ctx, int32_t t, int32_t u, int32_t v, RandomStream& rng);
bool repeller_inject(OperatorContext& ctx, int32_t t, const std::vector<int32_t>& faces, RandomStream& rng);

bool apply_operator(Operator op, OperatorContext& ctx, int32_t t, RandomStream& rng) {
  CornerMesh& mesh = ctx.mesh;
  switch (op) {
    case Operator::Relocation: {
      // A flip that fixes t alone comes first: it moves no vertex and costs
      // a microsecond (see docs/benchmarks.md, "Why the code is as it is",
      // flip first).
      if (ctx.mode == AcceptMode::Strict && flip_fixes(ctx, t)) return true;
      for (int32_t v : vertices_worst_first(mesh, t))
        if (relocate_vertex(ctx, v, ctx.mode, rng)) return true;
      return false;
    }
    case Operator::Ejection:
      for (auto [u, v] : ejection_pairs(mesh, t, ctx.wide_voids))
        if (eject_edge(ctx, u, v, ctx.mode, rng)) return true;
      for (int k = 0; k < 3; ++k)
        if (remove_boundary_vertex(ctx, mesh.V[3 * t + k], rng)) return true;
      return false;
    case Operator::Injection:
      for (const auto& faces : injection_face_sets(mesh, t, ctx.wide_voids))
        if (inject_into(ctx, faces, ctx.mode, rng)) return true;
      return inject_on_boundary_of(ctx, t, ctx.mode, rng);
    case Operator::AttractorEjection:
      for (auto [u, v] : ejection_pairs(mesh, t, ctx.wide_voids)) {
        if (!mesh.face_alive(t)) return true;
        if (attractor_eject(ctx, t, u, v, rng)) return true;
      }
      return false;
    case Operator::RepellerInjection:
      for (const auto& faces : injection_face_sets(mesh, t, ctx.wide_voids))
        if (repeller_inject(ctx, t, faces, rng)) return true;
      return false;
  }
  return false;
}

}  // namespace ninety
