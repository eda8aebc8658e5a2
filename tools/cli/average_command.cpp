// `ninety average POLICY.json... -o OUT.json`: the ensemble of several
// policies of the same kind (all per-patch, or all global Q/actor) as one
// policy file whose net outputs the mean of theirs (rl/mlp_average.h). The
// result is an ordinary policy file: `remesh --schedule OUT.json` and
// `eval --schedules ...,OUT.json` use it like any other.
#include <cstdio>
#include <string>
#include <vector>

#include "arguments.h"
#include "commands.h"
#include "mesh/input_error.h"
#include "rl/mlp_average.h"
#include "rl/patch_schedule.h"
#include "rl/policy_file.h"

namespace ninety::cli {

int average_command(int argc, char** argv) {
  std::string output;
  Arguments args("average", "One policy from several of the same kind: its nets output the mean of theirs.",
                 "POLICY.json POLICY.json... -o OUT.json");
  args.positional("POLICY.json", "the policies (two or more)", true);
  args.text("-o,--output", output, "OUT.json", "the averaged policy");
  if (!args.parse(argc, argv)) return 0;
  if (output.empty()) throw InputError("average needs an output policy file: -o OUT.json");
  const std::vector<std::string>& inputs = args.positional();
  if (inputs.size() < 2) throw InputError("average needs at least two policy files");

  // The first file decides the kind; every other must be of the same kind
  // (load_policy checks features and sizes) and output kind.
  const bool per_patch = rl::policy_format(inputs.front()) == rl::patch_policy_kind().format;
  const rl::PolicyKind& kind = per_patch ? rl::patch_policy_kind() : rl::global_policy_kind();
  std::vector<rl::Policy> policies;
  for (const std::string& path : inputs) {
    policies.push_back(rl::load_policy(path, kind));
    if (policies.back().output_kind != policies.front().output_kind)
      throw InputError("policy file " + path + ": output kind '" + policies.back().output_kind + "' differs from '" +
                       policies.front().output_kind + "' of " + inputs.front());
    if (policies.back().net.sizes().size() != policies.front().net.sizes().size())
      throw InputError("policy file " + path + ": a different number of layers than " + inputs.front());
  }
  if (!per_patch && policies.front().output_kind == "actor")
    throw InputError("average: actor policies output softmax preferences, whose mean is not an ensemble; average Q policies");

  std::vector<rl::Mlp> nets;
  for (const rl::Policy& p : policies) nets.push_back(p.net);
  rl::Policy out = policies.front();
  out.algorithm = "average of " + std::to_string(policies.size()) + " " + policies.front().algorithm;
  out.net = rl::average_nets(nets);
  rl::save_policy(output, out, kind);
  std::printf("average of %zu policies -> %s (layer sizes", policies.size(), output.c_str());
  for (int s : out.net.sizes()) std::printf(" %d", s);
  std::printf(")\n");
  return 0;
}

}  // namespace ninety::cli
