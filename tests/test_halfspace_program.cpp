// The small linear program behind the ring-only hopeless verdict: whether
// half-spaces meet inside a cube, against hand-made cases and a brute-force
// vertex enumeration on random ones.
#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>
#include <limits>

#include "kernels/halfspace_program.h"
#include "mesh/random_stream.h"

using namespace ninety;

namespace {

Vec3 random_unit(RandomStream& rng) {
  for (;;) {
    const Vec3 v{2 * rng.uniform() - 1, 2 * rng.uniform() - 1, 2 * rng.uniform() - 1};
    const double n = norm(v);
    if (n > 0.1 && n < 1) return (1.0 / n) * v;
  }
}

// The largest, over the vertices of the arrangement (three planes of the
// cube's faces and the cuts meeting in a point), of the smallest unit
// slack there: 0 (up to rounding) when the set is not empty, as a bounded
// convex polyhedron that is not empty has a vertex, negative when it is.
double best_vertex_slack(Vec3 centre, double half, const std::vector<HalfSpace>& cuts) {
  std::vector<HalfSpace> all;
  const Vec3 axes[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  for (const Vec3& a : axes) {
    all.push_back({centre - half * a, a});
    all.push_back({centre + half * a, -1.0 * a});
  }
  for (const HalfSpace& h : cuts) all.push_back({h.origin, normalized(h.dir)});
  double best = -std::numeric_limits<double>::infinity();
  const std::size_t n = all.size();
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j)
      for (std::size_t k = j + 1; k < n; ++k) {
        const Vec3 a = all[i].dir, b = all[j].dir, c = all[k].dir;
        const double det = dot(a, cross(b, c));
        if (std::abs(det) < 1e-9) continue;
        // The point with dot(p, a) = dot(o_i, a), and so on (Cramer).
        const double da = dot(all[i].origin, a), db = dot(all[j].origin, b), dc = dot(all[k].origin, c);
        const Vec3 p = (1.0 / det) * (da * cross(b, c) + db * cross(c, a) + dc * cross(a, b));
        double slack = std::numeric_limits<double>::infinity();
        for (const HalfSpace& h : all) slack = std::min(slack, dot(p - h.origin, h.dir));
        best = std::max(best, slack);
      }
  return best;
}

}  // namespace

TEST_CASE("halfspace program: hand-made cases", "[predicates]") {
  const Vec3 o{0.5, -0.25, 2};
  CHECK(cube_meets_halfspaces(o, 1, {}));
  // A half-space beyond the cube's face, and one just inside it.
  CHECK_FALSE(cube_meets_halfspaces(o, 1, {{o + Vec3{1.01, 0, 0}, {1, 0, 0}}}));
  CHECK(cube_meets_halfspaces(o, 1, {{o + Vec3{0.99, 0, 0}, {1, 0, 0}}}));
  // Two opposite half-spaces with a gap between them, then overlapping.
  CHECK_FALSE(cube_meets_halfspaces(o, 1, {{o + Vec3{0, 0.2, 0}, {0, 1, 0}}, {o + Vec3{0, 0.1, 0}, {0, -1, 0}}}));
  CHECK(cube_meets_halfspaces(o, 1, {{o + Vec3{0, 0.1, 0}, {0, 1, 0}}, {o + Vec3{0, 0.2, 0}, {0, -1, 0}}}));
  // A corner far from the centre, cut out by three oblique planes: met
  // there only, and not once a fourth plane closes it.
  const Vec3 corner = o + Vec3{0.9, 0.9, 0.9};
  std::vector<HalfSpace> near_corner{{corner, {1, 0.1, 0}}, {corner, {0, 1, 0.1}}, {corner, {0.1, 0, 1}}};
  CHECK(cube_meets_halfspaces(o, 1, near_corner));
  near_corner.push_back({corner + Vec3{0.2, 0.2, 0.2}, {-1, -1, -1}});
  CHECK(cube_meets_halfspaces(o, 1, near_corner));
  near_corner.push_back({o + Vec3{0.95, 0.95, 0.95}, {1, 1, 1}});
  CHECK(cube_meets_halfspaces(o, 1, near_corner));
  near_corner.back() = {o + Vec3{1.01, 1.01, 1.01}, {1, 1, 1}};
  CHECK_FALSE(cube_meets_halfspaces(o, 1, near_corner));
  // A zero normal cuts nothing.
  CHECK(cube_meets_halfspaces(o, 1, {{o + Vec3{5, 5, 5}, {0, 0, 0}}}));
}

TEST_CASE("halfspace program: agrees with vertex enumeration on random sets", "[predicates][property]") {
  RandomStream rng(11, 3);
  int met = 0, not_met = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    const Vec3 centre{10 * rng.uniform(), -5 * rng.uniform(), 3};
    const double half = 0.5 + 2 * rng.uniform();
    const int n = 2 + trial % 11;
    std::vector<HalfSpace> cuts;
    // Half of the sets share a point by construction, so both answers occur often.
    const bool share = trial % 2 == 0;
    const Vec3 q = centre + half * Vec3{2 * rng.uniform() - 1, 2 * rng.uniform() - 1, 2 * rng.uniform() - 1};
    for (int i = 0; i < n; ++i) {
      const Vec3 dir = (0.5 + rng.uniform()) * random_unit(rng);
      Vec3 origin = centre + half * Vec3{2 * rng.uniform() - 1, 2 * rng.uniform() - 1, 2 * rng.uniform() - 1};
      if (share && dot(q - origin, dir) < 0) origin = origin + (1.01 * dot(q - origin, dir) / norm2(dir)) * dir;
      cuts.push_back({origin, dir});
    }
    // Met with room to spare: the set moved in by 1e-6 is still met.
    constexpr double kRoom = 1e-6;
    std::vector<HalfSpace> moved_in;
    for (const HalfSpace& h : cuts) moved_in.push_back({h.origin + kRoom * normalized(h.dir), h.dir});
    const bool clearly_met = best_vertex_slack(centre, half - kRoom, moved_in) >= -1e-12;
    const bool clearly_not = best_vertex_slack(centre, half, cuts) < -kRoom;
    if (clearly_met == clearly_not) continue;  // too close to call by enumeration
    CHECK(cube_meets_halfspaces(centre, half, cuts) == clearly_met);
    ++(clearly_met ? met : not_met);
  }
  CHECK(met > 500);
  CHECK(not_met > 500);
}
