// make_schedule: the schedule a --schedule value names: "fixed", "random",
// "learned" (the per-patch policy built into the binary, rl/builtin_policy.h),
// "hybrid" (the fixed order for kHybridFixedRounds rounds, then the built-in
// policy; rl/hybrid_schedule.h),
// "patch-random" (a uniformly random operator per bad triangle: the control
// for the per-patch scheduler) or the path of a policy file written by `ninety train` (a global one, or a
// per-patch one from `--algo per-patch`); "FILE.json@softmax=T" reads a
// per-patch policy out by softmax at temperature T instead of argmax.
#pragma once
#include <cstdint>
#include <memory>
#include <string>

#include "engine/remesh_options.h"
#include "engine/schedule.h"

namespace ninety::rl {

constexpr int kHybridFixedRounds = 1;

// Throws InputError for a missing or corrupt policy file, naming it. The
// per-patch schedules see the run's vertex budget (RemeshOptions::vertex_budget)
// as the engine applies it.
std::unique_ptr<Schedule> make_schedule(const std::string& name_or_path, uint64_t seed,
                                        double vertex_budget = RemeshOptions().vertex_budget);

}  // namespace ninety::rl
