// HybridSchedule: the fixed order for the first rounds, then a per-patch
// policy. On most meshes the first round of the fixed order (a relocation
// pass that sweeps until it stalls, then one pass of each other operator)
// removes nearly every obtuse triangle, at the lowest cost per triangle;
// the per-patch policy pays off on the triangles that resist it, where it
// solves runs the fixed order does not (docs/rl.md). `--schedule hybrid` is
// this with the built-in policy after one round.
//
// The per-patch schedule is told of every pass, the fixed ones included, so
// it starts its per-run state at pass 0 and knows the pass number; it
// chooses (and records failures) from the handoff on.
#pragma once
#include <memory>
#include <string>

#include "engine/schedule.h"
#include "rl/patch_schedule.h"

namespace ninety::rl {

class HybridSchedule : public Schedule {
 public:
  HybridSchedule(std::unique_ptr<PatchSchedule> learned, int fixed_rounds, std::string label = "hybrid")
      : learned_(std::move(learned)), fixed_rounds_(fixed_rounds), label_(std::move(label)) {}

  Operator next(const ScheduleState& state) override;
  std::string name() const override { return label_; }
  // Null during the fixed rounds: the engine then runs the plain pass.
  PatchChooser* patch_chooser() override { return learned_phase_ ? learned_->patch_chooser() : nullptr; }

  const PatchSchedule& learned() const { return *learned_; }

 private:
  FixedSchedule fixed_;
  std::unique_ptr<PatchSchedule> learned_;
  int fixed_rounds_;
  std::string label_;
  bool learned_phase_ = false;
};

}  // namespace ninety::rl
