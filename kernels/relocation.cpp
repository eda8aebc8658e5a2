// Relocation: remove one vertex and its edges, resample it in the void. An
// interior vertex is resampled on the input triangles under its star; a
// boundary vertex slides along the input boundary polyline between its two
// boundary neighbours, and a boundary corner never moves. An interior
// vertex's first candidate is its ring's centroid projected on the surface;
// in strict mode it is taken without darts when its star's smallest angle
// is at least that of the triangles around the star. A star proven to have
// no apex gets no dart.
#include <algorithm>
#include <cmath>
#include <limits>

#include "kernels/boundary_path.h"
#include "kernels/hopeless_star_memo.h"
#include "kernels/operator.h"
#include "kernels/recent_answers.h"
#include "kernels/steps_toward.h"
#include "kernels/surface_domain.h"
#include "mesh/degrees.h"

namespace ninety {

namespace {

// The preference's value where the fan accepts p, else -infinity. The
// preference is asked first: a point it refuses (an attractor's pull that
// would move away from the centre) is refused whatever the fan says, and it
// costs one distance against the fan's dozen angles.
double score_with_preference(const FanConstraints& fan, const Preference& preference, Vec3 p) {
  if (!preference) return fan.score(p);
  const double preferred = preference(p);
  if (!std::isfinite(preferred)) return -std::numeric_limits<double>::infinity();
  return std::isfinite(fan.score(p)) ? preferred : -std::numeric_limits<double>::infinity();
}

// The largest cosine of the angles of the triangles just outside the void
// (across its ring edges): the cosine of their smallest angle.
double outside_smallest_angle_cosine(const CornerMesh& mesh, const VoidRegion& region) {
  double largest = -1.0;
  for (int32_t o : region.outside) {
    if (o < 0) continue;
    const int32_t t = CornerMesh::face_of(o);
    for (int k = 0; k < 3; ++k) largest = std::max(largest, corner_cosine(mesh, 3 * t + k));
  }
  return largest;
}

// The closest surface point to a ring's centre, the first candidate of a
// relocation without a preference; a repeat (the improving retry of the
// same vertex) is answered from the last few of this thread.
Vec3 ring_seed(const SurfaceIndex& surface, Vec3 center, double radius) {
  thread_local RecentAnswers<Vec3, 4> recent;  // the three vertices of a triangle, and one more
  const SurfaceQuestion question{surface.serial(), center, radius, Vec3{}};
  if (const Vec3* known = recent.find(question)) return *known;
  // The ring lies on the surface, within `radius` of its centre.
  return recent.remember(question) = surface.closest_point(center, radius).point;
}

// The void of an interior vertex: its star, with v the only vertex inside.
bool interior_star_void(const CornerMesh& mesh, int32_t v, VoidRegion& region) {
  return build_star_void(mesh, v, region) && region.interior.size() == 1;
}

bool relocate_boundary_vertex(OperatorContext& ctx, int32_t v, AcceptMode mode, RandomStream& rng,
                              const Preference& preference) {
  CornerMesh& mesh = ctx.mesh;
  auto& track = ctx.boundary;
  if (track.segment_of_vertex.empty() || track.segment_of_vertex[v] < 0) return false;
  VoidRegion region;
  if (!build_boundary_fan(mesh, v, region)) return false;
  // The boundary runs ring.back() -> v -> ring.front(); a sharp turn is a corner.
  const int32_t before = region.ring.back(), after = region.ring.front();
  const Vec3 pv = position(mesh, v);
  const Vec3 d0 = normalized(pv - position(mesh, before)), d1 = normalized(position(mesh, after) - pv);
  if (dot(d0, d1) < std::cos(track.corner_angle * kRadiansPerDegree)) return false;
  // An input vertex with a sharp turn is a corner too, wherever its neighbours are.
  const auto& seg = ctx.surface.boundary_segments();
  const int32_t s = track.segment_of_vertex[v];
  const Vec3 s0 = ctx.surface.vertex(seg[2 * s]);
  if (norm(s0 - pv) == 0) {
    // v sits on an input vertex: check the input polyline's turn there.
    for (std::size_t q = 0; q < seg.size() / 2; ++q) {
      if (track.next_segment[q] != s) continue;
      Vec3 din = normalized(s0 - ctx.surface.vertex(seg[2 * q]));
      Vec3 dout = normalized(ctx.surface.vertex(seg[2 * s + 1]) - s0);
      if (dot(din, dout) < std::cos(track.corner_angle * kRadiansPerDegree)) return false;
      break;
    }
  }
  SampleDomain pieces;
  std::vector<int32_t> piece_segment;
  if (!boundary_path(ctx, before, after, pieces, piece_segment)) return false;

  FanConstraints fan(mesh, region, ctx.bounds, mode);
  auto score = [&](Vec3 p) { return score_with_preference(fan, preference, p); };
  SampleResult r = throw_darts(pieces, {}, ctx.sampler, rng, score, nullptr);
  ctx.darts += r.darts;
  if (!r.found) return false;
  mesh.x[v] = r.point.x;
  mesh.y[v] = r.point.y;
  mesh.z[v] = r.point.z;
  track.segment_of_vertex[v] = segment_under(pieces, piece_segment, r.point);
  return true;
}

}  // namespace

bool relocate_vertex(OperatorContext& ctx, int32_t v, AcceptMode mode, RandomStream& rng,
                     const Preference& preference, double near_first) {
  CornerMesh& mesh = ctx.mesh;
  if (mesh.is_pinned(v)) return false;
  if (mesh.is_boundary_vertex(v)) return relocate_boundary_vertex(ctx, v, mode, rng, preference);
  // Scratch kept per thread (a relocation never runs inside another one):
  // an attempt is a few microseconds, and these were a dozen allocations.
  thread_local VoidRegion region;
  thread_local SampleDomain domain;
  thread_local std::vector<Vec3> seeds;
  if (!interior_star_void(mesh, v, region)) return false;
  // No point under the star can be the new apex: hopeless, no dart needed.
  // A star proven so before is known by its positions alone; in Strict mode
  // that is asked before the fan is built, since many strict relocations
  // end there (see docs/benchmarks.md, "Why the code is as it is", hopeless
  // stars).
  thread_local std::vector<Vec3> star;
  auto memo_knows_hopeless = [&] {
    star.assign(1, position(mesh, v));
    for (int32_t w : region.ring) star.push_back(position(mesh, w));
    return HopelessStarMemo::known(v, star, ctx.bounds.cos_fold);
  };
  const bool asked_memo = mode == AcceptMode::Strict && FanConstraints::strict_can_rule_out(ctx.bounds);
  if (asked_memo && memo_knows_hopeless()) return false;
  FanConstraints fan(mesh, region, ctx.bounds, mode);
  if (fan.can_rule_out()) {
    if (!asked_memo && memo_knows_hopeless()) return false;
    // Most hopeless stars are told by their ring alone, without the surface
    // (the ring lies on it, so every surface point is within the bounding
    // box's diagonal of the ring's centre in each coordinate).
    if (fan.convex_conditions_disjoint(ctx.surface.bbox_diagonal() + fan.radius())) {
      HopelessStarMemo::remember(v, star, ctx.bounds.cos_fold);
      return false;
    }
  }
  seeds.clear();
  if (!preference) {
    const Vec3 seed = ring_seed(ctx.surface, fan.center(), fan.radius());
    // A strict seed whose smallest angle is no smaller than that of the
    // triangles around the void is taken as it is: the darts would only
    // raise an angle that is not the neighbourhood's smallest, and they
    // need the surface's pieces first. Taking any acceptable seed instead
    // lowered the minimum angle of some data-set runs; this bound keeps
    // them (see docs/benchmarks.md, "Why the code is as it is", seeds).
    if (mode == AcceptMode::Strict) {
      const double seed_score = fan.score(seed);  // minus the largest cosine of its star's smallest angles
      if (std::isfinite(seed_score) && seed_score >= -outside_smallest_angle_cosine(mesh, region)) {
        ++ctx.darts;
        mesh.x[v] = seed.x;
        mesh.y[v] = seed.y;
        mesh.z[v] = seed.z;
        return true;
      }
    }
    seeds.push_back(seed);
  }
  surface_domain(ctx.surface, fan.center(), fan.radius(), fan.mean_normal(), domain);
  if (fan.can_rule_out() && !fan.may_hold_apex(domain)) {
    HopelessStarMemo::remember(v, star, ctx.bounds.cos_fold);
    return false;
  }
  auto score = [&](Vec3 p) { return score_with_preference(fan, preference, p); };
  SamplerOptions rest = ctx.sampler;
  SampleResult r;
  if (near_first > 0) {
    thread_local SampleDomain near;
    clip_to_cube(domain, position(mesh, v), near_first * fan.radius(), near);
    SamplerOptions first = ctx.sampler;
    first.levels = std::min(first.levels, 1);
    r = throw_darts(near, seeds, first, rng, score, fan.pruner());
    ctx.darts += r.darts;
    rest.levels = std::max(0, ctx.sampler.levels - 2);
  }
  if (!r.found) {
    r = throw_darts(domain, seeds, rest, rng, score, fan.pruner());
    ctx.darts += r.darts;
  }
  if (!r.found) return false;
  mesh.x[v] = r.point.x;
  mesh.y[v] = r.point.y;
  mesh.z[v] = r.point.z;
  return true;
}

bool pull_vertex(OperatorContext& ctx, int32_t v, Vec3 target, const Preference& preference) {
  CornerMesh& mesh = ctx.mesh;
  if (mesh.is_boundary_or_pinned(v)) return false;
  thread_local VoidRegion region;  // scratch, as in relocate_vertex
  if (!interior_star_void(mesh, v, region)) return false;
  FanConstraints fan(mesh, region, ctx.bounds, AcceptMode::NonWorsening);
  // The farthest step toward the target that makes nothing worse.
  const std::optional<Vec3> q =
      farthest_step_toward(ctx.surface, position(mesh, v), target, [&](const SurfaceIndex::Closest& c) {
        ++ctx.darts;
        return std::isfinite(score_with_preference(fan, preference, c.point));
      });
  if (!q) return false;
  mesh.x[v] = q->x;
  mesh.y[v] = q->y;
  mesh.z[v] = q->z;
  return true;
}

}  // namespace ninety
