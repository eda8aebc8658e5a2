// Options and report of a remeshing run (plain structs; the command line and
// the JSON live in tools/).
#pragma once
#include <array>
#include <cstdint>
#include <string>

#include "kernels/dart_sampler.h"
#include "kernels/operator.h"

namespace ninety {

struct RemeshOptions {
  double max_angle = 90.0;        // degrees: every angle at most this
  double min_angle = -1.0;        // degrees; negative = the input's own minimum angle
  uint64_t seed = 1;
  int max_passes = 100;           // rounds of the schedule (a round = 5 operator passes)
  double time_limit = 300.0;      // seconds
  int threads = 0;                // 0 = all cores
  bool quiet = false;             // no progress line on stderr
  SamplerOptions sampler;
  // The effort levels (engine/effort_ladder.h; named for the rounds they
  // once counted) from which flip-then-relocate, the improving retry and
  // the escapes are tried.
  int stuck_rounds_before_flipping = 1;  // effort from which flip-then-relocate
  // The effort from which a failed strict attempt is retried in
  // the partial-improvement mode (commit when the patch's obtuse count
  // drops). 0, from the first attempt: the first relocation pass then
  // leaves far fewer obtuse triangles on marching-cubes meshes, sooner,
  // and the data set is level (see docs/benchmarks.md,
  // "Why the code is as it is", improving retry).
  int stuck_rounds_before_relaxing = 0;
  int stuck_rounds_before_shaking = 4;   // effort from which the escapes and the shaking run around survivors
  // A triangle that has failed this many attempts gets one more effort level
  // than the round's, on its own (0: the round's effort for all). 2: with
  // the improving retry from the start, escalating sooner ends
  // marching-cubes runs in fewer rounds; 1 was faster still but left a
  // triangle on one seed (see docs/benchmarks.md,
  // "Why the code is as it is", escalation).
  int failures_per_effort = 2;
  int assisted_tries = 6;  // moves tried per neighbour in an assisted relocation
  int sweeps_per_pass = 4;  // a pass retries what its own edits touched, at most this many sweeps in all
  double sweep_success_share = 0.1;  // ... while a sweep fixes at least this share of its attempts
  // Whether a resisting triangle gets the costly escapes (wedge injection,
  // assisted and joint relocation, valence transfer, the sliver collapse)
  // in every sweep of a pass, or only in the first. A later sweep retries
  // the triangles the pass's own edits touched, mostly by the shaking that
  // ended their failed first attempt: the operator and the cheap retries get
  // the fresh chance there (and shaking still runs), while the escapes
  // cost a few milliseconds each and win few of their calls (see
  // docs/benchmarks.md, "Why the code is as it is", escapes).
  bool escapes_every_sweep = false;
  // Sweeps of centroid smoothing over the vertices of the bad triangles
  // before the first pass's operator (0: none, and no clean-up before
  // them either). See docs/benchmarks.md for what 0..6 do on marching-cubes meshes
  // and the data set.
  int smoothing_sweeps = 4;
  // The clean-up before those sweeps collapses the short edge of each
  // triangle near a bad one whose smallest angle is below this (0: none).
  // 3 degrees: on the 27 generated meshes 6 was slower and left a
  // triangle; see docs/benchmarks.md.
  double sliver_degrees = 3.0;
  double vertex_budget = 0.04;  // ejections stop below (1 - b), injections above (1 + b) times the input's vertices
  // Edges whose triangles' normals differ by more than this (degrees) are
  // features, kept exactly (mesh/feature_edges.h); 180 = none.
  double feature_angle = 180.0;
};

struct OperatorCounters {
  int64_t attempts = 0;
  int64_t successes = 0;
};

struct QualitySummary {
  int64_t vertices = 0, faces = 0, obtuse = 0;
  double min_angle = 0, max_angle = 0;
};

struct RemeshReport {
  QualitySummary in, out;
  int passes = 0;           // rounds of the schedule
  int operator_passes = 0;  // single-operator passes
  double seconds = 0;
  double min_angle_bound = 0, max_angle_bound = 90;
  std::string stop_reason;  // "non-obtuse", "max-passes", "time-limit"
  std::array<OperatorCounters, kOperatorCount> operators{};
  int64_t darts = 0;
  int64_t smoothing_moves = 0;  // vertices moved by the centroid smoothing, all sweeps
  int64_t sliver_collapses = 0;  // short edges collapsed by the clean-up before it
  int64_t rigid_flips = 0;       // rigid vertices given a neighbour by the clean-up
  int64_t feature_edges = 0;     // of the input, kept (RemeshOptions::feature_angle)
  int64_t feature_vertices = 0;  // their ends, pinned
};

}  // namespace ninety
