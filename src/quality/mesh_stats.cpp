// compute_stats: one pass over faces for angles, one walk over vertex stars
// for edges, a union-find for components, and a trace of boundary edges.
#include "quality/mesh_stats.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numeric>
#include <utility>

#include "quality/angles.h"
#include "quality/mesh_adjacency.h"

namespace ninety {
namespace {

// Union-find with path halving and union by size.
class DisjointSets {
 public:
  explicit DisjointSets(std::size_t n) : parent_(n), size_(n, 1) {
    std::iota(parent_.begin(), parent_.end(), 0u);
  }
  uint32_t find(uint32_t i) {
    while (parent_[i] != i) i = parent_[i] = parent_[parent_[i]];
    return i;
  }
  void unite(uint32_t a, uint32_t b) {
    a = find(a), b = find(b);
    if (a == b) return;
    if (size_[a] < size_[b]) std::swap(a, b);
    parent_[b] = a;
    size_[a] += size_[b];
  }

 private:
  std::vector<uint32_t> parent_;
  std::vector<uint32_t> size_;
};

// Counts closed chains of boundary half-edges (from, to). At a vertex where
// several boundary chains meet (a pinched, non-manifold boundary) the split
// into loops is a choice; we take the first unused edge. A chain that cannot
// close (inconsistent orientation) still counts once.
std::size_t count_boundary_loops(std::vector<std::pair<int32_t, int32_t>> half_edges) {
  std::sort(half_edges.begin(), half_edges.end());
  std::vector<char> used(half_edges.size(), 0);
  auto take_from = [&](int32_t vertex) -> std::ptrdiff_t {
    auto it = std::lower_bound(half_edges.begin(), half_edges.end(),
                               std::make_pair(vertex, std::numeric_limits<int32_t>::min()));
    for (; it != half_edges.end() && it->first == vertex; ++it) {
      const std::ptrdiff_t i = it - half_edges.begin();
      if (!used[static_cast<std::size_t>(i)]) return i;
    }
    return -1;
  };
  std::size_t loops = 0;
  for (std::size_t h = 0; h < half_edges.size(); ++h) {
    if (used[h]) continue;
    used[h] = 1;
    ++loops;
    const int32_t start = half_edges[h].first;
    int32_t at = half_edges[h].second;
    while (at != start) {
      const std::ptrdiff_t next = take_from(at);
      if (next < 0) break;
      used[static_cast<std::size_t>(next)] = 1;
      at = half_edges[static_cast<std::size_t>(next)].second;
    }
  }
  return loops;
}

double bbox_diagonal(const FlatMesh& mesh) {
  if (mesh.num_vertices() == 0) return 0;
  const auto [x0, x1] = std::minmax_element(mesh.x.begin(), mesh.x.end());
  const auto [y0, y1] = std::minmax_element(mesh.y.begin(), mesh.y.end());
  const auto [z0, z1] = std::minmax_element(mesh.z.begin(), mesh.z.end());
  return std::sqrt((*x1 - *x0) * (*x1 - *x0) + (*y1 - *y0) * (*y1 - *y0) +
                   (*z1 - *z0) * (*z1 - *z0));
}

}  // namespace

MeshStats compute_stats(const FlatMesh& mesh, double max_angle_deg) {
  MeshStats stats;
  stats.vertices = mesh.num_vertices();
  stats.faces = mesh.num_faces();
  stats.max_angle_limit = max_angle_deg;
  stats.bbox_diagonal = bbox_diagonal(mesh);
  // First, as it checks that every face indexes an existing vertex (the
  // angles below read the positions; ASan caught them reading past the end).
  const VertexCorners adjacency = build_vertex_corners(mesh);

  // Angles. NaN angles (from NaN coordinates) are left out of everything.
  double min_angle = std::numeric_limits<double>::infinity();
  double max_angle = -std::numeric_limits<double>::infinity();
  for (std::size_t f = 0; f < stats.faces; ++f) {
    const std::array<double, 3> angles = triangle_angles(mesh, f);
    for (double a : angles) {
      if (std::isnan(a)) continue;
      min_angle = std::min(min_angle, a);
      max_angle = std::max(max_angle, a);
      ++stats.angle_histogram[std::min<std::size_t>(17, static_cast<std::size_t>(a / 10.0))];
    }
    if (is_obtuse(angles, max_angle_deg)) ++stats.obtuse;
  }
  if (min_angle <= max_angle) stats.min_angle = min_angle, stats.max_angle = max_angle;
  stats.obtuse_percent =
      stats.faces ? 100.0 * static_cast<double>(stats.obtuse) / static_cast<double>(stats.faces)
                  : 0.0;

  // Edges, boundary, and vertex fans.
  std::vector<std::pair<int32_t, int32_t>> boundary;
  walk_vertex_stars(
      mesh, adjacency,
      [&](int32_t u, int32_t v, const EdgeUse* uses, std::size_t count) {
        ++stats.edges;
        if (count == 1) {
          ++stats.boundary_edges;
          boundary.emplace_back(uses[0].forward ? std::make_pair(u, v) : std::make_pair(v, u));
        } else if (count > 2) {
          ++stats.non_manifold_edges;
        } else if (uses[0].forward == uses[1].forward) {
          ++stats.inconsistent_edges;
        }
      },
      [&](int32_t, std::size_t fans) {
        if (fans == 0) ++stats.isolated_vertices;
        if (fans > 1) ++stats.non_manifold_vertices;
      });
  stats.boundary_loops = count_boundary_loops(std::move(boundary));

  // Components: faces joined through shared vertices.
  DisjointSets sets(stats.vertices);
  for (std::size_t f = 0; f < stats.faces; ++f) {
    const uint32_t a = static_cast<uint32_t>(mesh.faces[3 * f]);
    sets.unite(a, static_cast<uint32_t>(mesh.faces[3 * f + 1]));
    sets.unite(a, static_cast<uint32_t>(mesh.faces[3 * f + 2]));
  }
  for (std::size_t v = 0; v < stats.vertices; ++v)
    if (adjacency.offsets[v] != adjacency.offsets[v + 1] &&
        sets.find(static_cast<uint32_t>(v)) == v)
      ++stats.components;

  const std::size_t used_vertices = stats.vertices - stats.isolated_vertices;
  stats.euler_characteristic = static_cast<long>(used_vertices) - static_cast<long>(stats.edges) +
                               static_cast<long>(stats.faces);
  stats.genus =
      (2.0 * static_cast<double>(stats.components) - static_cast<double>(stats.boundary_loops) -
       static_cast<double>(stats.euler_characteristic)) /
      2.0;
  return stats;
}

nlohmann::json stats_to_json(const MeshStats& s) {
  return nlohmann::json{
      {"vertices", s.vertices},
      {"faces", s.faces},
      {"isolated_vertices", s.isolated_vertices},
      {"edges", s.edges},
      {"obtuse", s.obtuse},
      {"boundary_edges", s.boundary_edges},
      {"non_manifold_edges", s.non_manifold_edges},
      {"inconsistent_edges", s.inconsistent_edges},
      {"non_manifold_vertices", s.non_manifold_vertices},
      {"components", s.components},
      {"boundary_loops", s.boundary_loops},
      {"euler_characteristic", s.euler_characteristic},
      {"genus", s.genus},
      {"min_angle", s.min_angle},
      {"max_angle", s.max_angle},
      {"max_angle_limit", s.max_angle_limit},
      {"obtuse_percent", s.obtuse_percent},
      {"angle_histogram", s.angle_histogram},
      {"bbox_diagonal", s.bbox_diagonal},
  };
}

std::string stats_to_text(const MeshStats& s) {
  std::string text;
  char line[160];
  auto count = [&](const char* name, std::size_t value) {
    std::snprintf(line, sizeof line, "%-24s %12zu\n", name, value);
    text += line;
  };
  auto real = [&](const char* name, double value, const char* unit) {
    std::snprintf(line, sizeof line, "%-24s %12.6g%s\n", name, value, unit);
    text += line;
  };
  count("vertices", s.vertices);
  count("isolated vertices", s.isolated_vertices);
  count("faces", s.faces);
  count("edges", s.edges);
  count("boundary edges", s.boundary_edges);
  count("boundary loops", s.boundary_loops);
  count("non-manifold edges", s.non_manifold_edges);
  count("inconsistent edges", s.inconsistent_edges);
  count("non-manifold vertices", s.non_manifold_vertices);
  count("components", s.components);
  std::snprintf(line, sizeof line, "%-24s %12ld\n", "euler characteristic", s.euler_characteristic);
  text += line;
  real("genus", s.genus, "");
  real("bbox diagonal", s.bbox_diagonal, "");
  real("min angle", s.min_angle, " deg");
  real("max angle", s.max_angle, " deg");
  std::snprintf(line, sizeof line, "%-24s %12zu (%.2f%% of faces have an angle > %g deg)\n",
                "obtuse faces", s.obtuse, s.obtuse_percent, s.max_angle_limit);
  text += line;

  text += "angle histogram (corners per 10 degrees):\n";
  std::size_t total = 0, peak = 0;
  for (std::size_t c : s.angle_histogram) total += c, peak = std::max(peak, c);
  for (std::size_t i = 0; i < s.angle_histogram.size(); ++i) {
    const std::size_t c = s.angle_histogram[i];
    const int bar = peak ? static_cast<int>(std::lround(40.0 * static_cast<double>(c) /
                                                        static_cast<double>(peak)))
                         : 0;
    const double percent = total ? 100.0 * static_cast<double>(c) / static_cast<double>(total) : 0;
    std::snprintf(line, sizeof line, "  [%3zu, %3zu%c %12zu %6.2f%%", 10 * i, 10 * i + 10,
                  i + 1 == s.angle_histogram.size() ? ']' : ')', c, percent);
    text += line;
    if (bar > 0) text += " " + std::string(static_cast<std::size_t>(bar), '#');
    text += '\n';
  }
  return text;
}

}  // namespace ninety
