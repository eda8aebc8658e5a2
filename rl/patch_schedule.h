// PatchSchedule: the per-patch scheduler. Instead of one operator for the
// whole pass it picks the operator for each bad triangle: per chunk of a
// pass it computes PatchFeatures for all candidates, runs ONE batched
// forward pass of its net over them (one column per candidate) and takes,
// per candidate, the operator with the highest predicted value among those
// the vertex budget allows. The net is a per-patch action-value regression
// (output kind "patch-q"): the expected reward of applying operator k to
// this triangle, reward = 1 when the attempt fixed it, minus a small work
// cost (see patch_trainer.h).
//
// Everything happens in PatchChooser::choose and ::attempted, outside the
// engine's parallel part, so the choices do not depend on the thread count.
// Exploration (training only) draws from a counter-based stream keyed by
// (seed, pass, triangle), so a training run is reproducible as well.
#pragma once
#include <functional>
#include <string>

#include "engine/schedule.h"
#include "rl/patch_features.h"
#include "rl/policy_file.h"

namespace ninety::rl {

// The format of per-patch policy files ("ninety-patch-policy", version 1).
const PolicyKind& patch_policy_kind();
// A fresh (untrained) per-patch policy with the given hidden layers.
Policy make_patch_policy(const std::vector<int>& hidden, uint64_t seed);

class PatchSchedule : public Schedule, public PatchChooser {
 public:
  explicit PatchSchedule(Policy policy, uint64_t seed = 1, std::string label = "per-patch",
                         double vertex_budget = RemeshOptions().vertex_budget)
      : policy_(std::move(policy)), seed_(seed), label_(std::move(label)), vertex_budget_(vertex_budget) {}

  // The pass's nominal operator: relocation, so the patches are as wide as
  // the chosen operators need and no wider (the chooser overrides it per triangle).
  Operator next(const ScheduleState& state) override;
  std::string name() const override { return label_; }
  PatchChooser* patch_chooser() override { return this; }
  // Starts a run on a mesh of `input_vertices` vertices (next() does this
  // at pass 0; a schedule that hands over later calls it itself).
  void begin_run(int64_t input_vertices);

  void choose(const CornerMesh& mesh, const std::vector<int32_t>& candidates, std::vector<Operator>& ops) override;
  void attempted(const CornerMesh& mesh, std::size_t index, Operator op, bool ok, int64_t darts) override;

  const Policy& policy() const { return policy_; }
  Policy& policy() { return policy_; }

  // Training: with probability epsilon a candidate gets a uniformly random
  // allowed operator instead of the argmax; every attempt is handed to
  // `on_sample` (its features, the operator, whether it worked, its darts).
  double epsilon = 0.0;
  // Read-out: 0 takes the argmax; a temperature > 0 instead draws each
  // candidate's operator from the softmax of its allowed values at that
  // temperature (values are rewards per attempt, so 0.05 separates a 5%
  // better operator by a factor e), from a stream keyed by (seed, pass,
  // triangle) as exploration is. `--schedule FILE.json@softmax=T` sets it.
  double temperature = 0.0;
  std::function<void(const Vector& features, Operator op, bool ok, int64_t darts)> on_sample;
  // Decisions per operator so far (for reports).
  std::array<int64_t, kOperatorCount> chosen{};

 private:
  Policy policy_;
  uint64_t seed_;
  std::string label_;
  double vertex_budget_;
  PatchFeatures features_;
  Matrix last_features_;  // of the last chunk, for on_sample
  int64_t input_vertices_ = 0;
  int pass_ = 0;
};

}  // namespace ninety::rl
