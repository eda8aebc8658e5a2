// evaluate: runs every schedule on every (mesh, seed) through the engine's
// own driver (Remesher::run) under the same limits as a training episode,
// and summarizes: how many runs reach zero obtuse, obtuse left, operator
// attempts and passes (the work), seconds.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "rl/remesh_env.h"

namespace ninety::rl {

struct EvalRun {
  std::string schedule, mesh;
  uint64_t seed = 0;
  bool solved = false;
  int64_t obtuse_in = 0, obtuse_left = 0, attempts = 0;
  int operator_passes = 0;
  double seconds = 0;
};

struct EvalSummary {
  std::string schedule;
  int runs = 0, solved = 0;
  double mean_obtuse_left = 0, mean_attempts = 0, mean_passes = 0, mean_seconds = 0;
  // Work among the solved runs only ("work to the end").
  double solved_mean_attempts = 0, solved_mean_passes = 0, solved_mean_seconds = 0;
};

struct EvalResult {
  std::vector<EvalRun> runs;
  std::vector<EvalSummary> summary;  // one per schedule, in the order given
};

// Seeds 1..seeds; the pass limit per run is the training step budget
// (EnvOptions) rounded up to whole rounds of five passes.
EvalResult evaluate(const std::vector<std::string>& schedules, const std::vector<TrainingMesh>& meshes, int seeds,
                    const EnvOptions& limits);

nlohmann::json to_json(const EvalResult& result);
std::string to_table(const EvalResult& result);

}  // namespace ninety::rl
