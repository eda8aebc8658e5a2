// Acceptance tests for the new vertex of a void (see fan_constraints.h).
#include "kernels/fan_constraints.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "mesh/degrees.h"
#include "surface/surface_index.h"

namespace ninety {

namespace {
constexpr double kReject = -std::numeric_limits<double>::infinity();
}  // namespace

void AngleBounds::finalize() {
  cos_max = cos_degrees(max_angle - margin);
  cos_min = cos_degrees(min_angle + margin);
  cos_fold = cos_degrees(fold_angle);
  cos_crease = cos_degrees(crease_angle);
}

FanConstraints::FanConstraints(const CornerMesh& mesh, const VoidRegion& region, const AngleBounds& bounds,
                               AcceptMode mode)
    : bounds_(bounds), mode_(mode) {
  m_ = region.edges();
  edges_.resize(static_cast<std::size_t>(m_));
  Vec3 sum;
  for (int32_t i = 0; i < m_; ++i) {
    RingEdge& g = edges_[i];
    g.a = position(mesh, region.ring[i]);
    g.b = position(mesh, region.ring[region.ring_next(i)]);
    g.e = g.b - g.a;
    g.len2 = norm2(g.e);
    g.len = std::sqrt(g.len2);
    g.inner = region.inner_normal[i];
    g.has_outer = region.outside[i] >= 0;
    g.outer = g.has_outer ? face_normal(mesh, CornerMesh::face_of(region.outside[i])) : Vec3{};
    g.old_crease_cos = g.has_outer ? dot(g.inner, g.outer) : 1.0;
    if (g.has_outer && bounds.input_creases) {
      const int32_t o = CornerMesh::face_of(region.outside[i]);
      const Vec3 c = (1.0 / 3.0) * (position(mesh, mesh.V[3 * o]) + position(mesh, mesh.V[3 * o + 1]) +
                                    position(mesh, mesh.V[3 * o + 2]));
      g.outer_input = bounds.input_creases->normal_near(c).value_or(g.outer);
    }
    mean_normal_ = mean_normal_ + g.inner;
  }
  for (int32_t v : region.ring) sum = sum + position(mesh, v);
  center_ = (1.0 / static_cast<double>(region.ring.size())) * sum;
  for (int32_t v : region.ring) radius_ = std::max(radius_, norm(position(mesh, v) - center_));
  mean_normal_ = normalized(mean_normal_);

  // What the removed triangles were like matters only to the relaxed modes.
  if (mode_ == AcceptMode::Strict) return;
  // Their largest angle by atan2, as triangle_angles gives it, but only at
  // corners whose cosine comes within kSlack of the smallest: any other
  // angle is smaller by far more than the rounding of either, so the
  // maximum is the same, with about one atan2 instead of three a triangle
  // (they were a tenth of a relaxed fan's cost). As the report's extremes.
  constexpr double kSlack = 1e-9;
  struct Corner {
    Vec3 u, v;
    double cosine;
  };
  thread_local std::vector<Corner> corners;
  corners.clear();
  double smallest = 1.0;
  bool all_numbers = true;
  for (int32_t t : region.faces) {
    Vec3 p[3];
    for (int k = 0; k < 3; ++k) p[k] = position(mesh, mesh.V[3 * t + k]);
    for (int k = 0; k < 3; ++k) {
      const Vec3 u = p[(k + 1) % 3] - p[k], v = p[(k + 2) % 3] - p[k];
      const double cosine = dot(u, v) / std::sqrt(norm2(u) * norm2(v));
      all_numbers = all_numbers && !std::isnan(cosine);  // NaN: a side of no length; atan2 decides
      smallest = std::min(smallest, cosine);
      corners.push_back({u, v, cosine});
    }
    if (is_bad_triangle(p[0], p[1], p[2], cos_degrees(bounds_.max_angle))) ++old_obtuse_;
  }
  for (const Corner& c : corners)
    if (!all_numbers || c.cosine <= smallest + kSlack)
      old_max_angle_ = std::max(old_max_angle_, std::atan2(norm(cross(c.u, c.v)), dot(c.u, c.v)) / kRadiansPerDegree);
}

bool FanConstraints::obtuse_by_sign(Vec3 p, int32_t allowed) const {
  // An angle above 90 degrees shows in the sign of a dot product, with no
  // root or division; with a positive bound cosine every such angle is
  // rejected (or counted) by the full test too, so this changes no result.
  int32_t obtuse = 0;
  for (int32_t i = 0; i < m_; ++i) {
    const RingEdge& g = edges_[i];
    const Vec3 u = g.a - p, w = g.b - p;
    // All three signs, or'ed without branches: which of them fails is a coin toss.
    obtuse += static_cast<int32_t>((dot(u, w) < 0) | (dot(g.e, u) > 0) | (dot(g.e, w) < 0));
    if (obtuse > allowed) return true;
  }
  return false;
}

bool FanConstraints::faces_right(const RingEdge& g, Vec3 p) const {
  const Vec3 nrm = cross(g.e, p - g.a);
  const double ln = norm(nrm);
  if (ln == 0) return false;
  if (dot(nrm, g.inner) < bounds_.cos_fold * ln) return false;
  if (!g.has_outer || dot(nrm, g.outer) >= std::min(g.old_crease_cos, bounds_.cos_crease) * ln) return true;
  if (!bounds_.input_creases) return false;
  const std::optional<Vec3> input = bounds_.input_creases->normal_near((1.0 / 3.0) * (g.a + g.b + p));
  return input && dot(nrm, g.outer) >= dot(*input, g.outer_input) * ln;
}

bool FanConstraints::keeps_orientation(Vec3 p) const {
  for (const RingEdge& g : edges_)
    if (!faces_right(g, p)) return false;
  return true;
}

double FanConstraints::score(Vec3 p) const {
  if (mode_ != AcceptMode::Strict) return score_relaxed(p);
  // Most darts miss, and most misses have an obtuse angle: decided cheaply first.
  if (bounds_.cos_max > 0 && obtuse_by_sign(p, 0)) return kReject;
  const double cmax = bounds_.cos_max, cmin = bounds_.cos_min;
  double worst_cos = -1.0;  // the largest cosine = the smallest angle
  for (int32_t i = 0; i < m_; ++i) {
    const RingEdge& g = edges_[i];
    const Vec3 u = g.a - p, w = g.b - p;
    const double lu = std::sqrt(norm2(u)), lw = std::sqrt(norm2(w)), le = g.len;
    if (lu == 0 || lw == 0) return kReject;
    // Apex at p: the diametral sphere test, generalised by the cosine bound.
    const double c_apex = dot(u, w) / (lu * lw);
    // Base at a: between e and -u; at b: between -e and w.
    const double c_a = -dot(g.e, u) / (le * lu);
    const double c_b = dot(g.e, w) / (le * lw);
    if (c_apex < cmax || c_a < cmax || c_b < cmax) return kReject;
    const double c_small = std::max({c_apex, c_a, c_b});
    if (c_small > cmin) return kReject;
    if (!faces_right(g, p)) return kReject;  // orientation and smoothness
    worst_cos = std::max(worst_cos, c_small);
  }
  return -worst_cos;
}

double FanConstraints::score_relaxed(Vec3 p) const {
  if (bounds_.cos_max > 0 && obtuse_by_sign(p, allowed_obtuse())) return kReject;
  const double cmin = bounds_.cos_min;
  int32_t obtuse = 0;
  double worst_cos = -1.0, largest_angle_cos = 1.0;
  for (int32_t i = 0; i < m_; ++i) {
    const RingEdge& g = edges_[i];
    if (!faces_right(g, p)) return kReject;
    // The three cosines (at a, b, p), sharing the squared side lengths;
    // the same operations, so the same bits, as one formula per corner.
    const Vec3 pa = p - g.a, pb = p - g.b, ab = g.a - g.b, ap = g.a - p, bp = g.b - p;
    const double l_e = g.len2, l_pa = norm2(pa), l_pb = norm2(pb);
    const double cosines[3] = {dot(g.e, pa) / std::sqrt(l_e * l_pa), dot(pb, ab) / std::sqrt(l_pb * l_e),
                               dot(ap, bp) / std::sqrt(l_pa * l_pb)};
    const double c_small = std::max({cosines[0], cosines[1], cosines[2]});
    const double c_large = std::min({cosines[0], cosines[1], cosines[2]});
    if (c_small > cmin) return kReject;
    if (c_large < bounds_.cos_max && ++obtuse > old_obtuse_) return kReject;
    largest_angle_cos = std::min(largest_angle_cos, c_large);
    worst_cos = std::max(worst_cos, c_small);
  }
  const double max_angle = obtuse > 0 ? std::acos(std::clamp(largest_angle_cos, -1.0, 1.0)) / kRadiansPerDegree : 0.0;
  if (obtuse > old_obtuse_) return kReject;
  if (mode_ == AcceptMode::Improving && obtuse >= old_obtuse_) return kReject;
  if (obtuse > 0 && max_angle > std::max(old_max_angle_, bounds_.max_angle) - bounds_.margin) return kReject;
  // Fewer obtuse first, then a smaller largest angle, then a larger smallest angle.
  return -1000.0 * obtuse - (obtuse > 0 ? max_angle : 0.0) - worst_cos;
}

bool FanConstraints::excludes_triangle(Vec3 q0, Vec3 q1, Vec3 q2) const {
  const Vec3 q[3] = {q0, q1, q2};
  // Start at the edge that excluded the last piece: neighbouring pieces of
  // a refinement are mostly excluded by the same region.
  for (int32_t step = 0; step < m_; ++step) {
    const int32_t i = (last_excluder_ + step) % m_;
    const RingEdge& g = edges_[i];
    bool in_ball = true, behind_a = true, behind_b = true;
    for (const Vec3& p : q) {
      in_ball = in_ball && dot(g.a - p, g.b - p) < 0;
      behind_a = behind_a && dot(p - g.a, g.e) < 0;
      behind_b = behind_b && dot(p - g.b, g.e) > 0;
      if (!(in_ball || behind_a || behind_b)) break;  // this edge excludes none of it
    }
    if (in_ball || behind_a || behind_b) {
      last_excluder_ = i;
      return true;
    }
  }
  return false;
}

}  // namespace ninety
