// The remeshing MDP (see remesh_env.h). The bookkeeping after a pass mirrors
// Remesher::run, so an episode sees the engine exactly as a remesh run does
// (including the effort level it raises when rounds stall).
#include "rl/remesh_env.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "mesh/random_stream.h"

namespace ninety::rl {

int step_budget(const EnvOptions& options, int64_t vertices) {
  const double raw = std::ceil(options.budget_per_vertex * static_cast<double>(vertices));
  return std::clamp(static_cast<int>(raw), options.min_budget, options.max_budget);
}

RemeshEnv::RemeshEnv(std::shared_ptr<const std::vector<TrainingMesh>> meshes, const EnvOptions& options,
                     uint64_t seed)
    : meshes_(std::move(meshes)), options_(options), seed_(seed) {
  if (!meshes_ || meshes_->empty()) throw std::invalid_argument("RemeshEnv needs at least one training mesh");
  start_episode();
}

void RemeshEnv::start_episode() {
  ++episode_;
  RandomStream rng(seed_, 0xe915, static_cast<uint64_t>(episode_));
  mesh_index_ = static_cast<std::size_t>(rng.next() % meshes_->size());
  RemeshOptions opt = options_.remesh;
  // A fresh engine seed per episode: the same mesh is a new problem each time.
  opt.seed = rng.next();
  remesher_ = std::make_unique<Remesher>((*meshes_)[mesh_index_].mesh, opt);
  budget_ = step_budget(options_, remesher_->state().vertices);
  steps_ = 0;
  remesher_->state().obtuse_at_round_start = remesher_->state().obtuse;
  features_.reset();
  observation_ = features_.observe(remesher_->state());
}

StepOutcome RemeshEnv::step(Operator op) {
  ScheduleState& state = remesher_->state();
  features_.chose(op);
  const PassResult pass = remesher_->run_pass(op);
  state.obtuse = pass.obtuse_after;
  state.vertices = remesher_->mesh().live_vertices();
  state.end_pass();
  ++steps_;

  StepOutcome out;
  out.obtuse_after = pass.obtuse_after;
  out.attempts = pass.counters.attempts;
  if (pass.obtuse_after < pass.obtuse_before) out.reward += options_.reward_progress;
  if (pass.obtuse_after == 0) {
    out.reward += options_.reward_solved;
    out.solved = out.episode_end = true;
  } else if (steps_ >= budget_) {
    out.reward += options_.reward_timeout;
    out.episode_end = true;
  }
  if (out.episode_end)
    start_episode();
  else
    observation_ = features_.observe(state);
  return out;
}

}  // namespace ninety::rl
