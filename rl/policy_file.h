// Policy files: a trained decision net as JSON (format "ninety-policy",
// version 1): the algorithm that trained it, what its outputs mean, the
// feature names it expects, its layer sizes and every parameter. Doubles are
// written with round-trip precision, so a loaded policy decides exactly as
// the saved one.
#pragma once
#include <string>
#include <vector>

#include "rl/mlp.h"

namespace ninety::rl {

struct Policy {
  std::string algorithm;    // e.g. "q-eps-decay"
  std::string output_kind;  // "q" or "actor": either way the schedule takes the argmax
  std::vector<std::string> features;
  Mlp net;
};

// What a policy file must hold: the global schedules' nets (the default:
// "ninety-policy" over StateFeatures) or the per-patch scheduler's
// ("ninety-patch-policy" over PatchFeatures, see patch_schedule.h).
struct PolicyKind {
  std::string format;
  std::vector<std::string> features;
  std::vector<std::string> output_kinds;
  int outputs = 0;
};
const PolicyKind& global_policy_kind();

std::string policy_to_json(const Policy& policy, const PolicyKind& kind = global_policy_kind());
// Throws InputError naming `source` and what is wrong (not JSON, wrong
// format or version, features this build does not compute, sizes that do
// not match the parameters, non-finite numbers).
Policy policy_from_json(const std::string& text, const std::string& source,
                        const PolicyKind& kind = global_policy_kind());

void save_policy(const std::string& path, const Policy& policy, const PolicyKind& kind = global_policy_kind());
// Throws InputError for a missing or unreadable file as well.
Policy load_policy(const std::string& path, const PolicyKind& kind = global_policy_kind());
// The "format" field of a policy file ("" when it is not a JSON object with
// one); throws InputError for a missing or unreadable file.
std::string policy_format(const std::string& path);

}  // namespace ninety::rl
