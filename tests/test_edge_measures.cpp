// Edge measures (quality/edge_measures.h): the Delaunay test and the turn
// between neighbouring triangles, and check_contract's use of them.
#include <catch2/catch.hpp>

#include "mesh/corner_mesh.h"
#include "quality/contract_check.h"
#include "quality/edge_measures.h"
#include "test_support.h"

using namespace ninety;

TEST_CASE("edge measures: the long diagonal of a rhombus is not Delaunay, the short one is") {
  const EdgeMeasures bad = measure_interior_edges(CornerMesh::from_flat(test::rhombus(true)));
  CHECK(bad.interior_edges == 1);
  CHECK(bad.non_delaunay_edges == 1);
  CHECK(bad.max_opposite_angle_sum == Approx(4 * 59.03624346792648).epsilon(1e-9));
  CHECK(bad.max_turn == Approx(0.0).margin(1e-9));
  const EdgeMeasures good = measure_interior_edges(CornerMesh::from_flat(test::rhombus(false)));
  CHECK(good.non_delaunay_edges == 0);
  CHECK(good.max_opposite_angle_sum == Approx(2 * 2 * 30.96375653207352).epsilon(1e-9));
}

TEST_CASE("edge measures: a cube's edges turn by 90 degrees, its face diagonals by 0") {
  const EdgeMeasures cube = measure_interior_edges(CornerMesh::from_flat(test::unit_cube()));
  CHECK(cube.interior_edges == 18);
  CHECK(cube.max_turn == Approx(90.0).epsilon(1e-12));
  CHECK(cube.non_delaunay_edges == 0);  // right angles sum to exactly 180
}

TEST_CASE("check: --delaunay makes a non-Delaunay edge a violation; the turns are reported") {
  ContractBounds bounds;
  bounds.max_angle = 179;
  const FlatMesh input = test::rhombus(true);
  ContractCheck c = check_contract(input, input, bounds);
  CHECK(c.ok);
  CHECK(c.non_delaunay_edges == 1);
  bounds.delaunay = true;
  c = check_contract(input, input, bounds);
  CHECK_FALSE(c.ok);
  const ContractCheck cube = check_contract(test::unit_cube(), test::unit_cube());
  CHECK(cube.max_turn_in == Approx(90.0).epsilon(1e-12));
  CHECK(cube.max_turn_out == Approx(90.0).epsilon(1e-12));
}
