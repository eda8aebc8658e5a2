// Marching cubes: extract the zero level set of an implicit scalar field
// sampled on a regular grid, as a welded, consistently oriented triangle mesh.
//
// Convention: f < 0 is inside, f >= 0 is outside (a sample exactly 0 counts as
// outside); triangles are counter-clockwise seen from outside (normals point
// towards increasing f).
//
// The extraction is classic cube-by-cube marching cubes with one vertex per
// sign-changing grid edge, shared by the (up to four) cells around that edge.
// Ambiguous faces are resolved with the asymptotic decider evaluated in a
// cell-independent way, so both cells sharing a face agree and the result is a
// 2-manifold without cracks; each cell's contour loops are triangulated without
// any diagonal that a neighbouring cell could also produce. The surface is
// closed whenever it does not leave the box (and always with close_at_box).
// Triangles are the usual scan-like mix of slivers, needles and obtuse ones.
//
// No zero-area faces: a vertex's position along its grid edge is clamped to
// [edge_clamp, 1 - edge_clamp], so no vertex sits on a grid corner (this is
// the "nudge away from the corner"; a sample exactly 0 simply counts as
// outside). Three vertices on three distinct edges of one cube are then never
// collinear (a line meets a convex body's boundary twice at most), and a fan
// centroid lies strictly inside its cube, so every triangle has an area of at
// least about 0.8 * edge_clamp^2 * cell^2 (the corner-cutting triangle).
// Nothing is removed or collapsed after extraction.
//
// Memory: O(nx * ny) scratch (two sample planes and the edge-vertex caches)
// plus the output; the grid is streamed plane by plane. With a Lipschitz bound
// on f, blocks of 4^3 cells (tested in groups of 16^3 first) that provably
// hold no surface are skipped without sampling them, so the cost scales with
// the surface area rather than the volume.
#pragma once
#include <array>
#include <cstddef>
#include <functional>

#include "mesh/flat_mesh.h"

namespace ninety::generate {

using ScalarField = std::function<double(double x, double y, double z)>;

// A regular grid: `cells[a]` cells along axis a between lo[a] and hi[a].
struct Grid {
  std::array<double, 3> lo{{0, 0, 0}};
  std::array<double, 3> hi{{1, 1, 1}};
  std::array<int, 3> cells{{1, 1, 1}};

  // Cubic cells: `resolution` cells along the longest side of [lo, hi], the
  // other sides rounded up to whole cells (hi grows accordingly).
  static Grid cubic(const std::array<double, 3>& lo, const std::array<double, 3>& hi,
                    int resolution);
};

struct MarchingCubesOptions {
  // An upper bound on |grad f| (f is L-Lipschitz). When > 0, blocks whose
  // centre value proves a constant sign are skipped. 0: sample everything.
  double lipschitz = 0.0;
  // Treat samples on the outer faces of the grid as outside, so the surface is
  // closed even where the shape touches the box.
  bool close_at_box = true;
  // Vertex parameter along its grid edge is kept in [edge_clamp, 1 - edge_clamp]
  // (0 allows vertices on grid corners, hence zero-area triangles).
  double edge_clamp = 1e-3;
  // Expected number of triangles (0: unknown), used only to reserve memory.
  std::size_t reserve_triangles = 0;
};

// `field` is called from one thread only, in a fixed order, so the output is
// deterministic. Throws std::invalid_argument on a bad grid or
// std::length_error when the mesh would exceed 32-bit indices.
FlatMesh marching_cubes(const ScalarField& field, const Grid& grid,
                        const MarchingCubesOptions& options = {});

}  // namespace ninety::generate
