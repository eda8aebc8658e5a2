// Exploration policies (see exploration.h).
#include "rl/exploration.h"

#include <cmath>

namespace ninety::rl {

int argmax_column(const Matrix& values, Eigen::Index col) {
  Eigen::Index best = 0;
  for (Eigen::Index r = 1; r < values.rows(); ++r)
    if (values(r, col) > values(best, col)) best = r;
  return static_cast<int>(best);
}

Vector softmax_column(const Matrix& values, Eigen::Index col, double temperature) {
  // Shift by the maximum so exp never overflows at low temperatures.
  Vector z = values.col(col) / temperature;
  z = (z.array() - z.maxCoeff()).exp().matrix();
  return z / z.sum();
}

int sample(const Vector& probabilities, RandomStream& rng) {
  const double u = rng.uniform();
  double acc = 0;
  for (Eigen::Index i = 0; i < probabilities.size(); ++i) {
    acc += probabilities[i];
    if (u < acc) return static_cast<int>(i);
  }
  return static_cast<int>(probabilities.size() - 1);
}

int explore(Exploration kind, const ExplorationOptions& options, const Matrix& values, Eigen::Index col,
            double fraction, RandomStream& rng, bool& greedy) {
  const int best = argmax_column(values, col);
  int action = best;
  if (kind == Exploration::Softmax) {
    const double t = options.temperature * std::pow(options.temperature_end / options.temperature, fraction);
    action = sample(softmax_column(values, col, t), rng);
  } else {
    const double eps = kind == Exploration::EpsilonConstant
                           ? options.epsilon
                           : options.epsilon + (options.epsilon_end - options.epsilon) * fraction;
    if (rng.uniform() < eps) action = static_cast<int>(rng.next() % static_cast<uint64_t>(values.rows()));
  }
  greedy = values(action, col) >= values(best, col);
  return action;
}

}  // namespace ninety::rl
