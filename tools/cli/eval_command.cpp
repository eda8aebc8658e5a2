// `ninety eval --schedules fixed,random,POLICY.json... --meshes DIR|FILES --seeds K`:
// runs every schedule on every (mesh, seed) under the training episode's
// pass budget and prints a comparison table (and JSON with --json FILE).
#include <cstdio>
#include <string>
#include <vector>

#include "arguments.h"
#include "commands.h"
#include "mesh/input_error.h"
#include "report_json.h"
#include "rl/evaluation.h"
#include "rl/mesh_set.h"

namespace ninety::cli {

int eval_command(int argc, char** argv) {
  Arguments args(argc, argv, 2,
                 {"schedules", "meshes", "seeds", "json", "budget-per-vertex", "min-budget", "max-budget",
                  "time-limit", "threads"},
                 {});
  if (!args.positional().empty()) throw InputError("eval takes no positional argument: use --meshes DIR|FILES");
  const std::string mesh_spec = args.text("meshes", "");
  if (mesh_spec.empty()) throw InputError("eval needs --meshes DIR|FILE[,FILE...]");
  std::vector<std::string> schedules;
  const std::string list = args.text("schedules", "fixed,random");
  for (std::size_t begin = 0; begin <= list.size();) {
    std::size_t end = list.find(',', begin);
    if (end == std::string::npos) end = list.size();
    if (end > begin) schedules.push_back(list.substr(begin, end - begin));
    begin = end + 1;
  }
  if (schedules.empty()) throw InputError("option --schedules: no schedule given");
  const int seeds = static_cast<int>(args.integer("seeds", 3, 1, 100000));
  rl::EnvOptions limits;
  limits.budget_per_vertex = args.number("budget-per-vertex", limits.budget_per_vertex, 1e-6, 1e3);
  limits.min_budget = static_cast<int>(args.integer("min-budget", limits.min_budget, 1, 1000000));
  limits.max_budget = static_cast<int>(args.integer("max-budget", limits.max_budget, 1, 1000000));
  limits.remesh.time_limit = args.number("time-limit", 60.0, 0.0, 1e9);
  limits.remesh.quiet = true;
  // One engine thread by default, so the seconds compare schedules, not load.
  limits.remesh.threads = static_cast<int>(args.integer("threads", 1, 0, 4096));
  const std::string json_path = args.text("json", "");

  const auto meshes = rl::load_meshes(rl::mesh_files(mesh_spec));
  const rl::EvalResult result = rl::evaluate(schedules, meshes, seeds, limits);
  std::fputs(rl::to_table(result).c_str(), stdout);
  const std::string json = rl::to_json(result).dump(2) + "\n";
  if (!json_path.empty())
    write_text_atomically(json_path, json);
  else
    std::fputs(json.c_str(), stdout);
  return 0;
}

}  // namespace ninety::cli
