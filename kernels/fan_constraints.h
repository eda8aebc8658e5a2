// FanConstraints: the geometric conditions on the new vertex p of a void, so
// that every triangle (a_i, b_i, p) it creates is acceptable.
//
// For a bound of 90 degrees the conditions are the MeshImp primitives: p
// outside the diametral sphere of every ring edge (apex angle) and inside the
// slab between the planes through a_i and b_i perpendicular to the edge (base
// angles). General bounds are decided by exact cosine tests in double
// precision; a small margin keeps written files inside the bounds. Orientation
// and smoothness: the new triangle's normal stays within a bound of the
// removed triangle's on that edge, and the crease with the triangle outside
// does not sharpen past a bound.
#pragma once
#include <cstdint>
#include <vector>

#include "kernels/dart_sampler.h"
#include "kernels/void_region.h"
#include "mesh/vec3.h"
#include "quality/angles.h"

namespace ninety {

class SurfaceIndex;

struct AngleBounds {
  double max_angle = 90.0;  // degrees
  double min_angle = 0.0;   // degrees
  double margin = 1e-7;     // degrees kept inside both bounds
  double fold_angle = 40.0;   // new vs removed triangle normal, degrees
  double crease_angle = 60.0;  // new triangle vs outside neighbour, degrees
  // When set, a new triangle may also be as sharp against its outside
  // neighbour as the input surface is between their closest points (thin
  // needles and small closed components are sharp in the input itself).
  const SurfaceIndex* input_creases = nullptr;

  // Derived: cosines of the effective bounds.
  double cos_max = 0, cos_min = 1, cos_fold = 0, cos_crease = 0;
  void finalize();
};

// How an operator decides to commit.
enum class AcceptMode {
  Strict,        // every new triangle inside [min_angle, max_angle]
  NonWorsening,  // no more obtuse, max angle not up, min angle not below floor
  Improving,     // NonWorsening and strictly fewer obtuse triangles
};

class FanConstraints {
 public:
  // Captures the ring geometry and what the removed triangles were like.
  FanConstraints(const CornerMesh& mesh, const VoidRegion& region, const AngleBounds& bounds, AcceptMode mode);

  // -infinity when p is not acceptable; otherwise larger is better
  // (the smallest angle created, penalised by obtuse triangles in the
  // relaxed modes).
  double score(Vec3 p) const;
  // How many new triangles may be obtuse: none in Strict mode, as many as
  // the removed ones had in NonWorsening mode, one fewer in Improving mode.
  int32_t allowed_obtuse() const {
    return mode_ == AcceptMode::Strict ? 0 : mode_ == AcceptMode::NonWorsening ? old_obtuse_ : old_obtuse_ - 1;
  }
  // True when no point of triangle (q0, q1, q2) can be acceptable because it
  // lies wholly inside one exclusion region (a convex one: a diametral ball or
  // the outside of a slab plane). Only valid when can_prune().
  bool excludes_triangle(Vec3 q0, Vec3 q1, Vec3 q2) const;
  // Pruning needs every new triangle non-obtuse; it pays in Strict mode and
  // in an Improving one that must leave none (a relaxed pull's pool, never
  // refined so far, would be refined at a cost above the darts it saves).
  bool can_prune() const {
    return allowed_obtuse() <= 0 && mode_ != AcceptMode::NonWorsening && bounds_.max_angle <= 90.0;
  }
  // excludes_triangle as the sampler's pool pruner when can_prune(), else
  // none. It refers to this object, which must outlive the sampling.
  PruneFunction pruner() const {
    if (!can_prune()) return nullptr;
    return [this](Vec3 a, Vec3 b, Vec3 c) { return excludes_triangle(a, b, c); };
  }
  // False when no point of the triangles of `domain` can be the new apex:
  // clipped by every ring edge's slab (both base angles at most 90 degrees)
  // and fold wedge (the new triangle within the fold bound of the removed
  // one), nothing is left but pieces of no area or pieces wholly inside one
  // edge's diametral ball. When no new triangle may be obtuse every
  // acceptable point survives these cuts, so false proves the void hopeless
  // before any dart. See fan_slab_clip.cpp.
  // A piece left inside several balls together (none alone) has no
  // acceptable point either (ball_cover.h).
  bool may_hold_apex(const SampleDomain& domain) const;
  bool can_rule_out() const { return allowed_obtuse() <= 0 && bounds_.max_angle <= 90.0; }
  // can_rule_out() of a Strict fan, known before it is built (none of its
  // new triangles may be obtuse, whatever the removed ones were).
  static bool strict_can_rule_out(const AngleBounds& bounds) { return bounds.max_angle <= 90.0; }
  // True when the slabs and fold wedges of all ring edges (the convex
  // conditions may_hold_apex clips by) have no point in common anywhere in
  // the cube of half-size `reach` about the ring's centre, by a margin far
  // above rounding: then may_hold_apex is false for every domain inside that
  // cube, and the void is hopeless before the surface is even queried. A
  // small linear program (halfspace_program.h), no domain needed; false
  // says nothing. See fan_slab_clip.cpp.
  bool convex_conditions_disjoint(double reach) const;

  // True when every new triangle (a_i, b_i, p) faces within the fold bound
  // of the removed one on its edge and creases against the triangle
  // outside no sharper than the bound or than before (the orientation and
  // smoothness part of score(), valid in every mode).
  bool keeps_orientation(Vec3 p) const;

  Vec3 center() const { return center_; }  // centroid of the ring
  double radius() const { return radius_; }  // ring's distance from its centroid
  Vec3 mean_normal() const { return mean_normal_; }
  int32_t old_obtuse() const { return old_obtuse_; }  // counted in the relaxed modes only

 private:
  double score_relaxed(Vec3 p) const;
  struct RingEdge;
  // keeps_orientation for one ring edge.
  bool faces_right(const RingEdge& g, Vec3 p) const;
  // True when more than `allowed` new triangles have an angle above 90
  // degrees at p (decided by signs only; a verdict of the full test too
  // when the bound's cosine is positive). See score().
  bool obtuse_by_sign(Vec3 p, int32_t allowed) const;
  // The two plane normals (through edge i's a) of each edge's fold wedge,
  // zero where an edge has none; false when the fold bound allows 90
  // degrees or more and no wedge applies.
  bool fold_wedges(std::vector<Vec3>& wedge) const;

  AngleBounds bounds_;
  AcceptMode mode_;
  int32_t m_ = 0;
  // Ring edge i runs a -> b (e = b - a); inner is the removed triangle's
  // normal on it, outer the normal of the triangle outside (if any).
  struct RingEdge {
    Vec3 a, b, e, inner, outer;
    Vec3 outer_input;  // the input's normal nearest the outside triangle (with input_creases)
    double len = 0, len2 = 0, old_crease_cos = 1;
    bool has_outer = false;
  };
  std::vector<RingEdge> edges_;  // one allocation per void
  mutable int32_t last_excluder_ = 0;  // where excludes_triangle starts looking
  Vec3 center_, mean_normal_;
  double radius_ = 0;
  int32_t old_obtuse_ = 0;
  double old_max_angle_ = 0;
};

}  // namespace ninety
