// Centroid smoothing: a relocation with two deterministic candidate lines
// instead of darts. An interior vertex moves toward the centroid of its
// ring, projected on the input surface: the whole way, else a half, a
// quarter or an eighth of it; then likewise toward the area-weighted
// centroid of its star's triangles. The first of these positions that
// makes its star better without making any of it worse is kept:
//   - no more obtuse triangles in the star;
//   - its largest angle no larger (or every angle within the bound);
//   - its smallest angle no smaller;
//   - at least one of the three strictly better;
// and the angle floor, orientation and crease bounds of every relocation.
// So it keeps the quality contract the way the partial-improvement mode
// does, and it never lowers a star's smallest angle.
//
// A move costs up to eight closest-point queries and no dart. On
// marching-cubes meshes, where the operators' darts spend most of a run,
// four sweeps of it over the vertices of the obtuse triangles fix four in
// five of them (see Remesher::smooth_bad_neighbourhoods and docs/benchmarks.md).
#pragma once
#include <cstdint>

#include "kernels/operator.h"

namespace ninety {

// The angles of the triangles (ring[i], ring[i+1], p) that the smoothing
// move compares: how many are above the bound, and the cosines of the
// largest and the smallest angle among them.
struct StarQuality {
  int32_t obtuse = 0;
  double largest_cos = 1.0;    // cosine of the largest angle (the smallest cosine)
  double smallest_cos = -1.0;  // cosine of the smallest angle (the largest cosine)
};
StarQuality star_quality(const CornerMesh& mesh, const VoidRegion& region, Vec3 p, double cos_max);

// Adds triangle (a, b, c) to what q describes.
void include_triangle(StarQuality& q, Vec3 a, Vec3 b, Vec3 c, double cos_max);

// True when `after` is better than `before` and nowhere worse, as above.
bool star_improves(const StarQuality& before, const StarQuality& after, double cos_max);

// star_improves(before, the triangles (ring[i], ring[i+1], p)) and each of
// them above the angle floor (the bounds' cos_min); `closed`: the last
// ring vertex joins the first.
bool star_improves_at(const Vec3* ring, int32_t m, bool closed, Vec3 p, const StarQuality& before,
                      const AngleBounds& bounds);

// When each attempt and move happened, per vertex slot (-1: never), for
// sweeps that try the same vertices again: a vertex whose last attempt
// failed and none of whose read positions has moved since would fail
// again (the move depends on nothing else), so it is skipped. `now` must
// grow between attempts that may see each other's moves; equal stamps
// count as moved since.
struct SmoothingStamps {
  int32_t* tried_at = nullptr;
  int32_t* moved_at = nullptr;
  int32_t now = 0;
};

// Moves interior vertex v (ctx.bounds; ctx.mode is not used) as above;
// true when it moved. A boundary vertex, or one whose star is not a plain
// disk, is left alone. Writes only v's position (and v's stamps), reads
// v, its ring and the far corners of the triangles outside its star, all
// within two edges of v: vertices three edges apart may move at the same
// time.
bool smooth_toward_centroid(OperatorContext& ctx, int32_t v, SmoothingStamps* stamps = nullptr);

// The move's search against a given baseline: `before` describes the
// triangles that v's star (`region`, built on the mesh as it is) replaces,
// which need not be v's star itself (a flip just before the move changed
// it). With `may_stay`, v's current position is the first candidate. True
// when v's star at its (new or current) position improves on `before`;
// writes v's position only.
bool smooth_from(OperatorContext& ctx, int32_t v, const VoidRegion& region, const StarQuality& before, bool may_stay);

}  // namespace ninety
