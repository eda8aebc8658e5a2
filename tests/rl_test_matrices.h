// Test inputs for the rl nets: matrices of uniform values in [-1, 1) from a
// seeded stream, so a test's inputs are the same on every run.
#pragma once
#include <cstdint>

#include "mesh/random_stream.h"
#include "rl/mlp.h"

namespace ninety::test {

inline rl::Matrix random_matrix(Eigen::Index rows, Eigen::Index cols, uint64_t seed, uint64_t stream) {
  RandomStream rng(seed, stream);
  rl::Matrix m(rows, cols);
  for (Eigen::Index i = 0; i < m.size(); ++i) m.data()[i] = 2.0 * rng.uniform() - 1.0;
  return m;
}

}  // namespace ninety::test
