// The repair of meshes as they come (see mesh_repair.h): each rule a step
// over the face list, in the order the header gives.
#include "quality/mesh_repair.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>

#include "mesh/input_error.h"
#include "mesh/sort_distinct.h"
#include "mesh/vec3.h"
#include "quality/angles.h"
#include "quality/mesh_validation.h"

namespace ninety {
namespace {

using EdgeKey = uint64_t;

EdgeKey edge_key(int32_t a, int32_t b) {
  const auto lo = static_cast<uint32_t>(std::min(a, b)), hi = static_cast<uint32_t>(std::max(a, b));
  return (EdgeKey{lo} << 32) | hi;
}

// One face's side k, from its corner k to corner k + 1.
struct SideUse {
  EdgeKey key;
  uint32_t face;
  uint8_t side;
  bool forward;  // walked from the lower vertex index to the higher
  bool operator<(const SideUse& o) const {
    return key != o.key ? key < o.key : face != o.face ? face < o.face : side < o.side;
  }
};

// Every side of every face, grouped by edge (sorted by key, then face).
std::vector<SideUse> side_uses(const std::vector<int32_t>& faces) {
  const std::size_t m = faces.size() / 3;
  std::vector<SideUse> uses(3 * m);
  for (std::size_t f = 0; f < m; ++f)
    for (uint8_t k = 0; k < 3; ++k) {
      const int32_t a = faces[3 * f + k], b = faces[3 * f + (k + 1) % 3];
      uses[3 * f + k] = {edge_key(a, b), static_cast<uint32_t>(f), k, a < b};
    }
  sort_distinct(uses);  // (key, face, side) is unique
  return uses;
}

// The uses after the faces with flip[f] set were reversed: (a, b, c) became
// (a, c, b), so side 0 is the old side 2 and side 2 the old side 0, each
// walked the other way; the order by (key, face, side) stays, as a face
// uses an edge once.
void reverse_uses(std::vector<SideUse>& uses, const std::vector<uint8_t>& flip) {
  for (SideUse& u : uses)
    if (flip[u.face]) {
      u.side = static_cast<uint8_t>(u.side == 1 ? 1 : 2 - u.side);
      u.forward = !u.forward;
    }
}

// Calls group(first, count) for each run of uses of one edge.
template <class Group>
void for_each_edge(const std::vector<SideUse>& uses, Group&& group) {
  for (std::size_t i = 0; i < uses.size();) {
    std::size_t j = i + 1;
    while (j < uses.size() && uses[j].key == uses[i].key) ++j;
    group(&uses[i], j - i);
    i = j;
  }
}

Vec3 vertex_at(const FlatMesh& m, int32_t v) { return {m.x[v], m.y[v], m.z[v]}; }

// Keeps the faces with keep[f] set, in order.
void keep_faces(FlatMesh& mesh, const std::vector<uint8_t>& keep) {
  std::size_t out = 0;
  for (std::size_t f = 0; f < keep.size(); ++f)
    if (keep[f]) {
      for (int k = 0; k < 3; ++k) mesh.faces[3 * out + k] = mesh.faces[3 * f + k];
      ++out;
    }
  mesh.faces.resize(3 * out);
}

// Rules 1 and 2; returns the faces dropped as repeats of earlier ones.
int64_t drop_repeated_and_duplicate_faces(FlatMesh& mesh, int64_t& repeated) {
  const std::size_t m = mesh.num_faces();
  std::vector<uint8_t> keep(m, 1);
  std::vector<std::pair<std::array<int32_t, 3>, uint32_t>> sorted;
  sorted.reserve(m);
  for (std::size_t f = 0; f < m; ++f) {
    std::array<int32_t, 3> t{mesh.faces[3 * f], mesh.faces[3 * f + 1], mesh.faces[3 * f + 2]};
    if (t[0] == t[1] || t[1] == t[2] || t[2] == t[0]) {
      keep[f] = 0;
      ++repeated;
      continue;
    }
    std::sort(t.begin(), t.end());
    sorted.push_back({t, static_cast<uint32_t>(f)});
  }
  sort_distinct(sorted);  // the face index makes each entry unique
  int64_t duplicates = 0;
  for (std::size_t i = 1; i < sorted.size(); ++i)
    if (sorted[i].first == sorted[i - 1].first) keep[sorted[i].second] = 0, ++duplicates;
  keep_faces(mesh, keep);
  return duplicates;
}

// Rule 3, in rounds: the needles' short sides collapsed, then the caps'
// long sides flipped or, on the boundary, the caps dropped; a round acts on
// what the last left. Each flip splits the face across at the cap's third
// vertex, which lies on the shared side: the two new faces are that face's
// halves, so neither is degenerate nor folded.
void remove_zero_area_faces(FlatMesh& mesh, RepairCounts& counts) {
  const double area_floor = zero_area_floor(mesh);
  auto zero_area_faces = [&] {
    std::vector<uint32_t> list;
    for (std::size_t f = 0; f < mesh.num_faces(); ++f)
      if (face_has_zero_area(mesh, f, area_floor)) list.push_back(static_cast<uint32_t>(f));
    return list;
  };
  std::vector<uint32_t> zero = zero_area_faces();
  counts.zero_area_faces = static_cast<int64_t>(zero.size());
  constexpr int kRounds = 8;
  for (int round = 0; round < kRounds && !zero.empty(); ++round) {
    // Needles: merge the short side's ends (the higher index into the lower).
    std::vector<int32_t> into(mesh.num_vertices());
    std::iota(into.begin(), into.end(), 0);
    auto root = [&](int32_t v) {
      while (into[v] != v) v = into[v] = into[into[v]];
      return v;
    };
    bool collapsed = false;
    for (uint32_t f : zero) {
      double shortest = INFINITY, longest = 0;
      int short_side = 0;
      for (int k = 0; k < 3; ++k) {
        const double l = norm(vertex_at(mesh, mesh.faces[3 * f + (k + 1) % 3]) - vertex_at(mesh, mesh.faces[3 * f + k]));
        if (l < shortest) shortest = l, short_side = k;
        longest = std::max(longest, l);
      }
      if (!(shortest < kNeedleRatio * longest) && longest > 0) continue;
      const int32_t a = root(mesh.faces[3 * f + short_side]), b = root(mesh.faces[3 * f + (short_side + 1) % 3]);
      if (a == b) continue;
      into[std::max(a, b)] = std::min(a, b);
      ++counts.needles_collapsed;
      collapsed = true;
    }
    if (collapsed) {
      for (int32_t& v : mesh.faces) v = root(v);
      int64_t repeated = 0;
      drop_repeated_and_duplicate_faces(mesh, repeated);
      zero = zero_area_faces();
      continue;
    }
    // Caps: flip (or drop) the long side.
    const std::vector<SideUse> uses = side_uses(mesh.faces);
    auto uses_of = [&](EdgeKey key) {
      const auto lo = std::lower_bound(uses.begin(), uses.end(), SideUse{key, 0, 0, false});
      auto hi = lo;
      while (hi != uses.end() && hi->key == key) ++hi;
      return std::make_pair(lo, hi);
    };
    std::vector<uint8_t> keep(mesh.num_faces(), 1), touched(mesh.num_faces(), 0);
    bool changed = false;
    for (uint32_t f : zero) {
      if (touched[f]) continue;
      int long_side = 0;
      double longest = -1;
      for (int k = 0; k < 3; ++k) {
        const double l = norm(vertex_at(mesh, mesh.faces[3 * f + (k + 1) % 3]) - vertex_at(mesh, mesh.faces[3 * f + k]));
        if (l > longest) longest = l, long_side = k;
      }
      const int32_t a = mesh.faces[3 * f + long_side], b = mesh.faces[3 * f + (long_side + 1) % 3],
                    c = mesh.faces[3 * f + (long_side + 2) % 3];
      const auto [lo, hi] = uses_of(edge_key(a, b));
      if (hi - lo == 1) {  // on the boundary
        keep[f] = 0;
        touched[f] = 1;
        ++counts.boundary_caps_dropped;
        changed = true;
        continue;
      }
      if (hi - lo != 2) continue;
      const SideUse& other = lo->face == f ? *(lo + 1) : *lo;
      const uint32_t g = other.face;
      if (touched[g] || other.forward == (a < b)) continue;  // the face across must walk b -> a
      const int32_t d = mesh.faces[3 * g + (other.side + 2) % 3];
      if (d == c || uses_of(edge_key(c, d)).first != uses_of(edge_key(c, d)).second) continue;
      // f = (a, b, c), g = (b, a, d): the quad a d b c, split along c d.
      const int32_t fa[3] = {a, d, c}, gb[3] = {d, b, c};
      for (int k = 0; k < 3; ++k) mesh.faces[3 * f + k] = fa[k], mesh.faces[3 * g + k] = gb[k];
      touched[f] = touched[g] = 1;
      ++counts.caps_flipped;
      changed = true;
    }
    if (!changed) break;
    keep_faces(mesh, keep);
    zero = zero_area_faces();
  }
  counts.zero_area_left = static_cast<int64_t>(zero.size());
}

// Rule 4: a flip per face (1 = reverse it), each sheet (faces joined across
// edges of two faces) oriented as most of its faces are. The edges where a
// sheet's orientations meet come back in `seams`, sorted.
std::vector<uint8_t> orient_sheets(const FlatMesh& mesh, const std::vector<SideUse>& uses, std::vector<EdgeKey>& seams) {
  const std::size_t m = mesh.num_faces();
  // across[3f + k]: the side of the face across side k of f, -1 if none.
  std::vector<int64_t> across(3 * m, -1);
  for_each_edge(uses, [&](const SideUse* u, std::size_t count) {
    if (count != 2) return;
    across[3 * u[0].face + u[0].side] = 3 * int64_t{u[1].face} + u[1].side;
    across[3 * u[1].face + u[1].side] = 3 * int64_t{u[0].face} + u[0].side;
  });
  auto walks_up = [&](std::size_t f, int k) { return mesh.faces[3 * f + k] < mesh.faces[3 * f + (k + 1) % 3]; };
  std::vector<int8_t> flip(m, -1);
  std::vector<uint32_t> sheet;
  for (std::size_t start = 0; start < m; ++start) {
    if (flip[start] >= 0) continue;
    sheet.assign(1, static_cast<uint32_t>(start));
    flip[start] = 0;
    std::size_t flipped = 0;
    for (std::size_t i = 0; i < sheet.size(); ++i) {
      const uint32_t f = sheet[i];
      for (int k = 0; k < 3; ++k) {
        const int64_t o = across[3 * f + k];
        if (o < 0) continue;
        const auto g = static_cast<uint32_t>(o / 3);
        const int kg = static_cast<int>(o % 3);
        // Consistent neighbours walk the edge in opposite directions.
        const int8_t want = static_cast<int8_t>(flip[f] ^ (walks_up(f, k) == walks_up(g, kg) ? 1 : 0));
        if (flip[g] < 0) {
          flip[g] = want;
          flipped += static_cast<std::size_t>(want);
          sheet.push_back(g);
        } else if (flip[g] != want) {
          seams.push_back(edge_key(mesh.faces[3 * f + k], mesh.faces[3 * f + (k + 1) % 3]));
          across[o] = -1;  // met once
          across[3 * f + k] = -1;
        }
      }
    }
    if (2 * flipped > sheet.size())
      for (uint32_t f : sheet) flip[f] ^= 1;
  }
  std::sort(seams.begin(), seams.end());
  return std::vector<uint8_t>(flip.begin(), flip.end());
}

// Rules 5 and 6 on an oriented face list: the corners joined across edges
// of exactly two oppositely walking faces (not seams) form the fans; each
// fan of a vertex after its first gets a new vertex.
void split_fans(RepairedMesh& out, const std::vector<SideUse>& uses, const std::vector<EdgeKey>& orientation_seams) {
  FlatMesh& mesh = out.mesh;
  const std::size_t m = mesh.num_faces(), n = mesh.num_vertices();
  std::vector<uint32_t> parent(3 * m);
  std::iota(parent.begin(), parent.end(), 0u);
  auto find = [&](uint32_t i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  };
  auto unite = [&](uint32_t a, uint32_t b) {
    a = find(a), b = find(b);
    if (a != b) parent[std::max(a, b)] = std::min(a, b);
  };
  std::vector<uint32_t> seam_corners;  // the corners at both ends of every seam side
  for_each_edge(uses, [&](const SideUse* u, std::size_t count) {
    const bool seam = count > 2 || (count == 2 && (u[0].forward == u[1].forward ||
                                                    std::binary_search(orientation_seams.begin(),
                                                                       orientation_seams.end(), u[0].key)));
    if (count > 2) ++out.counts.non_manifold_edges;
    if (seam) {
      for (std::size_t i = 0; i < count; ++i)
        seam_corners.insert(seam_corners.end(), {3 * u[i].face + u[i].side, 3 * u[i].face + (u[i].side + 1u) % 3});
      return;
    }
    if (count != 2) return;
    // Face 0's side runs p -> q from its corner s0; face 1's q -> p.
    const uint32_t f0 = 3 * u[0].face, f1 = 3 * u[1].face, s0 = u[0].side, s1 = u[1].side;
    unite(f0 + s0, f1 + (s1 + 1) % 3);
    unite(f0 + (s0 + 1) % 3, f1 + s1);
  });

  // The corners of each vertex, in corner order (a counting sort).
  std::vector<uint32_t> offset(n + 1, 0), corners(3 * m);
  for (int32_t v : mesh.faces) ++offset[static_cast<std::size_t>(v) + 1];
  for (std::size_t v = 0; v < n; ++v) offset[v + 1] += offset[v];
  {
    std::vector<uint32_t> fill(offset.begin(), offset.end() - 1);
    for (uint32_t c = 0; c < 3 * m; ++c) corners[fill[static_cast<std::size_t>(mesh.faces[c])]++] = c;
  }
  out.source_vertex.resize(n);
  std::iota(out.source_vertex.begin(), out.source_vertex.end(), 0);
  std::vector<uint8_t> pinned(n, 0);
  std::vector<std::pair<uint32_t, int32_t>> fan_vertex;  // (fan root, its vertex) for the vertex at hand
  for (std::size_t v = 0; v < n; ++v) {
    fan_vertex.clear();
    for (uint32_t i = offset[v]; i < offset[v + 1]; ++i) {
      const uint32_t c = corners[i], r = find(c);
      auto it = std::find_if(fan_vertex.begin(), fan_vertex.end(), [&](const auto& e) { return e.first == r; });
      if (it == fan_vertex.end()) {
        int32_t w = static_cast<int32_t>(v);
        if (!fan_vertex.empty()) {  // a further fan: a copy at the same place
          w = static_cast<int32_t>(mesh.num_vertices());
          mesh.add_vertex(mesh.x[v], mesh.y[v], mesh.z[v]);
          out.source_vertex.push_back(static_cast<int32_t>(v));
          pinned.push_back(1);
          ++out.counts.vertex_copies;
        }
        fan_vertex.push_back({r, w});
        it = fan_vertex.end() - 1;
      }
      mesh.faces[c] = it->second;
    }
    if (fan_vertex.size() > 1) {
      pinned[v] = 1;
      ++out.counts.split_vertices;
    }
  }
  for (uint32_t c : seam_corners) pinned[static_cast<std::size_t>(mesh.faces[c])] = 1;
  out.counts.pinned_vertices = std::count(pinned.begin(), pinned.end(), uint8_t{1});
  if (out.counts.pinned_vertices > 0) out.pinned = std::move(pinned);
}

double smallest_angle_of_faces_with_area(const FlatMesh& mesh) {
  const double area_floor = zero_area_floor(mesh);
  double smallest = 180;
  for (std::size_t f = 0; f < mesh.num_faces(); ++f) {
    if (face_has_zero_area(mesh, f, area_floor)) continue;
    const auto a = triangle_angles(mesh, f);
    smallest = std::min({smallest, a[0], a[1], a[2]});
  }
  return smallest;
}

int64_t count_unreferenced(const FlatMesh& mesh) {
  std::vector<uint8_t> used(mesh.num_vertices(), 0);
  for (int32_t v : mesh.faces) used[static_cast<std::size_t>(v)] = 1;
  return std::count(used.begin(), used.end(), uint8_t{0});
}

}  // namespace

bool RepairCounts::any() const {
  return repeated_vertex_faces || duplicate_faces || zero_area_faces || reoriented_faces || orientation_seams ||
         non_manifold_edges || split_vertices;
}

RepairedMesh repair_mesh(FlatMesh input, const std::string& source, const std::vector<int32_t>* face_lines) {
  validate_mesh_meaning(input, source, face_lines);
  RepairedMesh out;
  out.counts.unreferenced_vertices = count_unreferenced(input);
  if (!mesh_has_defects(input)) {
    out.mesh = std::move(input);
    out.source_vertex.resize(out.mesh.num_vertices());
    std::iota(out.source_vertex.begin(), out.source_vertex.end(), 0);
    out.min_angle = -1;  // computed by whoever needs it: the engine has it anyway
    return out;
  }
  RepairCounts& counts = out.counts;
  counts.duplicate_faces = drop_repeated_and_duplicate_faces(input, counts.repeated_vertex_faces);
  remove_zero_area_faces(input, counts);
  std::vector<EdgeKey> seams;
  std::vector<SideUse> uses = side_uses(input.faces);
  const std::vector<uint8_t> flip = orient_sheets(input, uses, seams);
  counts.orientation_seams = static_cast<int64_t>(seams.size());
  for (std::size_t f = 0; f < flip.size(); ++f)
    if (flip[f]) {
      std::swap(input.faces[3 * f + 1], input.faces[3 * f + 2]);
      ++counts.reoriented_faces;
    }
  reverse_uses(uses, flip);
  out.mesh = std::move(input);
  split_fans(out, uses, seams);
  if (out.mesh.num_faces() == 0) throw InputError(source + ": mesh has no faces once its degenerate faces are dropped");
  out.min_angle = smallest_angle_of_faces_with_area(out.mesh);
  return out;
}

FlatMesh weld_repaired(FlatMesh result, const std::vector<int32_t>& result_index, const RepairedMesh& repaired) {
  if (repaired.pinned.empty()) return result;
  // Where each result vertex goes: a copy to the result index of the vertex
  // it stands for (both pinned, so both live), the rest renumbered in order.
  std::vector<int32_t> merged(result.num_vertices());
  std::iota(merged.begin(), merged.end(), 0);
  std::vector<uint8_t> gone(result.num_vertices(), 0);
  for (std::size_t i = 0; i < repaired.source_vertex.size(); ++i) {
    const auto s = static_cast<std::size_t>(repaired.source_vertex[i]);
    if (s == i || result_index[i] < 0 || result_index[s] < 0) continue;
    merged[static_cast<std::size_t>(result_index[i])] = result_index[s];
    gone[static_cast<std::size_t>(result_index[i])] = 1;
  }
  std::vector<int32_t> renumber(result.num_vertices(), -1);
  FlatMesh out;
  for (std::size_t v = 0; v < result.num_vertices(); ++v) {
    if (gone[v]) continue;
    renumber[v] = static_cast<int32_t>(out.num_vertices());
    out.add_vertex(result.x[v], result.y[v], result.z[v]);
  }
  out.faces.resize(result.faces.size());
  for (std::size_t c = 0; c < result.faces.size(); ++c)
    out.faces[c] = renumber[static_cast<std::size_t>(merged[static_cast<std::size_t>(result.faces[c])])];
  return out;
}

namespace {

// Every kind of repair: its name in the report, what the summary line says
// of it (null: not said there), its count.
struct RepairKind {
  const char* name;
  const char* said;
  int64_t RepairCounts::*count;
};
constexpr RepairKind kRepairKinds[] = {
    {"repeated_vertex_faces", "faces with a repeated vertex dropped", &RepairCounts::repeated_vertex_faces},
    {"duplicate_faces", "duplicate faces dropped", &RepairCounts::duplicate_faces},
    {"zero_area_faces", "zero-area faces", &RepairCounts::zero_area_faces},
    {"needles_collapsed", "needle sides collapsed", &RepairCounts::needles_collapsed},
    {"caps_flipped", "cap sides flipped", &RepairCounts::caps_flipped},
    {"boundary_caps_dropped", "boundary caps dropped", &RepairCounts::boundary_caps_dropped},
    {"zero_area_left", "zero-area faces left", &RepairCounts::zero_area_left},
    {"reoriented_faces", "faces reoriented", &RepairCounts::reoriented_faces},
    {"orientation_seams", "orientation seams", &RepairCounts::orientation_seams},
    {"non_manifold_edges", "non-manifold edges kept as seams", &RepairCounts::non_manifold_edges},
    {"split_vertices", "vertices split into their fans", &RepairCounts::split_vertices},
    {"vertex_copies", nullptr, &RepairCounts::vertex_copies},
    {"pinned_vertices", "vertices pinned", &RepairCounts::pinned_vertices},
    {"unreferenced_vertices", "unreferenced vertices dropped", &RepairCounts::unreferenced_vertices},
};

}  // namespace

std::string repair_summary(const RepairCounts& c) {
  std::string text;
  for (const RepairKind& kind : kRepairKinds) {
    const int64_t count = c.*kind.count;
    if (count == 0 || kind.said == nullptr) continue;
    text += (text.empty() ? "" : ", ") + std::to_string(count) + " " + kind.said;
  }
  return text;
}

std::vector<std::pair<std::string, int64_t>> repair_counts_by_name(const RepairCounts& c) {
  std::vector<std::pair<std::string, int64_t>> out;
  for (const RepairKind& kind : kRepairKinds) out.emplace_back(kind.name, c.*kind.count);
  return out;
}

nlohmann::json repairs_to_json(const RepairCounts& c) {
  nlohmann::json out = nlohmann::json::object();
  for (const auto& [name, count] : repair_counts_by_name(c)) out[name] = count;
  return out;
}

}  // namespace ninety
