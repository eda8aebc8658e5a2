// The --schedule factory (see schedule_factory.h).
#include "rl/schedule_factory.h"

#include <filesystem>

#include "mesh/input_error.h"
#include "rl/learned_schedule.h"
#include "rl/patch_schedule.h"

namespace ninety::rl {

std::unique_ptr<Schedule> make_schedule(const std::string& name_or_path, uint64_t seed) {
  if (name_or_path == "fixed") return std::make_unique<FixedSchedule>();
  if (name_or_path == "random") return std::make_unique<RandomSchedule>(seed);
  if (name_or_path == "patch-random") {
    // The per-patch control: a uniformly random allowed operator per triangle.
    auto s = std::make_unique<PatchSchedule>(make_patch_policy({1}, 0), seed, "patch-random");
    s->epsilon = 1.0;
    return s;
  }
  if (!std::filesystem::exists(name_or_path))
    throw InputError("schedule '" + name_or_path +
                     "' is neither fixed, random nor an existing policy file (POLICY.json from ninety train; "
                     "patch-random is the per-patch control)");
  const std::string label = std::filesystem::path(name_or_path).stem().string();
  // A per-patch policy says so in its "format" field.
  if (policy_format(name_or_path) == patch_policy_kind().format)
    return std::make_unique<PatchSchedule>(load_policy(name_or_path, patch_policy_kind()), seed, label);
  return std::make_unique<LearnedSchedule>(load_policy(name_or_path), seed, label);
}

}  // namespace ninety::rl
