// The batched MLP (see mlp.h).
#include "rl/mlp.h"

#include <cmath>
#include <stdexcept>

#include "mesh/random_stream.h"

namespace ninety::rl {

Mlp::Mlp(const std::vector<int>& sizes, uint64_t seed) : sizes_(sizes) {
  if (sizes.size() < 2) throw std::invalid_argument("Mlp needs at least an input and an output size");
  Eigen::Index total = 0;
  for (std::size_t l = 0; l + 1 < sizes.size(); ++l) {
    if (sizes[l] <= 0 || sizes[l + 1] <= 0) throw std::invalid_argument("Mlp layer sizes must be positive");
    offsets_.push_back(total);
    total += static_cast<Eigen::Index>(sizes[l]) * sizes[l + 1] + sizes[l + 1];
  }
  parameters_ = Vector::Zero(total);
  RandomStream rng(seed, 0x3a1f);
  for (std::size_t l = 0; l + 1 < sizes.size(); ++l) {
    const double limit = std::sqrt(6.0 / (sizes[l] + sizes[l + 1]));
    const Eigen::Index n = static_cast<Eigen::Index>(sizes[l]) * sizes[l + 1];
    for (Eigen::Index i = 0; i < n; ++i) parameters_[offsets_[l] + i] = limit * (2.0 * rng.uniform() - 1.0);
  }
}

Eigen::Map<const Matrix> Mlp::weights(int layer) const {
  const auto l = static_cast<std::size_t>(layer);
  return Eigen::Map<const Matrix>(parameters_.data() + offsets_[l], sizes_[l + 1], sizes_[l]);
}

Eigen::Map<const Vector> Mlp::biases(int layer) const {
  const auto l = static_cast<std::size_t>(layer);
  return Eigen::Map<const Vector>(parameters_.data() + offsets_[l] + static_cast<Eigen::Index>(sizes_[l]) * sizes_[l + 1],
                                  sizes_[l + 1]);
}

Matrix Mlp::forward(const Matrix& inputs) const {
  Cache cache;
  return forward(inputs, cache);
}

Matrix Mlp::forward(const Matrix& inputs, Cache& cache) const {
  if (inputs.rows() != sizes_.front()) throw std::invalid_argument("Mlp::forward: wrong input size");
  const int layers = static_cast<int>(sizes_.size()) - 1;
  cache.activations.assign(1, inputs);
  for (int l = 0; l < layers; ++l) {
    Matrix z = weights(l) * cache.activations.back();
    z.colwise() += biases(l);
    // tanh in hidden layers keeps activations bounded whatever the state scale.
    if (l + 1 < layers) z = z.array().tanh().matrix();
    cache.activations.push_back(std::move(z));
  }
  return cache.activations.back();
}

Vector Mlp::backward(const Cache& cache, const Matrix& output_gradient) const {
  const int layers = static_cast<int>(sizes_.size()) - 1;
  Vector gradient = Vector::Zero(parameters_.size());
  Matrix delta = output_gradient;  // d/d(pre-activation) of layer l
  for (int l = layers - 1; l >= 0; --l) {
    const auto ul = static_cast<std::size_t>(l);
    const Matrix& below = cache.activations[ul];
    Eigen::Map<Matrix>(gradient.data() + offsets_[ul], sizes_[ul + 1], sizes_[ul]) = delta * below.transpose();
    Eigen::Map<Vector>(gradient.data() + offsets_[ul] + static_cast<Eigen::Index>(sizes_[ul]) * sizes_[ul + 1],
                       sizes_[ul + 1]) = delta.rowwise().sum();
    if (l > 0) {
      Matrix up = weights(l).transpose() * delta;
      // Through tanh: d tanh(z)/dz = 1 - tanh(z)^2, and `below` holds tanh(z).
      delta = (up.array() * (1.0 - below.array().square())).matrix();
    }
  }
  return gradient;
}

}  // namespace ninety::rl
