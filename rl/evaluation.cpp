// Schedule evaluation (see evaluation.h).
#include "rl/evaluation.h"

#include <cstdio>

#include "engine/remesher.h"
#include "rl/schedule_factory.h"

namespace ninety::rl {

EvalResult evaluate(const std::vector<std::string>& schedules, const std::vector<TrainingMesh>& meshes, int seeds,
                    const EnvOptions& limits) {
  EvalResult result;
  for (const std::string& name : schedules) {
    // Fail on a bad policy file before spending time on the others.
    (void)make_schedule(name, 1);
  }
  for (const std::string& name : schedules) {
    EvalSummary s;
    s.schedule = name;
    for (const TrainingMesh& m : meshes) {
      const int budget = step_budget(limits, static_cast<int64_t>(m.mesh.num_vertices()));
      for (int seed = 1; seed <= seeds; ++seed) {
        RemeshOptions opt = limits.remesh;
        opt.seed = static_cast<uint64_t>(seed);
        opt.max_passes = (budget + kOperatorCount - 1) / kOperatorCount;
        Remesher remesher(m.mesh, opt);
        auto schedule = make_schedule(name, opt.seed);
        const RemeshReport report = remesher.run(*schedule);
        EvalRun r;
        r.schedule = name;
        r.mesh = m.name;
        r.seed = opt.seed;
        r.solved = report.out.obtuse == 0;
        r.obtuse_in = report.in.obtuse;
        r.obtuse_left = report.out.obtuse;
        for (const auto& c : report.operators) r.attempts += c.attempts;
        r.operator_passes = report.operator_passes;
        r.seconds = report.seconds;
        ++s.runs;
        s.solved += r.solved;
        s.mean_obtuse_left += static_cast<double>(r.obtuse_left);
        s.mean_attempts += static_cast<double>(r.attempts);
        s.mean_passes += r.operator_passes;
        s.mean_seconds += r.seconds;
        if (r.solved) {
          s.solved_mean_attempts += static_cast<double>(r.attempts);
          s.solved_mean_passes += r.operator_passes;
          s.solved_mean_seconds += r.seconds;
        }
        result.runs.push_back(r);
      }
    }
    const double n = std::max(1, s.runs), k = std::max(1, s.solved);
    s.mean_obtuse_left /= n;
    s.mean_attempts /= n;
    s.mean_passes /= n;
    s.mean_seconds /= n;
    s.solved_mean_attempts /= k;
    s.solved_mean_passes /= k;
    s.solved_mean_seconds /= k;
    result.summary.push_back(s);
  }
  return result;
}

nlohmann::json to_json(const EvalResult& result) {
  nlohmann::json j;
  for (const EvalSummary& s : result.summary)
    j["summary"].push_back({{"schedule", s.schedule},
                            {"runs", s.runs},
                            {"solved", s.solved},
                            {"success_rate", s.runs ? static_cast<double>(s.solved) / s.runs : 0.0},
                            {"mean_obtuse_left", s.mean_obtuse_left},
                            {"mean_attempts", s.mean_attempts},
                            {"mean_operator_passes", s.mean_passes},
                            {"mean_seconds", s.mean_seconds},
                            {"solved_mean_attempts", s.solved_mean_attempts},
                            {"solved_mean_operator_passes", s.solved_mean_passes},
                            {"solved_mean_seconds", s.solved_mean_seconds}});
  for (const EvalRun& r : result.runs)
    j["runs"].push_back({{"schedule", r.schedule},
                         {"mesh", r.mesh},
                         {"seed", r.seed},
                         {"solved", r.solved},
                         {"obtuse_in", r.obtuse_in},
                         {"obtuse_left", r.obtuse_left},
                         {"attempts", r.attempts},
                         {"operator_passes", r.operator_passes},
                         {"seconds", r.seconds}});
  return j;
}

std::string to_table(const EvalResult& result) {
  std::string out =
      "| schedule | solved | success | mean obtuse left | mean attempts | mean passes | mean s | "
      "attempts (solved) | passes (solved) | s (solved) |\n|---|---|---|---|---|---|---|---|---|---|\n";
  char line[512];
  for (const EvalSummary& s : result.summary) {
    std::snprintf(line, sizeof line, "| %s | %d/%d | %.3f | %.2f | %.0f | %.1f | %.3f | %.0f | %.1f | %.3f |\n",
                  s.schedule.c_str(), s.solved, s.runs, s.runs ? static_cast<double>(s.solved) / s.runs : 0.0,
                  s.mean_obtuse_left, s.mean_attempts, s.mean_passes, s.mean_seconds, s.solved_mean_attempts,
                  s.solved_mean_passes, s.solved_mean_seconds);
    out += line;
  }
  return out;
}

}  // namespace ninety::rl
