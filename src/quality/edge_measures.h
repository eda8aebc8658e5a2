// Measures over the interior edges of a mesh: the Delaunay property and the
// dihedral turn, as `ninety check` reports them.
//
// An interior edge is locally Delaunay when the two angles opposite it sum
// to at most 180 degrees (within `tolerance`); a non-obtuse mesh has every
// edge so. The turn of an edge is the angle between its two triangles'
// normals (0 on a flat stretch, 90 at a cube's edge).
#pragma once
#include <cstdint>

#include "mesh/corner_mesh.h"

namespace ninety {

struct EdgeMeasures {
  int64_t interior_edges = 0;
  int64_t non_delaunay_edges = 0;
  double max_opposite_angle_sum = 0;  // degrees
  double max_turn = 0;                // degrees
};

EdgeMeasures measure_interior_edges(const CornerMesh& mesh, double tolerance = 1e-9);

}  // namespace ninety
