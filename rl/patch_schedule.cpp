// The per-patch scheduler (see patch_schedule.h).
#include "rl/patch_schedule.h"

#include <algorithm>

#include "mesh/random_stream.h"
#include "rl/exploration.h"

namespace ninety::rl {

const PolicyKind& patch_policy_kind() {
  static const PolicyKind kind{"ninety-patch-policy", PatchFeatures::names(), {"patch-q"}, kOperatorCount};
  return kind;
}

Policy make_patch_policy(const std::vector<int>& hidden, uint64_t seed) {
  std::vector<int> sizes = {PatchFeatures::kSize};
  sizes.insert(sizes.end(), hidden.begin(), hidden.end());
  sizes.push_back(kOperatorCount);
  return Policy{"per-patch", "patch-q", PatchFeatures::names(), Mlp(sizes, seed)};
}

void PatchSchedule::begin_run(int64_t input_vertices) {
  features_.reset();
  input_vertices_ = input_vertices;
}

Operator PatchSchedule::next(const ScheduleState& state) {
  // A run starts at pass 0: forget the previous run's history.
  if (state.operator_pass == 0) begin_run(state.vertices);
  pass_ = state.operator_pass;
  features_.begin_pass(state, input_vertices_, vertex_budget_);
  return Operator::Relocation;
}

void PatchSchedule::choose(const CornerMesh& mesh, const std::vector<int32_t>& candidates, std::vector<Operator>& ops) {
  if (candidates.empty()) return;
  last_features_ = features_.compute(mesh, candidates);
  // One batched pass over the candidates, in blocks of columns: the
  // hidden activations of an averaged net (five nets side by side: 160
  // units a layer) would take ~2.5 KB per candidate at once, 150 MB for
  // the 60k candidates of a 1M-triangle mesh. Columns are independent.
  constexpr Eigen::Index kBlock = 4096;
  const Eigen::Index n = last_features_.cols();
  Matrix values;
  if (n <= kBlock) {
    values = policy_.net.forward(last_features_);
  } else {
    values.resize(kOperatorCount, n);
    for (Eigen::Index b = 0; b < n; b += kBlock) {
      const Eigen::Index w = std::min(kBlock, n - b);
      values.middleCols(b, w) = policy_.net.forward(last_features_.middleCols(b, w));
    }
  }
  const Vector allowed = features_.allowed(mesh);
  const Matrix mask = allowed.replicate(1, values.cols());
  int allowed_count = 0;
  for (int k = 0; k < kOperatorCount; ++k) allowed_count += allowed[k] > 0;
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    const auto col = static_cast<Eigen::Index>(i);
    int k = argmax_column(values, col, mask);
    if (temperature > 0) {
      RandomStream rng(seed_, 0x50f7a, static_cast<uint64_t>(pass_), static_cast<uint64_t>(candidates[i]));
      k = sample(softmax_column(values, col, temperature, mask), rng);
    }
    if (epsilon > 0) {
      RandomStream rng(seed_, 0x9a7c4, static_cast<uint64_t>(pass_), static_cast<uint64_t>(candidates[i]));
      if (rng.uniform() < epsilon) {
        int pick = static_cast<int>(rng.next() % static_cast<uint64_t>(allowed_count));
        for (k = 0; k < kOperatorCount; ++k)
          if (allowed[k] > 0 && pick-- == 0) break;
      }
    }
    ops[i] = static_cast<Operator>(k);
    ++chosen[static_cast<std::size_t>(k)];
  }
}

void PatchSchedule::attempted(const CornerMesh& mesh, std::size_t index, Operator op, bool ok, int64_t darts) {
  if (on_sample && static_cast<Eigen::Index>(index) < last_features_.cols())
    on_sample(last_features_.col(static_cast<Eigen::Index>(index)), op, ok, darts);
  features_.record(mesh, index, op, ok);
}

}  // namespace ninety::rl
