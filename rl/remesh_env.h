// RemeshEnv: the seed report's MDP over the engine. One action is one batch
// pass of an operator (Remesher::run_pass); the reward is +1 when the pass
// removed at least one obtuse triangle, +100 on reaching a non-obtuse mesh,
// and -100 when the episode's step budget (proportional to the vertex count)
// runs out, after which a fresh episode starts on a training mesh.
#pragma once
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "engine/remesher.h"
#include "rl/features.h"

namespace ninety::rl {

struct TrainingMesh {
  std::string name;
  FlatMesh mesh;
};

struct EnvOptions {
  double budget_per_vertex = 0.1;  // step budget = this * vertices, clamped below
  int min_budget = 20;
  int max_budget = 150;  // big meshes (gargoyle) would otherwise get thousands of passes
  double reward_progress = 1.0, reward_solved = 100.0, reward_timeout = -100.0;
  RemeshOptions remesh;  // engine options of every episode (seed is re-drawn per episode)
};

// The step budget of a mesh with `vertices` vertices.
int step_budget(const EnvOptions& options, int64_t vertices);

struct StepOutcome {
  double reward = 0;
  bool episode_end = false;  // solved or out of budget; the env has already reset
  bool solved = false;
  int64_t obtuse_after = 0;
  int64_t attempts = 0;  // operator attempts of this pass (work)
};

class RemeshEnv {
 public:
  RemeshEnv(std::shared_ptr<const std::vector<TrainingMesh>> meshes, const EnvOptions& options, uint64_t seed);

  // The features of the current state (call once before each step).
  const Vector& observation() const { return observation_; }
  // 1 per operator that can act in the current state, else 0.
  Vector allowed() const { return features_.allowed(); }
  StepOutcome step(Operator op);

  const std::string& mesh_name() const { return (*meshes_)[mesh_index_].name; }
  int64_t episodes() const { return episode_; }

 private:
  void start_episode();

  std::shared_ptr<const std::vector<TrainingMesh>> meshes_;
  EnvOptions options_;
  uint64_t seed_;
  int64_t episode_ = -1;
  std::size_t mesh_index_ = 0;
  std::unique_ptr<Remesher> remesher_;
  int budget_ = 0, steps_ = 0;
  StateFeatures features_;
  Vector observation_;
};

}  // namespace ninety::rl
