// rl: average_nets — the combined net outputs the mean of its members'
// outputs (with hidden widths that differ, and a two-hidden-layer depth so
// the block-diagonal middle layer is exercised), and mismatched nets are
// refused.
#include <catch2/catch.hpp>

#include <stdexcept>

#include "rl_test_matrices.h"
#include "rl/mlp_average.h"

using ninety::RandomStream;
using ninety::rl::average_nets;
using ninety::rl::Matrix;
using ninety::rl::Mlp;

namespace {
Matrix random_inputs(Eigen::Index rows, Eigen::Index cols, uint64_t seed) {
  return ninety::test::random_matrix(rows, cols, seed, 23);
}

// A net with nonzero biases everywhere (fresh nets have zero biases, which
// would hide a misplaced bias block).
Mlp net_with_biases(const std::vector<int>& sizes, uint64_t seed) {
  Mlp net(sizes, seed);
  RandomStream rng(seed, 29);
  for (Eigen::Index i = 0; i < net.parameter_count(); ++i) net.parameters()[i] += 0.3 * (2.0 * rng.uniform() - 1.0);
  return net;
}
}  // namespace

TEST_CASE("rl: the average of nets outputs the mean of their outputs") {
  const std::vector<Mlp> nets = {net_with_biases({6, 8, 7, 5}, 1), net_with_biases({6, 4, 9, 5}, 2),
                                 net_with_biases({6, 8, 7, 5}, 3)};
  const Mlp avg = average_nets(nets);
  CHECK(avg.sizes() == std::vector<int>({6, 20, 23, 5}));
  const Matrix x = random_inputs(6, 11, 4);
  Matrix mean = Matrix::Zero(5, 11);
  for (const Mlp& n : nets) mean += n.forward(x) / 3.0;
  const Matrix got = avg.forward(x);
  for (Eigen::Index i = 0; i < got.size(); ++i) CHECK(got.data()[i] == Approx(mean.data()[i]).margin(1e-12));
}

TEST_CASE("rl: the average of one net, and of a net with no hidden layer, is that net") {
  const Mlp one = net_with_biases({5, 6, 3}, 7);
  const Matrix x = random_inputs(5, 4, 8);
  const Matrix a = average_nets({one}).forward(x), b = one.forward(x);
  for (Eigen::Index i = 0; i < a.size(); ++i) CHECK(a.data()[i] == Approx(b.data()[i]).margin(1e-14));
  const std::vector<Mlp> linear = {net_with_biases({5, 3}, 9), net_with_biases({5, 3}, 10)};
  const Matrix l = average_nets(linear).forward(x);
  const Matrix lm = (linear[0].forward(x) + linear[1].forward(x)) / 2.0;
  for (Eigen::Index i = 0; i < l.size(); ++i) CHECK(l.data()[i] == Approx(lm.data()[i]).margin(1e-12));
}

TEST_CASE("rl: average_nets refuses nets of different inputs, outputs or depth, and no nets") {
  CHECK_THROWS_AS(average_nets({}), std::invalid_argument);
  CHECK_THROWS_AS(average_nets({Mlp({5, 6, 3}, 1), Mlp({4, 6, 3}, 2)}), std::invalid_argument);
  CHECK_THROWS_AS(average_nets({Mlp({5, 6, 3}, 1), Mlp({5, 6, 4}, 2)}), std::invalid_argument);
  CHECK_THROWS_AS(average_nets({Mlp({5, 6, 3}, 1), Mlp({5, 6, 6, 3}, 2)}), std::invalid_argument);
}
