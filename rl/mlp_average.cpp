// The ensemble of several nets as one net (see mlp_average.h).
#include "rl/mlp_average.h"

#include <stdexcept>

namespace ninety::rl {

namespace {

// Layer l's weights and biases of `net`, copied out of the flat parameters
// (layout of Mlp::parameters(): per layer, the weights column-major, then the biases).
Matrix layer_weights(const Mlp& net, std::size_t l, Eigen::Index offset) {
  const int rows = net.sizes()[l + 1], cols = net.sizes()[l];
  return Eigen::Map<const Matrix>(net.parameters().data() + offset, rows, cols);
}

Vector layer_biases(const Mlp& net, std::size_t l, Eigen::Index offset) {
  const int rows = net.sizes()[l + 1], cols = net.sizes()[l];
  return Eigen::Map<const Vector>(net.parameters().data() + offset + static_cast<Eigen::Index>(rows) * cols, rows);
}

}  // namespace

Mlp average_nets(const std::vector<Mlp>& nets) {
  if (nets.empty()) throw std::invalid_argument("average_nets: no nets");
  const std::size_t depth = nets.front().sizes().size();
  for (const Mlp& n : nets)
    if (n.sizes().size() != depth || n.inputs() != nets.front().inputs() || n.outputs() != nets.front().outputs())
      throw std::invalid_argument("average_nets: the nets differ in inputs, outputs or depth");

  // Widths of the combined net: inputs, the members' hidden widths summed, outputs.
  std::vector<int> sizes(depth, 0);
  sizes.front() = nets.front().inputs();
  sizes.back() = nets.front().outputs();
  for (std::size_t l = 1; l + 1 < depth; ++l)
    for (const Mlp& n : nets) sizes[l] += n.sizes()[l];
  Mlp out(sizes, 0);
  out.parameters().setZero();

  const double share = 1.0 / static_cast<double>(nets.size());
  std::vector<Eigen::Index> member_offset(nets.size(), 0);  // of the current layer in each member
  Eigen::Index out_offset = 0;
  for (std::size_t l = 0; l + 1 < depth; ++l) {
    Eigen::Map<Matrix> w(out.parameters().data() + out_offset, sizes[l + 1], sizes[l]);
    Eigen::Map<Vector> b(out.parameters().data() + out_offset + static_cast<Eigen::Index>(sizes[l + 1]) * sizes[l],
                         sizes[l + 1]);
    const bool first = l == 0, last = l + 2 == depth;
    Eigen::Index row = 0, col = 0;  // where member k's block starts
    for (std::size_t k = 0; k < nets.size(); ++k) {
      const Mlp& n = nets[k];
      const Matrix wk = layer_weights(n, l, member_offset[k]);
      const Vector bk = layer_biases(n, l, member_offset[k]);
      // The first layer sees the whole input (column 0), later ones member
      // k's units of the layer below; the output layer writes every output
      // (row 0) with the member's share, hidden layers member k's own rows.
      const Eigen::Index c = first ? 0 : col;
      if (last) {
        w.block(0, c, wk.rows(), wk.cols()) += share * wk;  // sums when there is no hidden layer
        b += share * bk;
      } else {
        w.block(row, c, wk.rows(), wk.cols()) = wk;
        b.segment(row, bk.size()) = bk;
      }
      row += wk.rows();
      col += wk.cols();
      member_offset[k] += wk.size() + bk.size();
    }
    out_offset += static_cast<Eigen::Index>(sizes[l + 1]) * sizes[l] + sizes[l + 1];
  }
  return out;
}

}  // namespace ninety::rl
