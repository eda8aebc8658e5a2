// average_nets: one Mlp whose output is exactly the mean of the outputs of
// several nets of the same shape (an ensemble as a single net, so it can be
// saved as an ordinary policy file and used wherever one is). The members'
// hidden layers sit side by side: the first layer stacks their weights (all
// see the same input), every later hidden layer is block diagonal (member k
// only sees member k's units), and the output layer concatenates their
// output weights, each divided by the number of members, and averages the
// biases. tanh acts unit by unit, so member k's units compute exactly what
// they computed in member k.
//
// Why: the per-patch scheduler's solved count moves with the training seed
// as much as between schedules (docs/rl.md); averaging the value estimates
// of several seeds is the standard way to take that variance out of the
// argmax without choosing a seed.
#pragma once
#include <vector>

#include "rl/mlp.h"

namespace ninety::rl {

// Throws std::invalid_argument when `nets` is empty or the nets differ in
// input size, output size or depth (hidden widths may differ).
Mlp average_nets(const std::vector<Mlp>& nets);

}  // namespace ninety::rl
