// Mlp: a small fully connected network (tanh hidden layers, linear output)
// over Eigen, evaluated for a whole batch of states at once: inputs are the
// columns of a matrix, so one forward pass serves every environment of a
// vectorized batch. Parameters live in one flat vector so eligibility traces
// and optimizer steps are plain vector arithmetic.
#pragma once
#include <cstdint>
#include <vector>

#include <Eigen/Dense>

namespace ninety::rl {

using Matrix = Eigen::MatrixXd;
using Vector = Eigen::VectorXd;

class Mlp {
 public:
  Mlp() = default;
  // sizes = {inputs, hidden..., outputs}; weights drawn uniformly in
  // +-sqrt(6 / (fan_in + fan_out)) (Glorot) from a seeded stream, biases 0.
  Mlp(const std::vector<int>& sizes, uint64_t seed);

  // What backward() needs from the forward pass: each layer's activations.
  struct Cache {
    std::vector<Matrix> activations;  // [0] = input, [L] = output
  };

  // Outputs (outputs x batch) for inputs (inputs x batch).
  Matrix forward(const Matrix& inputs) const;
  Matrix forward(const Matrix& inputs, Cache& cache) const;
  // Gradient of sum over the batch of <output_gradient, output> with respect
  // to every parameter, in the layout of parameters().
  Vector backward(const Cache& cache, const Matrix& output_gradient) const;

  const std::vector<int>& sizes() const { return sizes_; }
  int inputs() const { return sizes_.front(); }
  int outputs() const { return sizes_.back(); }
  Eigen::Index parameter_count() const { return parameters_.size(); }
  // Layer l's weights (sizes[l+1] x sizes[l]) then its biases, layer by layer.
  Vector& parameters() { return parameters_; }
  const Vector& parameters() const { return parameters_; }

 private:
  Eigen::Map<const Matrix> weights(int layer) const;
  Eigen::Map<const Vector> biases(int layer) const;
  Eigen::Index offset(int layer) const { return offsets_[static_cast<std::size_t>(layer)]; }

  std::vector<int> sizes_;
  std::vector<Eigen::Index> offsets_;  // start of each layer's weights in parameters_
  Vector parameters_;
};

}  // namespace ninety::rl
