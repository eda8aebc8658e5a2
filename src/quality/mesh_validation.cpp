// validate_mesh: cheap per-element checks first, then the topology walk.
#include "quality/mesh_validation.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <numeric>

#include "mesh/input_error.h"
#include "quality/mesh_adjacency.h"

namespace ninety {
namespace {

// Said once at the end of every message: the files number vertices from 1
// (OBJ) or from 0 (OFF, PLY), so a bare "vertex 3" would be ambiguous.
const char* const kFacesAndVertices = "faces and vertices numbered from 1";
const char* const kVertices = "vertices numbered from 1";

// Remembers the first occurrence of one kind of problem and how often it
// occurs, so the message shows a concrete element and the extent.
class Tally {
 public:
  Tally(const char* plural, const char* note) : plural_(plural), note_(note) {}

  template <class Describe>
  void add(Describe&& describe) {
    if (count_++ == 0) first_ = describe();
  }

  void throw_if_any() const {
    if (count_ == 0) return;
    std::string message = first_ + " (";
    if (count_ > 1) message += std::to_string(count_) + " " + plural_ + " in all; ";
    throw InputError(message + note_ + ")");
  }

 private:
  const char* plural_;
  const char* note_;
  std::size_t count_ = 0;
  std::string first_;
};

// 1-based numbers, as messages show them.
std::string number(std::size_t zero_based) { return std::to_string(zero_based + 1); }
std::string number(int32_t zero_based) { return std::to_string(int64_t{zero_based} + 1); }

// "1", "1 and 2", "1, 2 and 3"; "1, 2, ..." when `more` says the list was cut.
std::string join(const std::vector<std::string>& items, bool more = false) {
  std::string out;
  for (std::size_t i = 0; i < items.size(); ++i)
    out += (i == 0 ? "" : !more && i + 1 == items.size() ? " and " : ", ") + items[i];
  return more ? out + ", ..." : out;
}

// Message pieces that know where each face came from.
class Describer {
 public:
  Describer(const FlatMesh& mesh, const std::string& source, const std::vector<int32_t>* lines)
      : mesh_(mesh), source_(source), lines_(lines) {}

  int32_t line(std::size_t f) const {
    return lines_ && f < lines_->size() && (*lines_)[f] > 0 ? (*lines_)[f] : 0;
  }

  // "<source>:<line>: " for face f when its line is known, else "<source>: ".
  std::string at(std::size_t f) const {
    const int32_t l = line(f);
    return l > 0 ? source_ + ":" + std::to_string(l) + ": " : source_ + ": ";
  }
  std::string at_file() const { return source_ + ": "; }

  // "face 12 (vertices 3 7 9)"
  std::string face(std::size_t f) const {
    return "face " + number(f) + " (vertices " + number(mesh_.faces[3 * f]) + " " +
           number(mesh_.faces[3 * f + 1]) + " " + number(mesh_.faces[3 * f + 2]) + ")";
  }

  // "faces 12 and 40" plus ", on lines 15 and 43" when every line is known.
  std::string faces(const std::vector<std::size_t>& list, bool more, const char* word) const {
    std::vector<std::string> numbers, lines;
    for (std::size_t f : list) {
      numbers.push_back(number(f));
      if (line(f) > 0) lines.push_back(std::to_string(line(f)));
    }
    std::string out = word + join(numbers, more);
    if (lines.size() == list.size())
      out += std::string(", on line") + (lines.size() > 1 ? "s " : " ") + join(lines, more);
    return out;
  }

 private:
  const FlatMesh& mesh_;
  const std::string& source_;
  const std::vector<int32_t>* lines_;
};

double squared_bbox_diagonal(const FlatMesh& mesh) {
  if (mesh.num_vertices() == 0) return 0;
  const auto [x0, x1] = std::minmax_element(mesh.x.begin(), mesh.x.end());
  const auto [y0, y1] = std::minmax_element(mesh.y.begin(), mesh.y.end());
  const auto [z0, z1] = std::minmax_element(mesh.z.begin(), mesh.z.end());
  const double dx = *x1 - *x0, dy = *y1 - *y0, dz = *z1 - *z0;
  return dx * dx + dy * dy + dz * dz;
}

double squared_norm_of_cross(double ax, double ay, double az, double bx, double by, double bz) {
  const double cx = ay * bz - az * by, cy = az * bx - ax * bz, cz = ax * by - ay * bx;
  return cx * cx + cy * cy + cz * cz;
}


bool has_repeated_vertex(const FlatMesh& mesh, std::size_t f) {
  const int32_t* c = &mesh.faces[3 * f];
  return c[0] == c[1] || c[1] == c[2] || c[2] == c[0];
}

bool any_zero_area_face(const FlatMesh& mesh, double area_floor) {
  std::atomic<bool> has_zero_area{false};
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, mesh.num_faces(), 8192), [&](const tbb::blocked_range<std::size_t>& range) {
    bool found = false;
    for (std::size_t f = range.begin(); f < range.end() && !found; ++f) found = face_has_zero_area(mesh, f, area_floor);
    if (found) has_zero_area = true;
  });
  return has_zero_area;
}

// A non-manifold or inconsistently oriented edge, or a pinched vertex.
bool any_topology_problem(const FlatMesh& mesh, const VertexCorners& adjacency) {
  std::atomic<bool> has_problem{false};
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, mesh.num_vertices(), 8192), [&](const tbb::blocked_range<std::size_t>& range) {
    bool found = false;
    walk_vertex_stars_in(
        mesh, adjacency, range.begin(), range.end(),
        [&](int32_t, int32_t, const EdgeUse* uses, std::size_t count) {
          found = found || count > 2 || (count == 2 && uses[0].forward == uses[1].forward);
        },
        [&](int32_t, std::size_t fans) { found = found || fans > 1; });
    if (found) has_problem = true;
  });
  return has_problem;
}

// The first (lowest-numbered) face of each fan around vertex v, in
// increasing order: faces at v belong to one fan when chained by edges at v.
// For the message about a non-manifold vertex only, so it need not be fast.
std::vector<std::size_t> fan_firsts(const FlatMesh& mesh, const VertexCorners& adjacency,
                                    int32_t v) {
  const uint32_t begin = adjacency.offsets[static_cast<std::size_t>(v)];
  const uint32_t end = adjacency.offsets[static_cast<std::size_t>(v) + 1];
  std::vector<std::size_t> parent(end - begin);
  std::iota(parent.begin(), parent.end(), std::size_t{0});
  auto find = [&](std::size_t i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  };
  std::vector<std::pair<int32_t, std::size_t>> spokes;  // (other vertex, local face)
  for (uint32_t i = begin; i < end; ++i) {
    const std::size_t face = adjacency.corners[i] / 3;
    for (int k = 0; k < 3; ++k)
      if (mesh.faces[3 * face + k] != v) spokes.push_back({mesh.faces[3 * face + k], i - begin});
  }
  std::sort(spokes.begin(), spokes.end());
  for (std::size_t i = 1; i < spokes.size(); ++i)
    if (spokes[i].first == spokes[i - 1].first) {
      const std::size_t a = find(spokes[i].second), b = find(spokes[i - 1].second);
      if (a != b) parent[std::max(a, b)] = std::min(a, b);  // the root stays the first face
    }
  std::vector<std::size_t> firsts;
  for (std::size_t i = 0; i < parent.size(); ++i)
    if (find(i) == i) firsts.push_back(adjacency.corners[begin + i] / 3);
  return firsts;
}

}  // namespace

void validate_mesh(const FlatMesh& mesh, const std::string& source) {
  validate_mesh(mesh, source, nullptr);
}

void validate_mesh_meaning(const FlatMesh& mesh, const std::string& source,
                           const std::vector<int32_t>* face_lines) {
  const Describer say(mesh, source, face_lines);
  const std::size_t n = mesh.num_vertices();
  if (mesh.y.size() != n || mesh.z.size() != n)
    throw InputError(source + ": coordinate arrays differ in length");
  if (mesh.faces.size() % 3 != 0)
    throw InputError(source + ": face array length is not a multiple of 3");
  if (mesh.num_faces() == 0) throw InputError(source + ": mesh has no faces");

  Tally not_finite("vertices with NaN or infinite coordinates", kVertices);
  for (std::size_t v = 0; v < n; ++v)
    if (!std::isfinite(mesh.x[v]) || !std::isfinite(mesh.y[v]) || !std::isfinite(mesh.z[v]))
      not_finite.add([&] {
        return say.at_file() + "vertex " + number(v) + ": coordinate is NaN or infinite";
      });
  not_finite.throw_if_any();

  Tally out_of_range("faces with out-of-range indices", kFacesAndVertices);
  for (std::size_t f = 0; f < mesh.num_faces(); ++f) {
    const int32_t* c = &mesh.faces[3 * f];
    for (int k = 0; k < 3; ++k)
      if (c[k] < 0 || static_cast<std::size_t>(c[k]) >= n) {
        out_of_range.add([&] {
          return say.at(f) + say.face(f) + ": vertex " + number(c[k]) + " out of range (" +
                 std::to_string(n) + " vertices)";
        });
        break;
      }
  }
  out_of_range.throw_if_any();
}

bool mesh_has_defects(const FlatMesh& mesh) {
  for (std::size_t f = 0; f < mesh.num_faces(); ++f)
    if (has_repeated_vertex(mesh, f)) return true;
  if (any_zero_area_face(mesh, kZeroAreaRelative * squared_bbox_diagonal(mesh))) return true;
  return any_topology_problem(mesh, build_vertex_corners(mesh));
}

double zero_area_floor(const FlatMesh& mesh) { return kZeroAreaRelative * squared_bbox_diagonal(mesh); }

bool face_has_zero_area(const FlatMesh& mesh, std::size_t f, double area_floor) {
  const std::size_t a = static_cast<std::size_t>(mesh.faces[3 * f]);
  const std::size_t b = static_cast<std::size_t>(mesh.faces[3 * f + 1]);
  const std::size_t c = static_cast<std::size_t>(mesh.faces[3 * f + 2]);
  const double abx = mesh.x[b] - mesh.x[a], aby = mesh.y[b] - mesh.y[a],
         abz = mesh.z[b] - mesh.z[a];
  const double bcx = mesh.x[c] - mesh.x[b], bcy = mesh.y[c] - mesh.y[b],
         bcz = mesh.z[c] - mesh.z[b];
  const double cax = mesh.x[a] - mesh.x[c], cay = mesh.y[a] - mesh.y[c],
         caz = mesh.z[a] - mesh.z[c];
  const double at_a = squared_norm_of_cross(abx, aby, abz, cax, cay, caz);
  const double at_b = squared_norm_of_cross(bcx, bcy, bcz, abx, aby, abz);
  const double at_c = squared_norm_of_cross(cax, cay, caz, bcx, bcy, bcz);
  const double area = 0.5 * std::sqrt(at_a);
  return area <= area_floor || at_a == 0 || at_b == 0 || at_c == 0;
}

void validate_mesh(const FlatMesh& mesh, const std::string& source,
                   const std::vector<int32_t>* face_lines) {
  validate_mesh_meaning(mesh, source, face_lines);
  const Describer say(mesh, source, face_lines);
  Tally repeated("faces with a repeated vertex", kFacesAndVertices);
  for (std::size_t f = 0; f < mesh.num_faces(); ++f)
    if (has_repeated_vertex(mesh, f)) repeated.add([&] { return say.at(f) + say.face(f) + ": repeated vertex"; });
  repeated.throw_if_any();

  // Zero area relative to the model's size: scale-free, so a millimetre
  // model and a kilometre model are judged alike. An angle of exactly 0
  // (two edges parallel in floating point) also counts, as it would break
  // every angle-based pass downstream; it shows as a zero cross product.
  const double area_floor = zero_area_floor(mesh);
  auto zero_area_face = [&](std::size_t f) { return face_has_zero_area(mesh, f, area_floor); };

  // As for the stars below: confirmed in parallel, and only a mesh with
  // such a face is gone through again in order, to name the first ones.
  const bool has_zero_area = any_zero_area_face(mesh, area_floor);
  Tally zero_area("zero-area faces", kFacesAndVertices);
  if (has_zero_area)
    for (std::size_t f = 0; f < mesh.num_faces(); ++f)
      if (zero_area_face(f)) zero_area.add([&] { return say.at(f) + say.face(f) + ": zero area"; });
  zero_area.throw_if_any();

  const VertexCorners adjacency = build_vertex_corners(mesh);
  // Nearly every mesh read is manifold and oriented: that is confirmed in
  // parallel, and only a mesh with a problem is walked again in order, to
  // name its first offenders.
  const bool has_problem = any_topology_problem(mesh, adjacency);
  if (!has_problem) return;
  Tally non_manifold_edges("non-manifold edges", kFacesAndVertices);
  Tally inconsistent_edges("inconsistently oriented edges", kFacesAndVertices);
  Tally non_manifold_vertices("non-manifold vertices", kFacesAndVertices);
  walk_vertex_stars(
      mesh, adjacency,
      [&](int32_t u, int32_t v, const EdgeUse* uses, std::size_t count) {
        // Built only for the first offender: this runs for every edge.
        auto edge = [&] { return "edge (" + number(u) + ", " + number(v) + ")"; };
        if (count > 2) {
          non_manifold_edges.add([&] {
            std::vector<std::size_t> list;
            for (std::size_t i = 0; i < count && i < 8; ++i) list.push_back(uses[i].face);
            // The third face is the one too many.
            return say.at(uses[2].face) + edge() + " is shared by " + std::to_string(count) +
                   " faces (" + say.faces(list, count > 8, "") + "): non-manifold edge";
          });
        } else if (count == 2 && uses[0].forward == uses[1].forward) {
          inconsistent_edges.add([&] {
            return say.at(uses[1].face) + edge() + " is used in the same direction by " +
                   say.faces({uses[0].face, uses[1].face}, false, "faces ") +
                   ": inconsistent orientation";
          });
        }
      },
      [&](int32_t v, std::size_t fans) {
        if (fans > 1)
          non_manifold_vertices.add([&] {
            std::vector<std::size_t> firsts = fan_firsts(mesh, adjacency, v);
            const bool more = firsts.size() > 4;
            if (more) firsts.resize(4);
            // The second fan's first face is where the pinch shows.
            return say.at(firsts[firsts.size() > 1 ? 1 : 0]) + "vertex " + number(v) + " joins " +
                   std::to_string(fans) + " separate fans of faces (" +
                   say.faces(firsts, more, "through faces ") + "): non-manifold vertex";
          });
      });
  non_manifold_edges.throw_if_any();
  inconsistent_edges.throw_if_any();
  non_manifold_vertices.throw_if_any();
}

}  // namespace ninety
