// The after-pass contract check (see pass_checker.h).
#include "engine/pass_checker.h"

#include <cmath>
#include <cstdio>

#include "mesh/corner_mesh_integrity.h"

namespace ninety {

PassChecker::PassChecker(const Remesher& remesher) : last_obtuse_(remesher.count_bad()) {}

std::string PassChecker::check(const Remesher& remesher) {
  const CornerMesh& mesh = remesher.mesh();
  std::string broken = check_corner_mesh(mesh);
  if (!broken.empty()) return "corner table: " + broken;
  char line[256];
  const double floor_angle = remesher.bounds().min_angle;
  for (int32_t t = 0; t < mesh.face_slots(); ++t) {
    if (!mesh.face_alive(t)) continue;
    double a[3];
    triangle_angles(position(mesh, mesh.V[3 * t]), position(mesh, mesh.V[3 * t + 1]), position(mesh, mesh.V[3 * t + 2]),
                    a);
    for (double x : a)
      if (!(x > 0) || x < floor_angle - 1e-9) {
        std::snprintf(line, sizeof line, "triangle slot %d has an angle of %.12g degrees, below the floor %.12g", t, x,
                      floor_angle);
        return line;
      }
  }
  const int64_t obtuse = remesher.count_bad();
  if (obtuse > last_obtuse_) {
    std::snprintf(line, sizeof line, "the obtuse count rose from %lld to %lld", static_cast<long long>(last_obtuse_),
                  static_cast<long long>(obtuse));
    return line;
  }
  if (remesher.tracked_bad() != obtuse) {
    std::snprintf(line, sizeof line, "the passes track %lld obtuse triangles, a full count finds %lld",
                  static_cast<long long>(remesher.tracked_bad()), static_cast<long long>(obtuse));
    return line;
  }
  last_obtuse_ = obtuse;
  const double tolerance = 1e-9 * remesher.surface().bbox_diagonal();
  for (int32_t v = 0; v < mesh.vertex_slots(); ++v) {
    if (!mesh.vertex_alive(v)) continue;
    const double d = remesher.surface().closest_point(position(mesh, v)).distance;
    if (d > tolerance) {
      std::snprintf(line, sizeof line, "vertex slot %d lies %.3g from the input surface", v, d);
      return line;
    }
  }
  return "";
}

}  // namespace ninety
