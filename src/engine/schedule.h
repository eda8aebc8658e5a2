// Schedule: which operator the next pass applies. The engine sees schedules
// only through this interface, so learned schedules (rl/) plug in without
// the engine knowing them.
#pragma once
#include <array>
#include <cstdint>
#include <memory>
#include <string>

#include "engine/patch_chooser.h"
#include "engine/remesh_options.h"
#include "kernels/operator.h"

namespace ninety {

// What a schedule may look at before choosing.
struct ScheduleState {
  int64_t obtuse = 0;
  int64_t obtuse_initial = 0;
  int64_t vertices = 0;
  int operator_pass = 0;
  int effort = 0;  // raised each round that made little progress
  std::array<OperatorCounters, kOperatorCount> counters{};
  int64_t obtuse_at_round_start = 0;

  // Call after each pass: at the end of a round (kOperatorCount passes) the
  // effort rises when the round removed less than a tenth of the obtuse
  // triangles, and falls when it removed at least half. A slow creep (a
  // few triangles a round) is treated as being stuck: the survivors need
  // the escapes, not more rounds of the same.
  void end_pass();
};

class Schedule {
 public:
  virtual ~Schedule() = default;
  virtual Operator next(const ScheduleState& state) = 0;
  virtual std::string name() const = 0;
  // A schedule that also picks the operator per bad triangle (the pass
  // then applies next()'s operator only where the chooser keeps it).
  virtual PatchChooser* patch_chooser() { return nullptr; }
};

// The reference order: relocation, ejection, injection, attractor ejection,
// repeller injection, again and again.
class FixedSchedule : public Schedule {
 public:
  Operator next(const ScheduleState& state) override {
    return static_cast<Operator>(state.operator_pass % kOperatorCount);
  }
  std::string name() const override { return "fixed"; }
};

// A uniformly random operator per pass, from its own seeded stream.
class RandomSchedule : public Schedule {
 public:
  explicit RandomSchedule(uint64_t seed) : seed_(seed) {}
  Operator next(const ScheduleState& state) override;
  std::string name() const override { return "random"; }

 private:
  uint64_t seed_;
};

}  // namespace ninety
