// The --schedule factory (see schedule_factory.h).
#include "rl/schedule_factory.h"

#include <cmath>
#include <exception>
#include <filesystem>

#include "mesh/input_error.h"
#include "rl/builtin_policy.h"
#include "rl/hybrid_schedule.h"
#include "rl/learned_schedule.h"
#include "rl/patch_schedule.h"

namespace ninety::rl {

namespace {

// "FILE.json@softmax=T": a per-patch policy read out by softmax at
// temperature T instead of argmax (PatchSchedule::temperature).
constexpr const char* kSoftmaxSuffix = "@softmax=";

std::unique_ptr<Schedule> make_softmax_schedule(const std::string& spec, std::size_t at, uint64_t seed,
                                                double vertex_budget) {
  const std::string path = spec.substr(0, at), value = spec.substr(at + std::string(kSoftmaxSuffix).size());
  double t = 0;
  std::size_t used = 0;
  try {
    t = std::stod(value, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != value.size() || !(t > 0) || !std::isfinite(t))
    throw InputError("schedule '" + spec + "': the softmax temperature must be a positive number");
  if (!std::filesystem::exists(path)) throw InputError("schedule '" + spec + "': no policy file " + path);
  if (policy_format(path) != patch_policy_kind().format)
    throw InputError("schedule '" + spec + "': @softmax= applies to per-patch policy files only");
  auto s = std::make_unique<PatchSchedule>(load_policy(path, patch_policy_kind()), seed,
                                           std::filesystem::path(path).stem().string() + kSoftmaxSuffix + value,
                                           vertex_budget);
  s->temperature = t;
  return s;
}

}  // namespace

std::unique_ptr<Schedule> make_schedule(const std::string& name_or_path, uint64_t seed, double vertex_budget) {
  if (const std::size_t at = name_or_path.rfind(kSoftmaxSuffix); at != std::string::npos)
    return make_softmax_schedule(name_or_path, at, seed, vertex_budget);
  if (name_or_path == "fixed") return std::make_unique<FixedSchedule>();
  if (name_or_path == "random") return std::make_unique<RandomSchedule>(seed);
  // The built-in per-patch policy, read out as it was chosen (builtin_policy.h).
  auto built_in = [seed, vertex_budget] {
    auto s = std::make_unique<PatchSchedule>(
        policy_from_json(builtin_policy_json(), "the built-in policy", patch_policy_kind()), seed, "learned",
        vertex_budget);
    s->temperature = kBuiltinPolicyTemperature;
    return s;
  };
  if (name_or_path == "learned") return built_in();
  if (name_or_path == "hybrid") return std::make_unique<HybridSchedule>(built_in, kHybridFixedRounds);
  if (name_or_path == "patch-random") {
    // The per-patch control: a uniformly random allowed operator per triangle.
    auto s = std::make_unique<PatchSchedule>(make_patch_policy({1}, 0), seed, "patch-random", vertex_budget);
    s->epsilon = 1.0;
    return s;
  }
  if (!std::filesystem::exists(name_or_path))
    throw InputError("schedule '" + name_or_path +
                     "' is neither fixed, random, learned (the built-in policy), hybrid (fixed, then the built-in "
                     "policy) nor an existing policy file "
                     "(POLICY.json from ninety train; patch-random is the per-patch control)");
  const std::string label = std::filesystem::path(name_or_path).stem().string();
  // A per-patch policy says so in its "format" field.
  if (policy_format(name_or_path) == patch_policy_kind().format)
    return std::make_unique<PatchSchedule>(load_policy(name_or_path, patch_policy_kind()), seed, label, vertex_budget);
  return std::make_unique<LearnedSchedule>(load_policy(name_or_path), seed, label);
}

}  // namespace ninety::rl
