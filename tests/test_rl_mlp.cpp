// rl: the batched MLP — batch evaluation agrees with one state at a time,
// and backward() matches central finite differences of the forward pass.
#include <catch2/catch.hpp>

#include "rl_test_matrices.h"
#include "rl/mlp.h"

using ninety::rl::Matrix;
using ninety::rl::Mlp;
using ninety::rl::Vector;

namespace {
Matrix random_matrix(Eigen::Index rows, Eigen::Index cols, uint64_t seed) {
  return ninety::test::random_matrix(rows, cols, seed, 17);
}
}  // namespace

TEST_CASE("rl: a batched forward pass equals one column at a time") {
  Mlp net({6, 8, 7, 5}, 3);
  const Matrix x = random_matrix(6, 9, 4);
  const Matrix batch = net.forward(x);
  REQUIRE(batch.rows() == 5);
  REQUIRE(batch.cols() == 9);
  for (Eigen::Index c = 0; c < x.cols(); ++c) {
    const Matrix single = net.forward(Matrix(x.col(c)));
    for (Eigen::Index r = 0; r < 5; ++r) CHECK(single(r, 0) == Approx(batch(r, c)).margin(1e-14));
  }
}

TEST_CASE("rl: MLP backward matches a numerical gradient over a batch") {
  Mlp net({4, 6, 5, 3}, 11);
  const Matrix x = random_matrix(4, 5, 12);
  const Matrix weights = random_matrix(3, 5, 13);  // L = sum(weights .* output)
  Mlp::Cache cache;
  net.forward(x, cache);
  const Vector analytic = net.backward(cache, weights);
  REQUIRE(analytic.size() == net.parameter_count());
  const double h = 1e-6;
  double worst = 0;
  for (Eigen::Index p = 0; p < net.parameter_count(); ++p) {
    const double keep = net.parameters()[p];
    net.parameters()[p] = keep + h;
    const double up = (net.forward(x).array() * weights.array()).sum();
    net.parameters()[p] = keep - h;
    const double down = (net.forward(x).array() * weights.array()).sum();
    net.parameters()[p] = keep;
    const double numeric = (up - down) / (2 * h);
    worst = std::max(worst, std::abs(numeric - analytic[p]) / std::max(1.0, std::abs(numeric)));
  }
  CHECK(worst < 1e-6);
}

TEST_CASE("rl: the same seed gives the same initial network") {
  Mlp a({5, 4, 2}, 9), b({5, 4, 2}, 9), c({5, 4, 2}, 10);
  CHECK(a.parameters() == b.parameters());
  CHECK(a.parameters() != c.parameters());
}
