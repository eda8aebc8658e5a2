// validate_mesh: cheap per-element checks first, then the topology walk.
#include "quality/mesh_validation.h"

#include <algorithm>
#include <cmath>

#include "mesh/input_error.h"
#include "quality/mesh_adjacency.h"

namespace ninety {
namespace {

// Remembers the first occurrence of one kind of problem and how often it
// occurs, so the message shows a concrete element and the extent.
class Tally {
 public:
  explicit Tally(const char* plural) : plural_(plural) {}

  template <class Describe>
  void add(Describe&& describe) {
    if (count_++ == 0) first_ = describe();
  }

  void throw_if_any() const {
    if (count_ == 0) return;
    std::string message = first_;
    if (count_ > 1) message += " (" + std::to_string(count_) + " " + plural_ + " in all)";
    throw InputError(message);
  }

 private:
  const char* plural_;
  std::size_t count_ = 0;
  std::string first_;
};

std::string face_name(const FlatMesh& mesh, std::size_t f) {
  return "face " + std::to_string(f) + " (vertices " + std::to_string(mesh.faces[3 * f]) + " " +
         std::to_string(mesh.faces[3 * f + 1]) + " " + std::to_string(mesh.faces[3 * f + 2]) + ")";
}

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

}  // namespace

void validate_mesh(const FlatMesh& mesh, const std::string& source) {
  const std::size_t n = mesh.num_vertices();
  if (mesh.y.size() != n || mesh.z.size() != n)
    throw InputError(source + ": coordinate arrays differ in length");
  if (mesh.faces.size() % 3 != 0)
    throw InputError(source + ": face array length is not a multiple of 3");
  if (mesh.num_faces() == 0) throw InputError(source + ": mesh has no faces");

  Tally not_finite("vertices with NaN or infinite coordinates");
  for (std::size_t v = 0; v < n; ++v)
    if (!std::isfinite(mesh.x[v]) || !std::isfinite(mesh.y[v]) || !std::isfinite(mesh.z[v]))
      not_finite.add([&] {
        return source + ": vertex " + std::to_string(v) + ": coordinate is NaN or infinite";
      });
  not_finite.throw_if_any();

  Tally out_of_range("faces with out-of-range indices");
  Tally repeated("faces with a repeated vertex");
  for (std::size_t f = 0; f < mesh.num_faces(); ++f) {
    const int32_t* c = &mesh.faces[3 * f];
    for (int k = 0; k < 3; ++k)
      if (c[k] < 0 || static_cast<std::size_t>(c[k]) >= n) {
        out_of_range.add([&] {
          return source + ": " + face_name(mesh, f) + ": vertex index " + std::to_string(c[k]) +
                 " out of range (" + std::to_string(n) + " vertices)";
        });
        break;
      }
    if (c[0] == c[1] || c[1] == c[2] || c[2] == c[0])
      repeated.add([&] { return source + ": " + face_name(mesh, f) + ": repeated vertex"; });
  }
  out_of_range.throw_if_any();
  repeated.throw_if_any();

  // Zero area relative to the model's size: scale-free, so a millimetre
  // model and a kilometre model are judged alike. An angle of exactly 0
  // (two edges parallel in floating point) also counts, as it would break
  // every angle-based pass downstream; it shows as a zero cross product.
  const double area_floor = kZeroAreaRelative * squared_bbox_diagonal(mesh);
  Tally zero_area("zero-area faces");
  for (std::size_t f = 0; f < mesh.num_faces(); ++f) {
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
    if (area <= area_floor || at_a == 0 || at_b == 0 || at_c == 0)
      zero_area.add([&] { return source + ": " + face_name(mesh, f) + ": zero area"; });
  }
  zero_area.throw_if_any();

  const VertexCorners adjacency = build_vertex_corners(mesh);
  Tally non_manifold_edges("non-manifold edges");
  Tally inconsistent_edges("inconsistently oriented edges");
  Tally non_manifold_vertices("non-manifold vertices");
  walk_vertex_stars(
      mesh, adjacency,
      [&](int32_t u, int32_t v, const EdgeUse* uses, std::size_t count) {
        // Built only for the first offender: this runs for every edge.
        auto edge = [&] {
          return source + ": edge (" + std::to_string(u) + ", " + std::to_string(v) + ")";
        };
        if (count > 2) {
          non_manifold_edges.add([&] {
            std::string list;
            for (std::size_t i = 0; i < count && i < 8; ++i)
              list += (i ? ", " : "") + std::to_string(uses[i].face);
            if (count > 8) list += ", ...";
            return edge() + " is shared by " + std::to_string(count) + " faces (" + list +
                   "): non-manifold edge";
          });
        } else if (count == 2 && uses[0].forward == uses[1].forward) {
          inconsistent_edges.add([&] {
            return edge() + " is used in the same direction by faces " +
                   std::to_string(uses[0].face) + " and " + std::to_string(uses[1].face) +
                   ": inconsistent orientation";
          });
        }
      },
      [&](int32_t v, std::size_t fans) {
        if (fans > 1)
          non_manifold_vertices.add([&] {
            return source + ": vertex " + std::to_string(v) + " joins " + std::to_string(fans) +
                   " separate fans of faces: non-manifold vertex";
          });
      });
  non_manifold_edges.throw_if_any();
  inconsistent_edges.throw_if_any();
  non_manifold_vertices.throw_if_any();
}

}  // namespace ninety
