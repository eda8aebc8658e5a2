// Exploration policies over a batch of action values or preferences:
// softmax (Boltzmann) with a temperature and epsilon-greedy, plus the
// schedules that decay their temperature / epsilon over a training run.
// Sampling uses a counter-based RandomStream, so a run is reproducible.
#pragma once
#include <cstdint>
#include <string>

#include "mesh/random_stream.h"
#include "rl/mlp.h"

namespace ninety::rl {

// Masks: `allowed` has the shape of the values, 1 where an action may be
// taken, 0 where it cannot act (see StateFeatures::allowed); an empty
// matrix allows everything. At least one action per column must be allowed.

// Index of the largest allowed entry of column `col` (first one on ties).
int argmax_column(const Matrix& values, Eigen::Index col, const Matrix& allowed = Matrix());
// Softmax of one column at temperature `temperature` (> 0), 0 where not allowed.
Vector softmax_column(const Matrix& values, Eigen::Index col, double temperature, const Matrix& allowed = Matrix());
// Draws an index from a probability vector.
int sample(const Vector& probabilities, RandomStream& rng);

enum class Exploration { Softmax, EpsilonConstant, EpsilonDecaying };

struct ExplorationOptions {
  double epsilon = 0.5;             // the report's epsilon (constant, or the start of the decay)
  double epsilon_end = 0.02;        // decaying epsilon falls linearly to this at the end of the run
  double temperature = 1.0;         // softmax temperature at the start (values are in scaled reward units)
  double temperature_end = 0.02;    // ... decayed geometrically to this at the end of the run
};

// The action for column `col`, at progress `fraction` (0 at the start of
// training, 1 at the end); `greedy` tells whether it was the argmax.
int explore(Exploration kind, const ExplorationOptions& options, const Matrix& values, const Matrix& allowed,
            Eigen::Index col, double fraction, RandomStream& rng, bool& greedy);

}  // namespace ninety::rl
