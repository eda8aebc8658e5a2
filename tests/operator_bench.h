// Shared by the kernel tests: a mesh with its input surface and the bounds
// of a run on it (OperatorBench), and the bad count and smallest angle of
// a whole mesh (measure_angles).
#pragma once
#include <algorithm>
#include <memory>

#include "kernels/operator.h"
#include "mesh/corner_mesh.h"
#include "mesh/flat_mesh.h"

namespace ninety::test {

struct OperatorBench {
  FlatMesh flat;
  std::unique_ptr<SurfaceIndex> surface;
  CornerMesh mesh;
  BoundaryTrack track;
  AngleBounds bounds;
  // A mesh that is also its own input surface.
  explicit OperatorBench(FlatMesh f, double min_angle = 0.0) : flat(std::move(f)), surface(new SurfaceIndex(flat)) {
    mesh = CornerMesh::from_flat(flat);
    track.init(mesh, *surface);
    bounds.max_angle = 90;
    bounds.min_angle = min_angle;
    bounds.finalize();
  }
  // A working mesh `f` whose vertices lie on the separate input surface `input`.
  // Its boundary lies inside the input surface, on no input boundary
  // segment, so its boundary vertices never move (BoundaryTrack::init
  // would take the working mesh for the input).
  OperatorBench(const FlatMesh& f, FlatMesh input, double min_angle)
      : flat(std::move(input)), surface(new SurfaceIndex(flat)) {
    mesh = CornerMesh::from_flat(f);
    track.segment_of_vertex.assign(static_cast<std::size_t>(mesh.vertex_slots()), -1);
    bounds.max_angle = 90;
    bounds.min_angle = min_angle;
    bounds.finalize();
  }
  OperatorContext context() { return OperatorContext{mesh, *surface, track, bounds, SamplerOptions{}}; }
};

struct MeshAngles {
  int64_t bad = 0;
  double min_angle = 180;
};

// The live triangles' bad count (an angle above the bound of cosine
// cos_max) and smallest angle in degrees.
inline MeshAngles measure_angles(const CornerMesh& m, double cos_max) {
  MeshAngles a;
  for (int32_t t = 0; t < m.face_slots(); ++t) {
    if (!m.face_alive(t)) continue;
    Vec3 p[3];
    for (int k = 0; k < 3; ++k) p[k] = position(m, m.V[3 * t + k]);
    double ang[3];
    triangle_angles(p[0], p[1], p[2], ang);
    a.min_angle = std::min({a.min_angle, ang[0], ang[1], ang[2]});
    if (is_bad_triangle(p[0], p[1], p[2], cos_max)) ++a.bad;
  }
  return a;
}

// The bench's angle floor set to its mesh's own minimum angle, as a run
// with the default options has it; returns the angles it started from.
inline MeshAngles floor_at_input_minimum(OperatorBench& b) {
  const MeshAngles start = measure_angles(b.mesh, b.bounds.cos_max);
  b.bounds.min_angle = start.min_angle;
  b.bounds.finalize();
  return start;
}

}  // namespace ninety::test
