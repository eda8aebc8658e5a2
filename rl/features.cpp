// State features (see features.h). The seed report's state is the obtuse
// count and, per operator, the ratio of failed to successful attempts; the
// rest (how the last pass of each operator went, which operator ran last,
// the engine's effort level, how long the episode has run, how far the
// vertex count has moved within the engine's vertex budget) is what a
// schedule needs to notice that the mesh is stuck and which tool still bites.
#include "rl/features.h"

#include <algorithm>
#include <cmath>

namespace ninety::rl {

std::vector<std::string> StateFeatures::names() {
  std::vector<std::string> n = {"obtuse_fraction", "log_obtuse", "pass", "effort", "vertex_balance"};
  for (const char* what : {"failed_ratio_", "last_success_", "last_op_"})
    for (int k = 0; k < kOperatorCount; ++k) n.push_back(what + std::string(operator_name(static_cast<Operator>(k))));
  n.push_back("last_pass_improved");
  return n;
}

void StateFeatures::reset() {
  has_previous_ = false;
  last_op_ = -1;
  last_obtuse_ = 0;
  previous_ = {};
  // Before an operator was tried its recent success is unknown: assume even odds.
  last_success_rate_.fill(0.5);
  blocked_at_vertices_.fill(-1);
}

Vector StateFeatures::allowed() const {
  Vector a = Vector::Ones(kOperatorCount);
  for (int k = 0; k < kOperatorCount; ++k)
    if (blocked_at_vertices_[static_cast<std::size_t>(k)] >= 0) a[k] = 0.0;
  if (a.sum() == 0.0) a.setOnes();  // never leave nothing to choose
  return a;
}

void StateFeatures::chose(Operator op) { last_op_ = static_cast<int>(op); }

Vector StateFeatures::observe(const ScheduleState& state) {
  if (!has_previous_) {
    reset();
    previous_ = state.counters;
    last_obtuse_ = state.obtuse;
    initial_vertices_ = std::max<int64_t>(1, state.vertices);
    has_previous_ = true;
  }
  bool improved = false;
  if (last_op_ >= 0) {
    const auto k = static_cast<std::size_t>(last_op_);
    const int64_t attempts = state.counters[k].attempts - previous_[k].attempts;
    const int64_t successes = state.counters[k].successes - previous_[k].successes;
    if (attempts > 0) last_success_rate_[k] = static_cast<double>(successes) / static_cast<double>(attempts);
    if (attempts == 0) blocked_at_vertices_[k] = state.vertices;
    improved = state.obtuse < last_obtuse_;
  }
  for (auto& at : blocked_at_vertices_)
    if (at >= 0 && at != state.vertices) at = -1;  // the vertex count moved: try again
  previous_ = state.counters;
  last_obtuse_ = state.obtuse;

  Vector f = Vector::Zero(kSize);
  const double initial = static_cast<double>(std::max<int64_t>(1, state.obtuse_initial));
  const double obtuse = static_cast<double>(state.obtuse);
  f[0] = obtuse / initial;
  f[1] = std::log1p(obtuse) / std::log1p(initial);
  f[2] = std::min(state.operator_pass, 100) / 100.0;
  f[3] = std::min(state.effort, 5) / 5.0;
  // The engine stops ejecting 4% below and injecting 4% above the input's
  // vertex count (RemeshOptions::vertex_budget): 0 = at the floor, 1 = at the ceiling.
  const double balance = static_cast<double>(state.vertices) / static_cast<double>(initial_vertices_) - 1.0;
  f[4] = std::clamp(0.5 + balance / 0.08, 0.0, 1.0);
  for (int k = 0; k < kOperatorCount; ++k) {
    const auto& c = state.counters[static_cast<std::size_t>(k)];
    // failed / successful is unbounded (and undefined before a success);
    // failed / (attempts + 1) orders states the same way and stays in [0, 1).
    f[5 + k] = static_cast<double>(c.attempts - c.successes) / static_cast<double>(c.attempts + 1);
    f[5 + kOperatorCount + k] = last_success_rate_[static_cast<std::size_t>(k)];
    f[5 + 2 * kOperatorCount + k] = last_op_ == k ? 1.0 : 0.0;
  }
  f[kSize - 1] = improved ? 1.0 : 0.0;
  return f;
}

}  // namespace ninety::rl
