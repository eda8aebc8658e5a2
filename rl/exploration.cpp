// Exploration policies (see exploration.h).
#include "rl/exploration.h"

#include <cmath>

namespace ninety::rl {

namespace {
bool is_allowed(const Matrix& allowed, Eigen::Index row, Eigen::Index col) {
  return allowed.size() == 0 || allowed(row, col) > 0.5;
}
}  // namespace

int argmax_column(const Matrix& values, Eigen::Index col, const Matrix& allowed) {
  Eigen::Index best = -1;
  for (Eigen::Index r = 0; r < values.rows(); ++r)
    if (is_allowed(allowed, r, col) && (best < 0 || values(r, col) > values(best, col))) best = r;
  return static_cast<int>(best < 0 ? 0 : best);
}

Vector softmax_column(const Matrix& values, Eigen::Index col, double temperature, const Matrix& allowed) {
  // Shift by the largest allowed value so exp never overflows at low temperatures.
  const double top = values(argmax_column(values, col, allowed), col);
  Vector p(values.rows());
  for (Eigen::Index r = 0; r < values.rows(); ++r)
    p[r] = is_allowed(allowed, r, col) ? std::exp((values(r, col) - top) / temperature) : 0.0;
  return p / p.sum();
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

int explore(Exploration kind, const ExplorationOptions& options, const Matrix& values, const Matrix& allowed,
            Eigen::Index col, double fraction, RandomStream& rng, bool& greedy) {
  const int best = argmax_column(values, col, allowed);
  int action = best;
  if (kind == Exploration::Softmax) {
    const double t = options.temperature * std::pow(options.temperature_end / options.temperature, fraction);
    action = sample(softmax_column(values, col, t, allowed), rng);
  } else {
    const double eps = kind == Exploration::EpsilonConstant
                           ? options.epsilon
                           : options.epsilon + (options.epsilon_end - options.epsilon) * fraction;
    if (rng.uniform() < eps) {
      Vector uniform = Vector::Ones(values.rows());
      for (Eigen::Index r = 0; r < values.rows(); ++r)
        if (allowed.size() != 0 && allowed(r, col) < 0.5) uniform[r] = 0.0;
      action = sample(uniform / uniform.sum(), rng);
    }
  }
  greedy = values(action, col) >= values(best, col);
  return action;
}

}  // namespace ninety::rl
