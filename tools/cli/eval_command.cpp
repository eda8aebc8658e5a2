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
  std::string mesh_spec, list = "fixed,random", json_path;
  int seeds = 3;
  rl::EnvOptions limits;
  limits.remesh.time_limit = 60.0;
  // One engine thread by default, so the seconds compare schedules, not load.
  limits.remesh.threads = 1;
  Arguments args("eval", "Runs every schedule on every (mesh, seed) and prints a comparison table.",
                 "--schedules S,S... --meshes DIR|FILES [OPTIONS]");
  args.text("--schedules", list, "S,S...", "the schedules: fixed, random, hybrid, learned or POLICY.json files");
  args.text("--meshes", mesh_spec, "DIR|FILES", "a directory of meshes or comma-separated files");
  args.integer("--seeds", seeds, 1, 100000, "seeds per mesh");
  args.text("--json", json_path, "FILE", "write the JSON there instead of to stdout");
  args.number("--budget-per-vertex", limits.budget_per_vertex, 1e-6, 1e3, "B", "the pass budget per vertex");
  args.integer("--min-budget", limits.min_budget, 1, 1000000, "the smallest pass budget");
  args.integer("--max-budget", limits.max_budget, 1, 1000000, "the largest pass budget");
  args.number("--time-limit", limits.remesh.time_limit, 0.0, 1e9, "SEC", "seconds per run");
  args.integer("--threads", limits.remesh.threads, 0, 4096, "engine threads; 0: all cores");
  if (!args.parse(argc, argv)) return 0;
  if (!args.positional().empty()) throw InputError("eval takes no positional argument: use --meshes DIR|FILES");
  if (mesh_spec.empty()) throw InputError("eval needs --meshes DIR|FILE[,FILE...]");
  std::vector<std::string> schedules;
  for (std::size_t begin = 0; begin <= list.size();) {
    std::size_t end = list.find(',', begin);
    if (end == std::string::npos) end = list.size();
    if (end > begin) schedules.push_back(list.substr(begin, end - begin));
    begin = end + 1;
  }
  if (schedules.empty()) throw InputError("option --schedules: no schedule given");
  limits.remesh.quiet = true;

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
