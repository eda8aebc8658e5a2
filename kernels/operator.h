// The five constrained-resampling operators of MeshImp, applied to one bad
// triangle. Each either commits an improvement that keeps the quality
// contract (see fan_constraints.h) or leaves the mesh exactly as it was.
// A kernel knows nothing of passes, threads or who schedules it.
#pragma once
#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "kernels/dart_sampler.h"
#include "kernels/fan_constraints.h"
#include "kernels/void_region.h"
#include "mesh/corner_mesh.h"
#include "mesh/random_stream.h"
#include "surface/surface_index.h"

namespace ninety {

enum class Operator : int {
  Relocation = 0,
  Ejection = 1,
  Injection = 2,
  AttractorEjection = 3,
  RepellerInjection = 4,
};
constexpr int kOperatorCount = 5;
const char* operator_name(Operator op);
// Parses "relocation", "ejection", ...; false when unknown.
bool parse_operator(const std::string& name, Operator& op);

// Where the mesh's boundary vertices lie on the input boundary polyline.
struct BoundaryTrack {
  std::vector<int32_t> segment_of_vertex;  // input boundary segment per vertex slot, -1 inside
  std::vector<int32_t> next_segment;       // along the input boundary loop
  double corner_angle = 30.0;              // turning angle (degrees) that makes a fixed corner
  void init(const CornerMesh& mesh, const SurfaceIndex& surface);
};

struct OperatorContext {
  CornerMesh& mesh;
  const SurfaceIndex& surface;
  BoundaryTrack& boundary;
  AngleBounds bounds;
  SamplerOptions sampler;
  AcceptMode mode = AcceptMode::Strict;
  bool wide_voids = false;  // also try the larger voids
  int64_t darts = 0;  // darts thrown, for statistics
  SlotAllocator* slots = nullptr;  // where edits take slots; nullptr: the mesh's free lists
};

// Extra preference among acceptable points (higher is better), or -inf to
// refuse one; used by the attractor and repeller pulls.
using Preference = std::function<double(Vec3)>;

// Applies `op` to bad triangle t; true when the mesh changed.
bool apply_operator(Operator op, OperatorContext& ctx, int32_t t, RandomStream& rng);

// The building blocks, exposed for the composite operators and the tests.
// near_first > 0 (an interior vertex only): the first two dart levels go
// to the surface within a cube of half-size near_first * the star's radius
// about the vertex, the rest to the whole star (the same number of levels).
bool relocate_vertex(OperatorContext& ctx, int32_t v, AcceptMode mode, RandomStream& rng,
                     const Preference& preference = nullptr, double near_first = 0);
// A non-worsening move of interior vertex v toward `target`: the farthest
// of 1, 1/2, 1/4, 1/8 of the way there (projected on the input surface)
// that `preference` does not refuse. No darts: the attractor and repeller
// pull a whole ring this way before each resample.
bool pull_vertex(OperatorContext& ctx, int32_t v, Vec3 target, const Preference& preference);
bool eject_edge(OperatorContext& ctx, int32_t u, int32_t v, AcceptMode mode, RandomStream& rng);
bool inject_into(OperatorContext& ctx, const std::vector<int32_t>& faces, AcceptMode mode, RandomStream& rng);
// A new vertex on a boundary edge (a, b) of the void `faces` / of triangle t.
bool inject_on_boundary(OperatorContext& ctx, const std::vector<int32_t>& faces, int32_t a, int32_t b,
                        AcceptMode mode, RandomStream& rng);
bool inject_on_boundary_of(OperatorContext& ctx, int32_t t, AcceptMode mode, RandomStream& rng);
// Removes mesh-boundary vertex v with two triangles on a straight stretch of
// boundary, making its two triangles one (strictly acceptable; the inner
// neighbour may first move, non-worsening, to make room); the boundary's
// ejection. See boundary_removal.cpp.
bool remove_boundary_vertex(OperatorContext& ctx, int32_t v, RandomStream& rng);
// refill_void with the context's slot allocator.
int32_t refill_with(OperatorContext& ctx, const VoidRegion& region, Vec3 p);
// The void-filling step shared by ejection and injection.
bool resample_closed_void(OperatorContext& ctx, const VoidRegion& region, AcceptMode mode, RandomStream& rng);
// The candidate voids of each operator for a bad triangle.
// `wide` adds larger voids for triangles that resisted the small ones.
std::vector<std::array<int32_t, 2>> ejection_pairs(const CornerMesh& mesh, int32_t t, bool wide);
std::vector<std::vector<int32_t>> injection_face_sets(const CornerMesh& mesh, int32_t t, bool wide);
// Random non-worsening relocations of the vertices within `rings` edges of
// bad triangle t; returns how many moved. For triangles that resist.
int shake_neighbourhood(OperatorContext& ctx, int32_t t, int rings, RandomStream& rng);
// For a bad triangle t that resists: give one of its interior vertices a
// further neighbour by flipping an edge of its link, then relocate it
// (strictly); the flip is undone when the relocation fails. See edge_flip.cpp.
// With `assist_tries` > 0, an assisted relocation (below) follows a failed
// strict one before the flip is undone.
bool flip_then_relocate(OperatorContext& ctx, int32_t t, RandomStream& rng, int assist_tries = 0);
// For a bad triangle t that resists: relocate one of its interior vertices
// after first moving one of its neighbours a little (non-worsening), up to
// `tries_per_neighbour` times per neighbour; kept only when the two stars'
// bad triangles strictly drop. See assisted_relocation.cpp.
bool assisted_relocation(OperatorContext& ctx, int32_t t, int tries_per_neighbour, RandomStream& rng);
// For a bad triangle t that resists: move one of its interior vertices
// together with the interior vertices within `depth` edges of it, in small
// steps on the input surface, until their stars' angles are under the bound;
// kept only when the touched triangles' bad count strictly drops and none
// gets worse, else every position is restored. See joint_relocation.cpp.
bool joint_relocation(OperatorContext& ctx, int32_t t, int depth, RandomStream& rng);
// Its search on given interior vertices, judged by the caller: `verdict()`
// says how many bad triangles the current positions leave (-1 when they may
// not be kept), and the best positions below `bad_before` are kept; true
// when some were, else every position is restored. `soft` (sorted): the
// triangles the caller has just made, which may start below the floor (the
// search then pushes their angles up to it; the verdict decides).
bool joint_search(OperatorContext& ctx, std::vector<int32_t> movable, const std::vector<int32_t>& soft,
                  int32_t bad_before, const std::function<int32_t()>& verdict, RandomStream& rng);
// For a bad triangle t with a rigid vertex (two triangles on the boundary,
// four or fewer inside): flip an edge of its link to give it a triangle,
// flip an edge of the link of the vertex that lost one when that one became
// rigid, and move the interior vertices around jointly until every changed
// triangle is within the bounds; else everything is undone. See
// valence_transfer.cpp.
bool valence_transfer(OperatorContext& ctx, int32_t t, RandomStream& rng);
// The parts, for flip-then-relocate: the triangles with a vertex within two
// edges of v (all that moving v or a neighbour of it can change); the bad
// ones among `faces`; and the assisted relocation of v itself, kept when the
// bad triangles among `watched` drop below `bad_before`.
void faces_near_vertex(const CornerMesh& mesh, int32_t v, std::vector<int32_t>& out);
int32_t bad_among(const CornerMesh& mesh, const std::vector<int32_t>& faces, double cos_bad);
bool assist_vertex(OperatorContext& ctx, int32_t v, const std::vector<int32_t>& watched, int32_t bad_before,
                   int tries_per_neighbour, RandomStream& rng);
// The triangle's corner with the largest angle.
int32_t largest_angle_corner(const CornerMesh& mesh, int32_t t);
// The triangle's vertices, the one at its largest angle first (the order
// the operators and escapes try them in).
std::array<int32_t, 3> vertices_worst_first(const CornerMesh& mesh, int32_t t);

}  // namespace ninety
