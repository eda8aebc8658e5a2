// HybridSchedule: the fixed order for the first rounds, then a per-patch
// policy. On most meshes the first round of the fixed order (a relocation
// pass that sweeps until it stalls, then one pass of each other operator)
// removes nearly every obtuse triangle, at the lowest cost per triangle;
// the per-patch policy pays off on the triangles that resist it, where it
// solves runs the fixed order does not (docs/rl.md). `--schedule hybrid`,
// the default, is this with the built-in policy after one round.
//
// The policy is made only when a run reaches the handoff (parsing the
// built-in policy costs more than remeshing a mesh the fixed round
// finishes), and is then started on the run's input vertex count, exactly
// as if it had seen every pass: it chooses, and records failures, from the
// handoff on.
#pragma once
#include <functional>
#include <memory>
#include <string>

#include "engine/schedule.h"
#include "rl/patch_schedule.h"

namespace ninety::rl {

class HybridSchedule : public Schedule {
 public:
  using PolicyMaker = std::function<std::unique_ptr<PatchSchedule>()>;
  HybridSchedule(PolicyMaker make_learned, int fixed_rounds, std::string label = "hybrid")
      : make_learned_(std::move(make_learned)), fixed_rounds_(fixed_rounds), label_(std::move(label)) {}

  Operator next(const ScheduleState& state) override;
  std::string name() const override { return label_; }
  // Null during the fixed rounds: the engine then runs the plain pass.
  PatchChooser* patch_chooser() override { return learned_phase_ ? learned_->patch_chooser() : nullptr; }

  // The per-patch schedule, once a run has reached the handoff (else null).
  const PatchSchedule* learned() const { return learned_.get(); }

 private:
  FixedSchedule fixed_;
  PolicyMaker make_learned_;
  std::unique_ptr<PatchSchedule> learned_;
  int fixed_rounds_;
  std::string label_;
  bool learned_phase_ = false;
  int64_t input_vertices_ = 0;
};

}  // namespace ninety::rl
