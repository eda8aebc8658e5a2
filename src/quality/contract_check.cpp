// The quality-contract verifier (see contract_check.h).
#include "quality/contract_check.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <unordered_set>

#include <tbb/blocked_range.h>
#include <tbb/parallel_reduce.h>

#include "mesh/corner_mesh.h"
#include "mesh/degrees.h"
#include "mesh/feature_edges.h"
#include "quality/angles.h"
#include "quality/edge_measures.h"
#include "quality/mesh_repair.h"
#include "quality/mesh_stats.h"
#include "surface/surface_index.h"

namespace ninety {

namespace {

void violate(ContractCheck& c, const std::string& what) {
  c.ok = false;
  if (c.violations.size() < 20) c.violations.push_back(what);
}

struct PositionHash {
  std::size_t operator()(const Vec3& p) const {
    std::size_t h = std::hash<double>()(p.x);
    h ^= std::hash<double>()(p.y) + 0x9e3779b97f4a7c15ULL + (h << 6) + (h >> 2);
    h ^= std::hash<double>()(p.z) + 0x9e3779b97f4a7c15ULL + (h << 6) + (h >> 2);
    return h;
  }
};
struct PositionEqual {
  bool operator()(const Vec3& a, const Vec3& b) const { return a.x == b.x && a.y == b.y && a.z == b.z; }
};

Vec3 vertex_of(const FlatMesh& m, int32_t v) { return {m.x[v], m.y[v], m.z[v]}; }

// Boundary vertices with their two boundary neighbours (prev -> v -> next).
void boundary_turns(const FlatMesh& m, std::vector<int32_t>& vertex, std::vector<double>& turn_deg) {
  SurfaceIndex index(m);
  const auto& seg = index.boundary_segments();
  std::vector<int32_t> next(m.num_vertices(), -1), prev(m.num_vertices(), -1);
  for (std::size_t s = 0; s < seg.size() / 2; ++s) {
    next[seg[2 * s]] = seg[2 * s + 1];
    prev[seg[2 * s + 1]] = seg[2 * s];
  }
  for (std::size_t v = 0; v < m.num_vertices(); ++v) {
    if (next[v] < 0 || prev[v] < 0) continue;
    Vec3 p = vertex_of(m, static_cast<int32_t>(v));
    Vec3 a = normalized(p - vertex_of(m, prev[v])), b = normalized(vertex_of(m, next[v]) - p);
    vertex.push_back(static_cast<int32_t>(v));
    turn_deg.push_back(std::acos(std::clamp(dot(a, b), -1.0, 1.0)) * 180.0 / kPi);
  }
}

// The largest distance from `from` to the surface `to` over its vertices,
// side midpoints and face centroids (in parallel; a maximum, so the same
// with any thread count).
double sampled_distance(const FlatMesh& from, const SurfaceIndex& to) {
  const std::size_t m = from.num_faces();
  return tbb::parallel_reduce(
      tbb::blocked_range<std::size_t>(0, m, 4096), 0.0,
      [&](const tbb::blocked_range<std::size_t>& r, double worst) {
        for (std::size_t f = r.begin(); f < r.end(); ++f) {
          const Vec3 a = vertex_of(from, from.faces[3 * f]), b = vertex_of(from, from.faces[3 * f + 1]),
                     p = vertex_of(from, from.faces[3 * f + 2]);
          for (const Vec3 q : {a, b, p, 0.5 * (a + b), 0.5 * (b + p), 0.5 * (p + a), (1.0 / 3.0) * (a + b + p)})
            worst = std::max(worst, to.closest_point(q).distance);
        }
        return worst;
      },
      [](double x, double y) { return std::max(x, y); });
}

// The largest distance from points along the feature edges (their ends and
// quarter points) to the surface `to`.
double feature_distance(const CornerMesh& mesh, const std::vector<std::pair<int32_t, int32_t>>& edges,
                        const SurfaceIndex& to) {
  double worst = 0;
  for (const auto& [a, b] : edges) {
    const Vec3 pa = position(mesh, a), pb = position(mesh, b);
    for (double s : {0.0, 0.25, 0.5, 0.75, 1.0}) worst = std::max(worst, to.closest_point(pa + s * (pb - pa)).distance);
  }
  return worst;
}

}  // namespace

ContractCheck check_contract(const FlatMesh& raw_input, const FlatMesh& output, const ContractBounds& bounds) {
  ContractCheck c;
  // The engine ran on the repaired input (quality/mesh_repair.h), and the
  // output is judged against it: its floor, its surface, and its topology
  // against the output's, split by the same rules (seams and pinched
  // vertices are kept, so both split alike).
  const RepairedMesh repaired_input = repair_mesh(raw_input, "input");
  const RepairedMesh repaired_output = repair_mesh(output, "output");
  const FlatMesh& input = repaired_input.mesh;
  // A mesh the repair left as it was is counted once.
  const MeshStats in = compute_stats(input, bounds.max_angle), out = compute_stats(repaired_output.mesh, bounds.max_angle);
  const MeshStats raw_in = repaired_input.counts.any() ? compute_stats(raw_input, bounds.max_angle) : in;
  const MeshStats raw_out = repaired_output.counts.any() ? compute_stats(output, bounds.max_angle) : out;
  c.repairs = repaired_input.counts;
  const double min_bound = bounds.min_angle >= 0              ? bounds.min_angle
                           : repaired_input.counts.any() ? repaired_input.min_angle
                                                             : in.min_angle;
  char line[256];

  for (std::size_t f = 0; f < output.num_faces(); ++f) {
    const auto a = triangle_angles(output, f);
    for (double x : a) {
      c.max_angle = std::max(c.max_angle, x);
      c.min_angle = std::min(c.min_angle, x);
    }
    const double mx = std::max({a[0], a[1], a[2]}), mn = std::min({a[0], a[1], a[2]});
    if (mx > bounds.max_angle + bounds.angle_tolerance) {
      if (++c.above_max <= 5) {
        std::snprintf(line, sizeof line, "face %zu has an angle of %.12g degrees > %.12g", f, mx, bounds.max_angle);
        violate(c, line);
      }
      c.ok = false;
    }
    if (mn < min_bound - bounds.angle_tolerance) {
      if (++c.below_min <= 5) {
        std::snprintf(line, sizeof line, "face %zu has an angle of %.12g degrees < %.12g", f, mn, min_bound);
        violate(c, line);
      }
      c.ok = false;
    }
  }

  SurfaceIndex surface(input);
  const double diag = surface.bbox_diagonal();
  for (std::size_t v = 0; v < output.num_vertices(); ++v) {
    const double d = surface.closest_point(vertex_of(output, static_cast<int32_t>(v))).distance / diag;
    c.max_distance = std::max(c.max_distance, d);
  }
  if (c.max_distance > bounds.distance_tolerance) {
    std::snprintf(line, sizeof line, "a vertex lies %.3g bounding-box diagonals from the input surface",
                  c.max_distance);
    violate(c, line);
  }

  auto same = [&](const char* what, double a, double b) {
    if (a != b) {
      std::snprintf(line, sizeof line, "%s changed: %g in the input, %g in the output", what, a, b);
      violate(c, line);
    }
  };
  same("components", static_cast<double>(in.components), static_cast<double>(out.components));
  same("genus", in.genus, out.genus);
  same("boundary loops", static_cast<double>(in.boundary_loops), static_cast<double>(out.boundary_loops));
  // No defect the input did not have; a clean input gives an oriented manifold.
  if (raw_out.non_manifold_edges > raw_in.non_manifold_edges ||
      raw_out.non_manifold_vertices > raw_in.non_manifold_vertices ||
      raw_out.inconsistent_edges > 0 ||
      repaired_output.counts.zero_area_faces > repaired_input.counts.zero_area_left ||
      repaired_output.counts.duplicate_faces > 0)
    violate(c, raw_in.non_manifold_edges || raw_in.non_manifold_vertices
                   ? "the output has defects the input does not have"
                   : "the output is not an oriented manifold");
  if (raw_out.isolated_vertices) violate(c, "the output has isolated vertices");

  // Boundary: output boundary vertices on the input boundary; input corners kept.
  if (in.boundary_edges > 0) {
    std::vector<int32_t> verts;
    std::vector<double> turns;
    boundary_turns(repaired_output.mesh, verts, turns);
    for (int32_t v : verts)
      c.max_boundary_distance =
          std::max(c.max_boundary_distance, surface.distance_to_boundary(vertex_of(repaired_output.mesh, v)) / diag);
    if (c.max_boundary_distance > bounds.distance_tolerance) {
      std::snprintf(line, sizeof line, "a boundary vertex lies %.3g diagonals from the input boundary",
                    c.max_boundary_distance);
      violate(c, line);
    }
    std::unordered_set<Vec3, PositionHash, PositionEqual> kept;
    for (std::size_t v = 0; v < output.num_vertices(); ++v) kept.insert(vertex_of(output, static_cast<int32_t>(v)));
    std::vector<int32_t> in_verts;
    std::vector<double> in_turns;
    boundary_turns(input, in_verts, in_turns);
    for (std::size_t i = 0; i < in_verts.size(); ++i)
      if (in_turns[i] > bounds.corner_angle && !kept.count(vertex_of(input, in_verts[i]))) ++c.corners_missing;
    if (c.corners_missing) {
      std::snprintf(line, sizeof line, "%lld boundary corners of the input moved",
                    static_cast<long long>(c.corners_missing));
      violate(c, line);
    }
  }
  const SurfaceIndex output_surface(repaired_output.mesh);
  c.max_reverse_distance = sampled_distance(input, output_surface) / diag;
  if (c.max_reverse_distance > bounds.reverse_distance_tolerance) {
    std::snprintf(line, sizeof line, "a point of the input lies %.3g diagonals from the output (more than %.3g)",
                  c.max_reverse_distance, bounds.reverse_distance_tolerance);
    violate(c, line);
  }
  const CornerMesh input_corners = CornerMesh::from_flat(input);
  const auto features = feature_edges(input_corners, bounds.feature_angle);
  c.feature_edges = static_cast<int64_t>(features.size());
  c.max_feature_distance = feature_distance(input_corners, features, output_surface) / diag;
  const EdgeMeasures edges_in = measure_interior_edges(input_corners, bounds.angle_tolerance);
  const EdgeMeasures edges_out =
      measure_interior_edges(CornerMesh::from_flat(repaired_output.mesh), bounds.angle_tolerance);
  c.max_turn_in = edges_in.max_turn;
  c.max_turn_out = edges_out.max_turn;
  c.non_delaunay_edges = edges_out.non_delaunay_edges;
  if (bounds.delaunay && c.non_delaunay_edges > 0) {
    std::snprintf(line, sizeof line, "%lld interior edges are not locally Delaunay (opposite angles up to %.12g degrees)",
                  static_cast<long long>(c.non_delaunay_edges), edges_out.max_opposite_angle_sum);
    violate(c, line);
  }
  c.vertex_ratio = static_cast<double>(output.num_vertices()) / static_cast<double>(raw_input.num_vertices());
  return c;
}

nlohmann::json contract_to_json(const ContractCheck& c) {
  return {{"ok", c.ok},
          {"violations", c.violations},
          {"max_angle", c.max_angle},
          {"min_angle", c.min_angle},
          {"faces_above_max_angle", c.above_max},
          {"faces_below_min_angle", c.below_min},
          {"max_distance_to_input", c.max_distance},
          {"max_boundary_distance", c.max_boundary_distance},
          {"max_reverse_distance", c.max_reverse_distance},
          {"feature_edges", c.feature_edges},
          {"max_feature_distance", c.max_feature_distance},
          {"non_delaunay_edges", c.non_delaunay_edges},
          {"max_turn_in", c.max_turn_in},
          {"max_turn_out", c.max_turn_out},
          {"repairs", repairs_to_json(c.repairs)},
          {"boundary_corners_missing", c.corners_missing},
          {"vertex_ratio", c.vertex_ratio}};
}

}  // namespace ninety
