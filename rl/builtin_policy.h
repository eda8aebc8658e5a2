// The per-patch policy built into the binary, for `--schedule learned`: the
// average of five trained per-patch policies
// (rl/per-patch-engine-2026-12-14-avg5.json), read out by
// softmax at temperature 0.2, the schedule chosen on the validation set
// (docs/rl.md). Embedded at build time, so the program needs no file to use it.
#pragma once
#include <string>

namespace ninety::rl {

// The policy file's text, as committed.
std::string builtin_policy_json();
// Where it was embedded from, and the read-out temperature it is used with.
const char* builtin_policy_source();
constexpr double kBuiltinPolicyTemperature = 0.2;

}  // namespace ninety::rl
