// Joint relocation: a bad triangle's vertex and the interior vertices around
// it (its one-ring, or out to its two-ring) move together, in small steps on
// the input surface, to bring every angle of their stars under the bound.
//
// Why: on marching-cubes meshes the last survivors sit at rigid vertices,
// typically a 4-valent one in a nearly flat region. Its four apex angles sum
// to about 360 degrees, so each must be about 90: the link's diagonals must
// be nearly perpendicular and the vertex must sit where they cross. When they
// are not, the best position of the vertex alone still leaves an angle above
// 90 (91 degrees on a 30k blobs mesh), no flip or ejection helps, and the
// random neighbour moves of the assisted relocation rarely hit the narrow set
// of link shapes that work. Moving the link vertices and the vertex at once,
// guided by how far every angle of the touched triangles is above the bound,
// finds such a shape when one exists nearby.
//
// How: a pattern search. Each movable vertex in turn tries steps in eight
// directions of its tangent plane; a trial point is projected onto the input
// surface (SurfaceIndex closest point), so every position stays on it. A step
// is kept when it lowers the sum of squared excesses of the touched
// triangles' angles over a target just under the bound, and it never breaks a
// hard constraint: no angle of a changed triangle below the floor (a triangle
// already below it never changes), no triangle turning more than
// the fold bound from its normal before the move, no crease with a neighbour
// sharpening past the crease bound (or past what it was). Step lengths halve
// where no direction helps. The result is kept only when the touched
// triangles' bad count strictly drops (a triangle counts as repaired only
// inside the written-file margin of the bound), no triangle's largest angle
// grows past that margin, and none that stays bad gets a larger angle;
// otherwise every position is restored, so a failed attempt leaves the mesh
// bit-identical. Topology never changes. Each trial point counts as a dart.
//
// Reach: with depth d the moved vertices lie within d edges of the bad
// triangle's vertex; the stars they change within d + 1, and the creases and
// normals read within d + 2 (see patch_rings in remesher.cpp).
#include <algorithm>
#include <cmath>
#include <limits>

#include "kernels/operator.h"
#include "mesh/degrees.h"
#include "mesh/vertex_rings.h"

namespace ninety {

namespace {

constexpr double kInfeasible = std::numeric_limits<double>::infinity();
// How far under the bound the search aims, degrees: room for the margin and
// for the projection's small error.
constexpr double kTargetSlack = 0.02;
constexpr int kDirections = 8;
// Budget: most searches that succeed do so within 16 sweeps (hemisphere and
// blobs runs); one that found its best positions stops a few sweeps after.
constexpr int kMaxSweeps = 32;
constexpr int kSweepsAfterBest = 4;

void set_position(CornerMesh& mesh, int32_t v, Vec3 p) {
  mesh.x[v] = p.x;
  mesh.y[v] = p.y;
  mesh.z[v] = p.z;
}

Vec3 raw_normal(const CornerMesh& mesh, int32_t t) {
  const Vec3 a = position(mesh, mesh.V[3 * t]), b = position(mesh, mesh.V[3 * t + 1]),
             c = position(mesh, mesh.V[3 * t + 2]);
  return cross(b - a, c - a);
}

// The triangles whose positions a joint move may change, and what they were.
class JointProblem {
 public:
  // `soft`: sorted triangles the caller has just made (by flips), whose
  // floor is a penalty here rather than a hard bound, so that a search may
  // start with them below it; the caller's verdict decides on them.
  JointProblem(OperatorContext& ctx, std::vector<int32_t> movable, const std::vector<int32_t>& soft = {})
      : ctx_(ctx), movable_(std::move(movable)) {
    CornerMesh& mesh = ctx_.mesh;
    const double cos_bad = cos_degrees(ctx_.bounds.max_angle);
    std::vector<int32_t> corners;
    for (int32_t u : movable_) {
      mesh.corners_around(u, corners);
      for (int32_t c : corners) faces_.push_back(CornerMesh::face_of(c));
      start_.push_back(position(mesh, u));
    }
    std::sort(faces_.begin(), faces_.end());
    faces_.erase(std::unique(faces_.begin(), faces_.end()), faces_.end());
    const std::size_t n = faces_.size();
    old_normal_.resize(n);
    old_bad_.resize(n);
    old_max_cos_.resize(n);
    penalty_.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      const int32_t t = faces_[i];
      old_normal_[i] = normalized(raw_normal(mesh, t));
      double lo = 1.0, hi = -1.0;
      cosines(t, lo, hi);
      old_max_cos_[i] = lo;  // the smallest cosine: the largest angle
      // A triangle already below the floor may not change at all: the
      // contract wants every triangle a move makes at or above it.
      soft_.push_back(std::binary_search(soft.begin(), soft.end(), t));
      below_floor_.push_back(hi > ctx_.bounds.cos_min && !soft_[i]);
      old_bad_[i] = lo < cos_bad;
      bad_before_ += old_bad_[i];
    }
    // Star of each movable vertex as indices into faces_.
    stars_.resize(movable_.size());
    for (std::size_t k = 0; k < movable_.size(); ++k) {
      mesh.corners_around(movable_[k], corners);
      for (int32_t c : corners) stars_[k].push_back(index_of(CornerMesh::face_of(c)));
    }
    // Every edge of a touched triangle with the triangle across it, once.
    for (std::size_t i = 0; i < n; ++i)
      for (int k = 0; k < 3; ++k) {
        const int32_t o = mesh.O[3 * faces_[i] + k];
        if (o < 0) continue;
        const int32_t g = CornerMesh::face_of(o);
        const int32_t j = index_of(g);
        if (j >= 0 && static_cast<std::size_t>(j) < i) continue;  // seen from the other side
        Crease e;
        e.f = static_cast<int32_t>(i);
        e.g = g;
        e.g_index = j;
        const Vec3 ng = normalized(raw_normal(mesh, g));
        e.limit = std::min(dot(old_normal_[i], ng), ctx_.bounds.cos_crease);
        creases_.push_back(e);
      }
    face_creases_.resize(n);
    for (std::size_t e = 0; e < creases_.size(); ++e) {
      face_creases_[creases_[e].f].push_back(static_cast<int32_t>(e));
      if (creases_[e].g_index >= 0) face_creases_[creases_[e].g_index].push_back(static_cast<int32_t>(e));
    }
    for (std::size_t i = 0; i < n; ++i) penalty_[i] = face_penalty(static_cast<int32_t>(i), true);
  }

  int32_t bad_before() const { return bad_before_; }
  std::size_t size() const { return movable_.size(); }
  int32_t vertex(std::size_t k) const { return movable_[k]; }

  // Puts every moved vertex back exactly where it was.
  void restore() {
    for (std::size_t k = 0; k < movable_.size(); ++k) set_position(ctx_.mesh, movable_[k], start_[k]);
  }

  double total() const {
    double s = 0;
    for (double p : penalty_) s += p;
    return s;
  }

  // The penalty of vertex k's star with the vertex where it is now; infinity
  // when a hard constraint breaks. Fills `scratch` with the per-face values.
  double star_penalty(std::size_t k, std::vector<double>& scratch) const {
    double s = 0;
    scratch.clear();
    for (int32_t i : stars_[k]) {
      const double p = face_penalty(i);
      if (p == kInfeasible) return kInfeasible;
      for (int32_t e : face_creases_[i])
        if (!crease_ok(creases_[e])) return kInfeasible;
      scratch.push_back(p);
      s += p;
    }
    return s;
  }
  double current_star_penalty(std::size_t k) const {
    double s = 0;
    for (int32_t i : stars_[k]) s += penalty_[i];
    return s;
  }
  void commit_star(std::size_t k, const std::vector<double>& values) {
    for (std::size_t j = 0; j < stars_[k].size(); ++j) penalty_[stars_[k][j]] = values[j];
  }

  // The unit normal of vertex k's star (area-weighted), for its tangent plane.
  Vec3 vertex_normal(std::size_t k) const {
    Vec3 s;
    for (int32_t i : stars_[k]) s = s + raw_normal(ctx_.mesh, faces_[i]);
    return normalized(s);
  }
  double mean_edge(std::size_t k) const {
    std::vector<int32_t> corners;
    ctx_.mesh.corners_around(movable_[k], corners);
    const Vec3 p = position(ctx_.mesh, movable_[k]);
    double s = 0;
    for (int32_t c : corners) s += norm(position(ctx_.mesh, ctx_.mesh.V[CornerMesh::next(c)]) - p);
    return s / static_cast<double>(corners.size());
  }

  // The contract's verdict on the current positions (see the header): the
  // number of bad triangles left among the touched ones, or -1 when the
  // positions may not be kept (a triangle's largest angle grew past the
  // written-file margin of the bound, or grew while it was above the bound).
  // A triangle counts as repaired only inside the margin.
  int32_t verdict() const {
    int32_t bad = 0;
    for (std::size_t i = 0; i < faces_.size(); ++i) {
      double lo = 1.0, hi = -1.0;
      cosines(faces_[i], lo, hi);
      if (lo >= ctx_.bounds.cos_max) continue;
      if (lo < old_max_cos_[i]) return -1;
      bad += old_bad_[i];
    }
    return bad;
  }
  std::vector<Vec3> positions() const {
    std::vector<Vec3> out;
    for (int32_t u : movable_) out.push_back(position(ctx_.mesh, u));
    return out;
  }
  void set_positions(const std::vector<Vec3>& p) {
    for (std::size_t k = 0; k < movable_.size(); ++k) set_position(ctx_.mesh, movable_[k], p[k]);
  }

 private:
  struct Crease {
    int32_t f = -1;        // index into faces_
    int32_t g = -1;        // the triangle across the edge
    int32_t g_index = -1;  // its index into faces_, -1 when it does not move
    double limit = 0;      // the smallest allowed cosine between their normals
  };

  int32_t index_of(int32_t t) const {
    auto it = std::lower_bound(faces_.begin(), faces_.end(), t);
    return (it != faces_.end() && *it == t) ? static_cast<int32_t>(it - faces_.begin()) : -1;
  }

  // The smallest and largest cosine of triangle t's angles.
  void cosines(int32_t t, double& lo, double& hi) const {
    const CornerMesh& mesh = ctx_.mesh;
    const Vec3 p[3] = {position(mesh, mesh.V[3 * t]), position(mesh, mesh.V[3 * t + 1]),
                       position(mesh, mesh.V[3 * t + 2])};
    lo = 1.0;
    hi = -1.0;
    for (int k = 0; k < 3; ++k) {
      const Vec3 u = p[(k + 1) % 3] - p[k], v = p[(k + 2) % 3] - p[k];
      const double den = std::sqrt(norm2(u) * norm2(v));
      const double c = den > 0 ? dot(u, v) / den : 1.0;
      lo = std::min(lo, c);
      hi = std::max(hi, c);
    }
  }

  // The penalty of touched triangle i as it is now, infinity when it breaks
  // a hard constraint; `as_found` for the positions before any move.
  double face_penalty(int32_t i, bool as_found = false) const {
    if (below_floor_[i] && !as_found) return kInfeasible;
    const CornerMesh& mesh = ctx_.mesh;
    const int32_t t = faces_[i];
    const Vec3 p[3] = {position(mesh, mesh.V[3 * t]), position(mesh, mesh.V[3 * t + 1]),
                       position(mesh, mesh.V[3 * t + 2])};
    const Vec3 nrm = cross(p[1] - p[0], p[2] - p[0]);
    const double ln = norm(nrm);
    if (!as_found && (!(ln > 0) || dot(nrm, old_normal_[i]) < ctx_.bounds.cos_fold * ln)) return kInfeasible;
    const double target = ctx_.bounds.max_angle - kTargetSlack;
    const double floor_target = ctx_.bounds.min_angle + kTargetSlack;
    double s = 0;
    for (int k = 0; k < 3; ++k) {
      const Vec3 u = p[(k + 1) % 3] - p[k], v = p[(k + 2) % 3] - p[k];
      const double c = dot(u, v) / std::sqrt(norm2(u) * norm2(v));
      if (c > ctx_.bounds.cos_min && !as_found && !soft_[i]) return kInfeasible;
      // Most angles lie well inside both targets and add nothing: their
      // cosine says so without the arc cosine (a slack far above rounding,
      // so the angles that do count are exactly as before).
      if (c > cos_target_ + kCosineSlack && (!soft_[i] || c < cos_floor_target_ - kCosineSlack)) continue;
      const double angle = std::acos(std::clamp(c, -1.0, 1.0)) / kRadiansPerDegree;
      if (angle > target) s += (angle - target) * (angle - target);
      if (soft_[i] && angle < floor_target) s += (floor_target - angle) * (floor_target - angle);
    }
    return s;
  }

  bool crease_ok(const Crease& e) const {
    const Vec3 nf = raw_normal(ctx_.mesh, faces_[e.f]), ng = raw_normal(ctx_.mesh, e.g);
    return dot(nf, ng) >= e.limit * std::sqrt(norm2(nf) * norm2(ng));
  }

  static constexpr double kCosineSlack = 1e-9;
  OperatorContext& ctx_;
  // Cosines of the search's targets (see face_penalty).
  const double cos_target_ = std::cos((ctx_.bounds.max_angle - kTargetSlack) * kRadiansPerDegree);
  const double cos_floor_target_ = std::cos((ctx_.bounds.min_angle + kTargetSlack) * kRadiansPerDegree);
  std::vector<int32_t> movable_;
  std::vector<Vec3> start_;
  std::vector<int32_t> faces_;
  std::vector<Vec3> old_normal_;
  std::vector<uint8_t> old_bad_;
  std::vector<double> old_max_cos_, penalty_;
  std::vector<uint8_t> below_floor_, soft_;
  std::vector<std::vector<int32_t>> stars_, face_creases_;
  std::vector<Crease> creases_;
  int32_t bad_before_ = 0;
};

// The interior vertices within `depth` edges of v, v first, in a fixed order.
std::vector<int32_t> movable_around(const CornerMesh& mesh, int32_t v, int depth) {
  std::vector<int32_t> out{v}, corners;
  walk_rings(mesh, out, depth, RingSteps::NextOnly, corners, [&](int32_t w) {
    return !mesh.is_boundary_or_pinned(w) && std::find(out.begin(), out.end(), w) == out.end();
  });
  return out;
}

// The pattern search (see the header): `verdict()` is the number of bad
// triangles the current positions leave, or -1 when they may not be kept;
// positions are kept when it falls below `bad_before`.
template <class Verdict>
bool search(OperatorContext& ctx, JointProblem& problem, int32_t bad_before, const Verdict& verdict,
            RandomStream& rng) {
  CornerMesh& mesh = ctx.mesh;
  const std::size_t n = problem.size();
  std::vector<double> step(n), floor_step(n), scratch, best_values;
  for (std::size_t k = 0; k < n; ++k) {
    step[k] = 0.125 * problem.mean_edge(k);
    floor_step[k] = 1e-5 * step[k];
  }
  const double start_total = problem.total();
  // The best positions the contract allows: fewest bad triangles left.
  int32_t best_bad = bad_before;
  std::vector<Vec3> best_positions;
  int best_sweep = 0;
  for (int sweep = 0; sweep < kMaxSweeps && best_bad > 0; ++sweep) {
    if (!best_positions.empty() && sweep - best_sweep > kSweepsAfterBest) break;
    bool any = false;
    for (std::size_t k = 0; k < n; ++k) {
      if (step[k] < floor_step[k]) continue;
      any = true;
      const int32_t u = problem.vertex(k);
      const Vec3 here = position(mesh, u);
      const double now = problem.current_star_penalty(k);
      const Vec3 nrm = problem.vertex_normal(k);
      const Vec3 axis = std::fabs(nrm.x) < 0.6 ? Vec3{1, 0, 0} : Vec3{0, 1, 0};
      const Vec3 t1 = normalized(cross(nrm, axis)), t2 = cross(nrm, t1);
      const double offset = rng.uniform() * (2.0 * kPi / kDirections);
      double best = now;
      Vec3 best_point = here;
      for (int d = 0; d < kDirections; ++d) {
        const double a = offset + d * (2.0 * kPi / kDirections);
        const Vec3 q = here + step[k] * (std::cos(a) * t1 + std::sin(a) * t2);
        // `here` lies on the surface, step[k] from q: the closest point is
        // within that (the unbounded search visited far more of the tree).
        const SurfaceIndex::Closest hit = ctx.surface.closest_point(q, step[k]);
        ++ctx.darts;
        // A projection that jumps (another sheet of a thin part) or lands on
        // a triangle facing away is no step along the surface.
        if (hit.triangle < 0 || hit.distance > step[k] ||
            dot(ctx.surface.triangle_normal(hit.triangle), nrm) < 0.2)
          continue;
        set_position(mesh, u, hit.point);
        const double p = problem.star_penalty(k, scratch);
        if (p < best) {
          best = p;
          best_point = hit.point;
          best_values = scratch;
        }
      }
      if (best < now) {
        set_position(mesh, u, best_point);
        problem.commit_star(k, best_values);
      } else {
        set_position(mesh, u, here);
        step[k] *= 0.5;
      }
    }
    const int32_t bad = verdict();
    if (bad >= 0 && bad < best_bad) {
      best_bad = bad;
      best_positions = problem.positions();
      best_sweep = sweep;
    }
    if (!any) break;
    // No progress worth the cost: a quarter of the way through and barely
    // down, or half of the way and not even halved.
    if (best_positions.empty() && ((sweep == kMaxSweeps / 4 && problem.total() > 0.9 * start_total) ||
                                   (sweep == kMaxSweeps / 2 && problem.total() > 0.5 * start_total)))
      break;
  }
  if (best_positions.empty()) {
    problem.restore();
    return false;
  }
  problem.set_positions(best_positions);
  return true;
}

bool joint_vertex(OperatorContext& ctx, int32_t v, int depth, RandomStream& rng) {
  JointProblem problem(ctx, movable_around(ctx.mesh, v, depth));
  if (problem.bad_before() == 0) return false;
  return search(ctx, problem, problem.bad_before(), [&] { return problem.verdict(); }, rng);
}

}  // namespace

bool joint_search(OperatorContext& ctx, std::vector<int32_t> movable, const std::vector<int32_t>& soft,
                  int32_t bad_before, const std::function<int32_t()>& verdict, RandomStream& rng) {
  JointProblem problem(ctx, std::move(movable), soft);
  return search(ctx, problem, bad_before, verdict, rng);
}

bool joint_relocation(OperatorContext& ctx, int32_t t, int depth, RandomStream& rng) {
  CornerMesh& mesh = ctx.mesh;
  if (!mesh.face_alive(t)) return false;
  for (const int32_t v : vertices_worst_first(mesh, t)) {
    if (mesh.is_boundary_or_pinned(v)) continue;
    if (joint_vertex(ctx, v, depth, rng)) return true;
  }
  return false;
}

}  // namespace ninety
