// `ninety train --algo NAME --meshes DIR|FILES --steps N --runs R --seed S -o POLICY.json`:
// learns an operator schedule with one (or several, comma-separated, or
// "all") of the seed report's seven configurations, writes the policy of the
// best run, the learning curves as CSV and a plot of them as SVG.
// `--algo per-patch` trains the per-patch scheduler instead (rl/patch_trainer.h;
// --steps counts engine passes, --cost the work cost per thousand darts,
// --balance-cost the cost of spending the vertex budget).
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "arguments.h"
#include "commands.h"
#include "mesh/input_error.h"
#include "report_json.h"
#include "rl/learner.h"
#include "rl/mesh_set.h"
#include "rl/patch_schedule.h"
#include "rl/patch_trainer.h"
#include "rl/policy_file.h"
#include "rl/svg_plot.h"
#include "rl/trainer.h"

namespace ninety::cli {

namespace {

std::vector<std::string> split_algorithms(const std::string& text) {
  if (text == "all") return rl::algorithm_names();
  if (text == "per-patch") return {text};
  std::vector<std::string> out;
  std::size_t begin = 0;
  while (begin <= text.size()) {
    std::size_t end = text.find(',', begin);
    if (end == std::string::npos) end = text.size();
    const std::string name = text.substr(begin, end - begin);
    begin = end + 1;
    if (name.empty()) continue;
    bool known = name == "fixed" || name == "random";  // reference curves, no policy
    for (const auto& a : rl::algorithm_names()) known = known || a == name;
    if (!known) {
      std::string list;
      for (const auto& a : rl::algorithm_names()) list += (list.empty() ? "" : ", ") + a;
      throw InputError("option --algo: unknown algorithm '" + name + "' (" + list +
                       ", or all; fixed and random give reference curves; per-patch, alone, trains the "
                       "per-patch scheduler)");
    }
    out.push_back(name);
  }
  if (out.empty()) throw InputError("option --algo: no algorithm given");
  return out;
}

// POLICY.json for one algorithm; POLICY-<algo>.json when several are trained.
std::string policy_path(const std::string& output, const std::string& algorithm, bool several) {
  if (!several) return output;
  std::filesystem::path p(output);
  return (p.parent_path() / (p.stem().string() + "-" + algorithm + p.extension().string())).string();
}

// `--algo per-patch`: the contextual-bandit trainer of the per-patch
// scheduler; its curves are, per bin of passes, the mean reward and the
// success rate per attempt, and the fraction of the episodes ending in the
// bin that reached zero obtuse.
int train_per_patch_command(const rl::PatchTrainOptions& opt,
                            std::shared_ptr<const std::vector<rl::TrainingMesh>> meshes, const std::string& output,
                            const std::string& curves_path, const std::string& plot_path, int64_t bin, bool quiet) {
  const rl::PatchTrainResult r = rl::train_per_patch(opt, std::move(meshes), [&](const std::string& line) {
    if (!quiet) std::fprintf(stderr, "%s\n", line.c_str());
  });
  rl::save_policy(output, r.policy, rl::patch_policy_kind());
  std::printf("per-patch: %d run(s) of %lld passes in %.1f s, %lld episodes, %lld solved, %lld samples; best run %d -> %s\n",
              opt.runs, static_cast<long long>(opt.steps), r.seconds, static_cast<long long>(r.episodes),
              static_cast<long long>(r.solved), static_cast<long long>(r.samples), r.best_run, output.c_str());
  std::string csv = "pass,reward_per_attempt,success_per_attempt,episodes_ended,episodes_solved\n";
  std::vector<rl::Series> series(2);
  series[0].label = "success rate per attempt";
  series[1].label = "episodes solved (fraction of those ending in the bin)";
  const std::size_t n = r.curve.size(), width = static_cast<std::size_t>(bin);
  const std::size_t bins = std::max<std::size_t>(1, n / width);
  for (std::size_t b = 0; b < bins; ++b) {
    const std::size_t lo = b * width, hi = b + 1 == bins ? n : lo + width;
    rl::PatchTrainResult::PassPoint sum;
    for (std::size_t i = lo; i < hi; ++i) {
      sum.reward += r.curve[i].reward;
      sum.successes += r.curve[i].successes;
      sum.attempts += r.curve[i].attempts;
      sum.episodes_ended += r.curve[i].episodes_ended;
      sum.episodes_solved += r.curve[i].episodes_solved;
    }
    const double attempts = static_cast<double>(std::max<int64_t>(1, sum.attempts));
    const double success = static_cast<double>(sum.successes) / attempts;
    const double solved = static_cast<double>(sum.episodes_solved) / static_cast<double>(std::max<int64_t>(1, sum.episodes_ended));
    char line[128];
    std::snprintf(line, sizeof line, "%zu,%.5f,%.5f,%lld,%lld\n", hi, sum.reward / attempts, success,
                  static_cast<long long>(sum.episodes_ended), static_cast<long long>(sum.episodes_solved));
    csv += line;
    series[0].x.push_back(static_cast<double>(hi));
    series[0].y.push_back(success);
    series[1].x.push_back(static_cast<double>(hi));
    series[1].y.push_back(solved);
  }
  write_text_atomically(curves_path, csv);
  write_text_atomically(plot_path, rl::line_chart_svg(series, "Per-patch scheduler during training (with exploration)",
                                                      "engine passes", "fraction (binned)"));
  std::printf("curves: %s, plot: %s\n", curves_path.c_str(), plot_path.c_str());
  return 0;
}

}  // namespace

int train_command(int argc, char** argv) {
  rl::TrainOptions opt;
  opt.steps = 2000;
  opt.runs = 1;
  opt.seed = 1;
  opt.batch = 4;
  opt.learner.learning_rate = 1e-4;
  opt.learner.lambda = 0.9;
  opt.learner.gamma = 0.95;
  opt.learner.exploration.epsilon = 0.5;
  opt.learner.exploration.temperature = 1.0;
  opt.env.remesh.time_limit = 60.0;
  opt.env.remesh.quiet = true;
  // One engine thread per process by default: training is many small passes,
  // and the machine is shared.
  opt.env.remesh.threads = 1;
  rl::PatchTrainOptions popt;
  std::string output, mesh_spec, algo = "q-eps-decay", curves_path, plot_path;
  int64_t bin = 0;
  bool quiet = false;
  Arguments args("train", "Learns an operator schedule; writes the policy of the best run and its learning curves.",
                 "--algo NAME[,NAME...]|all --meshes DIR|FILES -o POLICY.json [OPTIONS]");
  args.text("--algo", algo, "NAME,...",
            "the algorithms, comma-separated, or all; fixed and random give reference curves; per-patch, alone, "
            "trains the per-patch scheduler");
  args.text("--meshes", mesh_spec, "DIR|FILES", "a directory of meshes or comma-separated files");
  args.text("-o,--output", output, "POLICY.json", "the policy; POLICY-ALGO.json each when several");
  args.integer("--steps", opt.steps, 1, 100000000, "environment steps per run; per-patch: engine passes");
  args.integer("--runs", opt.runs, 1, 1000, "runs; the best one's policy is written");
  args.unsigned_integer("--seed", opt.seed, "the seed of the first run");
  args.integer("--batch", opt.batch, 1, 256, "environments stepped together");
  args.number("--lr", opt.learner.learning_rate, 0.0, 10.0, "A", "the learning rate; per-patch has its own default");
  args.number("--lambda", opt.learner.lambda, 0.0, 1.0, "L", "the eligibility-trace decay");
  args.number("--gamma", opt.learner.gamma, 0.0, 1.0, "G", "the discount");
  args.number("--epsilon", opt.learner.exploration.epsilon, 0.0, 1.0, "E",
              "the exploration rate; per-patch has its own default");
  args.number("--temperature", opt.learner.exploration.temperature, 1e-6, 1e6, "T", "the softmax temperature");
  args.number("--budget-per-vertex", opt.env.budget_per_vertex, 1e-6, 1e3, "B", "the pass budget per vertex");
  args.integer("--min-budget", opt.env.min_budget, 1, 1000000, "the smallest pass budget");
  args.integer("--max-budget", opt.env.max_budget, 1, 1000000, "the largest pass budget");
  args.integer("--bin", bin, 0, 100000000, "steps per point of the curves; 0: a fortieth of the run");
  args.number("--time-limit", opt.env.remesh.time_limit, 0.0, 1e9, "SEC", "seconds per episode");
  args.integer("--threads", opt.env.remesh.threads, 0, 4096, "engine threads; 0: all cores");
  args.number("--cost", popt.cost_per_kilodart, 0.0, 1e3, "C", "per-patch: the reward's cost per thousand darts");
  args.number("--balance-cost", popt.balance_cost, 0.0, 1e3, "C", "per-patch: the cost of spending the vertex budget");
  args.text("--curves", curves_path, "CSV", "the learning curves; default POLICY-curves.csv");
  args.text("--plot", plot_path, "SVG", "their plot; default POLICY-curves.svg");
  args.flag("--quiet", quiet, "no progress lines on stderr");
  if (!args.parse(argc, argv)) return 0;
  if (!args.positional().empty()) throw InputError("train takes no positional argument: use --meshes DIR|FILES");
  if (output.empty()) throw InputError("train needs an output policy file: -o POLICY.json");
  if (mesh_spec.empty()) throw InputError("train needs --meshes DIR|FILE[,FILE...]");
  const auto algorithms = split_algorithms(algo);
  const std::filesystem::path stem = std::filesystem::path(output).replace_extension();
  if (!args.given("--curves")) curves_path = stem.string() + "-curves.csv";
  if (!args.given("--plot")) plot_path = stem.string() + "-curves.svg";

  auto meshes = std::make_shared<const std::vector<rl::TrainingMesh>>(rl::load_meshes(rl::mesh_files(mesh_spec)));
  if (algorithms.front() == "per-patch") {
    popt.steps = opt.steps;
    popt.runs = opt.runs;
    popt.seed = opt.seed;
    popt.env = opt.env;
    if (args.given("--lr")) popt.learning_rate = opt.learner.learning_rate;
    if (args.given("--epsilon")) popt.epsilon = opt.learner.exploration.epsilon;
    return train_per_patch_command(popt, meshes, output, curves_path, plot_path,
                                   bin > 0 ? bin : std::max<int64_t>(1, opt.steps / 40), quiet);
  }
  std::vector<rl::TrainResult> results;
  for (const std::string& algorithm : algorithms) {
    opt.algorithm = algorithm;
    results.push_back(rl::train(opt, meshes, [&](const std::string& line) {
      if (!quiet) std::fprintf(stderr, "%s\n", line.c_str());
    }));
    const bool baseline = algorithm == "fixed" || algorithm == "random";
    const std::string path = baseline ? "(no policy: a baseline)" : policy_path(output, algorithm, algorithms.size() > 1);
    if (!baseline) rl::save_policy(path, results.back().policy);
    const auto& r = results.back();
    std::printf("%s: %d run(s) of %lld steps in %.1f s, %lld episodes, %lld solved; best run %d -> %s\n",
                algorithm.c_str(), opt.runs, static_cast<long long>(opt.steps), r.seconds,
                static_cast<long long>(r.episodes), static_cast<long long>(r.solved), r.best_run, path.c_str());
  }

  // Curves: reward per environment step, averaged over the batch, the runs
  // and a bin of iterations (a single pass's 0/1 reward is too noisy to see).
  const std::size_t iterations = results.front().curve.size();
  const std::size_t width = bin > 0 ? static_cast<std::size_t>(std::max<int64_t>(1, bin / opt.batch))
                                    : std::max<std::size_t>(1, iterations / 40);
  std::string csv = "step";
  for (const auto& a : algorithms) csv += "," + a;
  csv += "\n";
  std::vector<rl::Series> series(algorithms.size());
  for (std::size_t k = 0; k < algorithms.size(); ++k) series[k].label = algorithms[k];
  // A short last bin would be noisier than the rest: it joins the one before.
  const std::size_t bins = std::max<std::size_t>(1, iterations / width);
  for (std::size_t b = 0; b < bins; ++b) {
    const std::size_t lo = b * width, hi = b + 1 == bins ? iterations : lo + width;
    const double step = static_cast<double>(hi) * opt.batch;
    csv += std::to_string(static_cast<long long>(step));
    for (std::size_t k = 0; k < results.size(); ++k) {
      double sum = 0;
      for (std::size_t i = lo; i < hi; ++i) sum += results[k].curve[i];
      const double mean = sum / static_cast<double>(hi - lo);
      char cell[32];
      std::snprintf(cell, sizeof cell, ",%.5f", mean);
      csv += cell;
      series[k].x.push_back(step);
      series[k].y.push_back(mean);
    }
    csv += "\n";
  }
  write_text_atomically(curves_path, csv);
  char title[160];
  std::snprintf(title, sizeof title, "Reward per step, mean of %d run(s) x %d environments", opt.runs, opt.batch);
  write_text_atomically(plot_path, rl::line_chart_svg(series, title, "environment steps (operator passes)",
                                                      "reward per step (binned)"));
  std::printf("curves: %s, plot: %s\n", curves_path.c_str(), plot_path.c_str());
  return 0;
}

}  // namespace ninety::cli
