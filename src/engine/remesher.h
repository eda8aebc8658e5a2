// Remesher: the pass driver. It keeps the input surface index beside the
// working mesh and runs operator passes chosen by a Schedule until no bad
// (obtuse) triangle is left or a limit is hit. A pass visits every bad
// triangle, worst first, and applies the pass's operator to it.
#pragma once
#include <array>
#include <chrono>
#include <functional>
#include <memory>

#include <tbb/global_control.h>
#include <tbb/info.h>
#include <tbb/task_arena.h>

#include "engine/effort_ladder.h"
#include "engine/failure_history.h"
#include "engine/patch_selection.h"
#include "engine/remesh_options.h"
#include "engine/schedule.h"
#include "kernels/operator.h"
#include "mesh/corner_mesh.h"
#include "mesh/flat_mesh.h"
#include "surface/surface_index.h"

namespace ninety {

// Where a pass is, between two chunks of its candidates (see on_progress).
struct PassProgress {
  int operator_pass = 1;               // the pass's number, from 1 (as on_pass's state counts it)
  Operator op = Operator::Relocation;  // the pass's operator (with a chooser, per triangle)
  int sweep = 0;                        // 0 for the first sweep over the bad triangles
  int64_t attempts = 0, successes = 0;  // so far in this pass, all sweeps
  int64_t waiting = 0;                  // candidates of this sweep not yet attempted
};

// One sweep of the first pass's centroid smoothing (see on_smoothing).
struct SmoothingProgress {
  int sweep = 0;             // from 0
  // Vertices on a bad triangle in this sweep (repeats known to fail
  // included), and those of them that moved.
  int64_t tried = 0, moved = 0;
  int64_t obtuse = 0;        // bad triangles left after it
};

// The topological clean-up that opens the first pass, before its
// smoothing sweeps (see on_cleanup).
struct CleanupProgress {
  int64_t slivers = 0, collapsed = 0;  // short edges tried, and collapsed
  int64_t rigid = 0, flipped = 0;      // rigid vertices tried, and flipped
  int64_t obtuse = 0;                  // bad triangles left after it
};

struct PassResult {
  Operator op = Operator::Relocation;
  int64_t obtuse_before = 0, obtuse_after = 0;
  OperatorCounters counters;
  std::array<OperatorCounters, kOperatorCount> by_operator{};  // the same, split by operator
  // Attempts that went on to the costly escapes (RemeshOptions::escapes_every_sweep),
  // in the pass's first sweep and in its later ones.
  int64_t escape_runs_first_sweep = 0, escape_runs_later_sweeps = 0;
};

// Angle statistics of a mesh's live triangles (in parallel, deterministic).
QualitySummary summarize(const CornerMesh& mesh, double max_angle);
// The slots of the live triangles with an angle above max_angle, in order.
std::vector<int32_t> bad_face_slots(const CornerMesh& mesh, double max_angle);

class Remesher {
 public:
  // `input` must already be validated (an oriented manifold, no zero-area
  // face). Taken by value and reordered in place: a caller done with its
  // mesh moves it in, and a huge mesh is not held twice.
  Remesher(FlatMesh input, const RemeshOptions& options);
  // The same, where the input vertices with pinned[i] != 0 stay where they
  // are and stay in the mesh (the seams and split vertices of a repaired
  // mesh, see quality/mesh_repair.h); `pinned` has one entry per input
  // vertex, or none.
  Remesher(FlatMesh input, const RemeshOptions& options, const std::vector<uint8_t>& pinned);

  // One pass of `op` over every current bad triangle; with a chooser, of
  // the operator it picks per triangle.
  PassResult run_pass(Operator op, PatchChooser* chooser = nullptr);
  // Passes until done or a limit; fills the report.
  RemeshReport run(Schedule& schedule);
  // Called after every pass (progress display, invariant checks in tests).
  std::function<void(const PassResult&, const ScheduleState&)> on_pass;
  // Called within a pass after each chunk of candidates (up to 2^18 of
  // them; a huge mesh's first pass takes minutes), at a serial point.
  std::function<void(const PassProgress&)> on_progress;
  // Called after each sweep of the centroid smoothing that opens the first
  // pass, at a serial point.
  std::function<void(const SmoothingProgress&)> on_smoothing;
  // Called once after the clean-up before the smoothing, at a serial point.
  std::function<void(const CleanupProgress&)> on_cleanup;
  // Polled between triangles: true stops the run at the next safe point.
  std::function<bool()> should_stop;

  // The working mesh and the surface index hold the input spatially
  // reordered (see mesh/spatial_reorder.h): their slots are not the input's
  // indices. result() lists what is left of the input in the input's order.
  const CornerMesh& mesh() const { return mesh_; }
  const SurfaceIndex& surface() const { return *surface_; }
  const AngleBounds& bounds() const { return bounds_; }
  // The mesh now: the vertices and faces in the slots of input vertices and
  // faces first, in the input's order, then the new ones. An input that
  // needed no change comes back as it was, less its isolated vertices.
  FlatMesh result() const { return mesh_.to_flat(&input_order_); }
  // Per input vertex, its index in result(), or -1 where the run removed it
  // (or it was isolated).
  std::vector<int32_t> result_index_of_input_vertices() const;
  // A full scan; the passes keep the bad set instead (bad_faces_).
  int64_t count_bad() const;
  // The bad triangles as the passes track them (equal to count_bad()).
  int64_t tracked_bad() const { return static_cast<int64_t>(bad_faces_.size()); }
  ScheduleState& state() { return state_; }
  // The effort an attempt on bad triangle t gets now: the round's, or more
  // when t has failed many attempts itself (RemeshOptions::failures_per_effort).
  // Past the top effort it stays at the top for as many levels as the climb
  // took, then starts again from 0.
  int effort_for(int32_t t) const;
  const FailureHistory& failure_history() const { return history_; }

 private:
  bool out_of_time() const;
  // The sampler budget, relaxations and escapes of an attempt at `effort`
  // (engine/effort_ladder.h).
  EffortPlan plan_for(int effort) const { return effort_plan(effort, options_, bounds_, surface_.get()); }
  PassResult run_pass_here(Operator op, PatchChooser* chooser);
  // The steps of a pass (remesher.cpp), on a Pass: its candidates and the
  // scratch of the chunk, radius group and color class it is at.
  struct Pass;
  // The pass's candidates (the bad set, worst first) and its fixed parts.
  Pass start_pass(Operator op, PatchChooser* chooser);
  // True, and stopped_ set, past the time limit or when should_stop says so.
  bool stop_requested();
  // The next chunk of pending candidates still bad, with their operators,
  // efforts and patch radii, in by_rings by radius; false when none is left.
  bool take_chunk(Pass& pass);
  // The group of by_rings from `first` on with its patch radius (those an
  // earlier group left bad); returns where the next group starts.
  std::size_t take_radius_group(Pass& pass, std::size_t first);
  // Colors the group and runs it class by class; what waits goes to later.
  void run_radius_group(Pass& pass);
  void color_group(Pass& pass);
  // The class's members whose patches no earlier class edited; the others
  // are deferred.
  void take_class(Pass& pass, int32_t color);
  // Trims the class to the vertex budget; false when nothing may run.
  bool keep_within_budget(Pass& pass);
  int64_t budget_left(const Pass& pass, Operator o) const;
  // The class's attempts, in parallel: each writes only its outcome.
  void attempt_class(Pass& pass);
  // The outcomes applied to the mesh and counters, in patch order.
  void settle_class(Pass& pass);
  // Refreshes the bad set after a sweep; true, with the next candidates
  // pending, when the pass sweeps again.
  bool start_next_sweep(Pass& pass, const OperatorCounters& at_start);
  // Before the first pass's operator: sweeps of centroid smoothing
  // (kernels/centroid_smoothing.h) over the vertices of the bad triangles,
  // each sweep color by color of a VertexBlockColoring, a color's blocks
  // in parallel.
  void smooth_bad_neighbourhoods();
  // Its opening clean-up (engine/rigid_cleanup.cpp), each step on the mesh
  // near the bad triangles (`on_bad`: per vertex slot, on a bad triangle),
  // one vertex or edge after the other in slot order: the short edges of
  // slivers collapsed (kernels/short_edge_collapse.h), then rigid vertices
  // given a neighbour (kernels/valence_raising_flip.h). Each adds the
  // vertices it changed to `changed` and returns the number of its moves.
  int64_t collapse_slivers(const std::vector<uint8_t>& on_bad, std::vector<int32_t>& changed, int64_t& tried);
  int64_t flip_rigid_vertices(const std::vector<uint8_t>& on_bad, std::vector<int32_t>& changed, int64_t& tried);
  // bad_faces_ after a sweep: the old set and the faces around touched_;
  // `touched_bad` (when given) gets the bad ones among the latter.
  void refresh_bad_faces(std::vector<int32_t>* touched_bad = nullptr);
  // Adds the patch's vertices to touched_, each vertex once.
  void mark_touched(const int32_t* begin, const int32_t* end);
  RemeshReport run_here(Schedule& schedule);

  RemeshOptions options_;
  std::unique_ptr<SurfaceIndex> surface_;
  CornerMesh mesh_;
  CornerMesh::SlotOrder input_order_;  // the slot of each input vertex and face
  BoundaryTrack boundary_;
  AngleBounds bounds_;
  ScheduleState state_;
  RemeshReport report_;
  std::chrono::steady_clock::time_point start_;
  bool stopped_ = false;
  bool smoothed_ = false;  // smooth_bad_neighbourhoods has run
  PatchColoring coloring_;
  std::vector<uint32_t> dirty_;  // vertex slots touched by this coloring's edits
  uint32_t dirty_generation_ = 0;
  std::vector<int32_t> bad_faces_;  // every bad triangle, by slot
  std::vector<int32_t> touched_;    // vertices this sweep may have moved, each once
  std::vector<uint8_t> vertex_marked_;  // 1 for the vertices in touched_
  std::vector<uint8_t> face_seen_;  // scratch of refresh_bad_faces
  FailureHistory history_;          // failed attempts per bad triangle
  std::unique_ptr<tbb::global_control> parallelism_;
  std::unique_ptr<tbb::task_arena> arena_;
};

}  // namespace ninety
