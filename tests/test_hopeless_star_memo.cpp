// Unit tests of HopelessStarMemo: a star is known once remembered, and only
// with exactly the same vertex, positions and fold bound.
#include <catch2/catch.hpp>
#include <cmath>

#include "kernels/hopeless_star_memo.h"
#include "mesh/degrees.h"

using namespace ninety;

TEST_CASE("hopeless star memo: remembers exact geometry only", "[memo]") {
  std::vector<Vec3> star{{0.1, 0.2, 0.3}, {1, 0, 0}, {0, 1, 0}, {-1, 0, 0}, {0, -1, 0}};
  const int32_t v = 123456;
  const double fold40 = std::cos(40.0 * kRadiansPerDegree), fold65 = std::cos(65.0 * kRadiansPerDegree);  // cos_fold
  CHECK_FALSE(HopelessStarMemo::known(v, star, fold40));
  HopelessStarMemo::remember(v, star, fold40);
  CHECK(HopelessStarMemo::known(v, star, fold40));
  CHECK_FALSE(HopelessStarMemo::known(v + 1, star, fold40));  // another vertex
  std::vector<Vec3> moved = star;
  moved[2].y = std::nextafter(moved[2].y, 2.0);  // one ring vertex, one ulp
  CHECK_FALSE(HopelessStarMemo::known(v, moved, fold40));
  std::vector<Vec3> rotated(star.begin(), star.end());
  std::swap(rotated[1], rotated[2]);  // the same points, another ring order
  CHECK_FALSE(HopelessStarMemo::known(v, rotated, fold40));
  std::vector<Vec3> shorter(star.begin(), star.end() - 1);
  CHECK_FALSE(HopelessStarMemo::known(v, shorter, fold40));
  // Hopeless under one fold bound says nothing under a wider one.
  CHECK_FALSE(HopelessStarMemo::known(v, star, fold65));
}
