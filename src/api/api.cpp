// The public API (include/ninety/ninety.h) over the engine: converts the
// libigl-style row-major arrays to FlatMesh and back, checks options with the
// command line's ranges, repairs the input (quality/mesh_repair.h; validate_mesh with strict), runs the
// Remesher, and turns the engine's exceptions into ninety::Error.
#include "ninety/ninety.h"

#include <cmath>
#include <cstdio>
#include <memory>
#include <new>
#include <string>
#include <utility>

#include "engine/remesher.h"
#include "engine/schedule.h"
#include "io/read_mesh.h"
#include "io/write_mesh.h"
#include "mesh/flat_mesh.h"
#include "mesh/input_error.h"
#include "quality/contract_check.h"
#include "quality/mesh_stats.h"
#include "quality/mesh_repair.h"
#include "quality/mesh_validation.h"
#include "rl/schedule_factory.h"

#ifndef NINETY_VERSION_STRING
#define NINETY_VERSION_STRING "0.1.0"
#endif

namespace ninety {
namespace {

constexpr const char* kSource = "input mesh";

// Runs `f`, rethrowing what the engine throws as Error.
template <typename F>
auto translate_errors(F&& f) -> decltype(f()) {
  try {
    return f();
  } catch (const Error&) {
    throw;
  } catch (const std::bad_alloc&) {
    throw;
  } catch (const InputError& e) {
    throw Error(e.what());
  } catch (const std::invalid_argument& e) {
    throw Error(e.what());
  } catch (const std::exception& e) {
    throw Error(std::string("internal error: ") + e.what());
  }
}

FlatMesh to_flat(const double* V, std::size_t nv, const std::int32_t* F, std::size_t nf) {
  if ((nv > 0 && V == nullptr) || (nf > 0 && F == nullptr)) throw Error("null vertex or face array with a nonzero count");
  if (nv > static_cast<std::size_t>(INT32_MAX)) throw Error("too many vertices for int32 indices");
  FlatMesh mesh;
  mesh.x.resize(nv);
  mesh.y.resize(nv);
  mesh.z.resize(nv);
  for (std::size_t i = 0; i < nv; ++i) {
    mesh.x[i] = V[3 * i];
    mesh.y[i] = V[3 * i + 1];
    mesh.z[i] = V[3 * i + 2];
  }
  if (nf > 0) mesh.faces.assign(F, F + 3 * nf);
  return mesh;
}

void check_shape(const std::vector<double>& V, const std::vector<std::int32_t>& F) {
  if (V.size() % 3 != 0)
    throw Error("V has " + std::to_string(V.size()) + " values, not a multiple of 3 (n x 3 row-major)");
  if (F.size() % 3 != 0)
    throw Error("F has " + std::to_string(F.size()) + " values, not a multiple of 3 (m x 3 row-major)");
}

void from_flat(const FlatMesh& mesh, std::vector<double>& V, std::vector<std::int32_t>& F) {
  const std::size_t nv = mesh.num_vertices();
  V.resize(3 * nv);
  for (std::size_t i = 0; i < nv; ++i) {
    V[3 * i] = mesh.x[i];
    V[3 * i + 1] = mesh.y[i];
    V[3 * i + 2] = mesh.z[i];
  }
  F = mesh.faces;
}

std::string number(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.17g", v);
  return buffer;
}

void check_range(const char* name, double value, double lo, double hi) {
  if (!(value >= lo && value <= hi))  // also refuses NaN
    throw Error(std::string("option ") + name + ": " + number(value) + " is out of range [" + number(lo) + ", " +
                number(hi) + "]");
}

RemeshOptions engine_options(const Options& o) {
  check_range("max_angle", o.max_angle, 60.0, 179.0);
  if (std::isnan(o.min_angle) || o.min_angle >= 0) check_range("min_angle", o.min_angle, 0.0, 59.0);
  check_range("max_passes", o.max_passes, 1, 1000000);
  check_range("time_limit", o.time_limit, 0.0, 1e9);
  check_range("threads", o.threads, 0, 4096);
  check_range("darts", o.darts, 1, 100000);
  check_range("relax_after", o.relax_after, 0, 1000);
  check_range("failures_per_effort", o.failures_per_effort, 0, 1000000);
  check_range("smoothing_sweeps", o.smoothing_sweeps, 0, 1000);
  check_range("sliver_degrees", o.sliver_degrees, 0.0, 30.0);
  check_range("feature_angle", o.feature_angle, 0.0, 180.0);
  check_range("vertex_budget", o.vertex_budget, 0.0, 1.0);
  if (o.schedule != "hybrid" && o.schedule != "fixed" && o.schedule != "random" && o.schedule != "learned")
    throw Error("option schedule: unknown schedule '" + o.schedule + "' (use hybrid, fixed, random or learned)");
  RemeshOptions r;
  r.max_angle = o.max_angle;
  r.min_angle = o.min_angle >= 0 ? o.min_angle : -1.0;
  r.seed = o.seed;
  r.max_passes = o.max_passes;
  r.time_limit = o.time_limit;
  r.threads = o.threads;
  r.quiet = true;
  r.sampler.darts = o.darts;
  r.stuck_rounds_before_relaxing = o.relax_after;
  r.failures_per_effort = o.failures_per_effort;
  r.smoothing_sweeps = o.smoothing_sweeps;
  r.sliver_degrees = o.sliver_degrees;
  r.feature_angle = o.feature_angle;
  r.vertex_budget = o.vertex_budget;
  return r;
}

Quality quality(const QualitySummary& q) {
  Quality out;
  out.vertices = q.vertices;
  out.faces = q.faces;
  out.obtuse = q.obtuse;
  out.min_angle = q.min_angle;
  out.max_angle = q.max_angle;
  return out;
}

Report report(const RemeshReport& r) {
  Report out;
  out.in = quality(r.in);
  out.out = quality(r.out);
  out.passes = r.passes;
  out.operator_passes = r.operator_passes;
  out.seconds = r.seconds;
  out.min_angle_bound = r.min_angle_bound;
  out.max_angle_bound = r.max_angle_bound;
  out.stop_reason = r.stop_reason;
  for (int i = 0; i < kOperatorCount; ++i)
    out.operators.push_back({operator_name(static_cast<Operator>(i)), r.operators[static_cast<std::size_t>(i)].attempts,
                             r.operators[static_cast<std::size_t>(i)].successes});
  out.darts = r.darts;
  out.smoothing_moves = r.smoothing_moves;
  out.sliver_collapses = r.sliver_collapses;
  out.rigid_flips = r.rigid_flips;
  out.feature_edges = r.feature_edges;
  out.feature_vertices = r.feature_vertices;
  return out;
}

Report run(FlatMesh input, const Options& options, std::vector<double>& V_out,
           std::vector<std::int32_t>& F_out) {
  const RemeshOptions opt = engine_options(options);
  if (options.strict) validate_mesh(input, kSource);
  RemeshOptions repaired_opt = opt;
  RepairedMesh repaired = repair_mesh(std::move(input), kSource);
  if (repaired_opt.min_angle < 0 && repaired.counts.any()) repaired_opt.min_angle = repaired.min_angle;
  const std::unique_ptr<Schedule> schedule = rl::make_schedule(options.schedule, opt.seed, opt.vertex_budget);
  Remesher remesher(std::move(repaired.mesh), repaired_opt, repaired.pinned);
  if (options.on_pass)
    remesher.on_pass = [&](const PassResult& pass, const ScheduleState& state) {
      PassInfo info;
      info.operator_pass = state.operator_pass;
      info.op = operator_name(pass.op);
      info.obtuse_before = pass.obtuse_before;
      info.obtuse_after = pass.obtuse_after;
      info.attempts = pass.counters.attempts;
      info.successes = pass.counters.successes;
      options.on_pass(info);
    };
  if (options.on_progress)
    remesher.on_progress = [&](const PassProgress& p) {
      ProgressInfo info;
      info.operator_pass = p.operator_pass;
      info.op = operator_name(p.op);
      info.sweep = p.sweep;
      info.attempts = p.attempts;
      info.successes = p.successes;
      info.waiting = p.waiting;
      options.on_progress(info);
    };
  if (options.should_stop) remesher.should_stop = options.should_stop;
  RemeshReport r = remesher.run(*schedule);
  const FlatMesh welded = weld_repaired(remesher.result(), remesher.result_index_of_input_vertices(), repaired);
  // A split vertex's copies are one vertex in the result, as in the input.
  r.in.vertices -= repaired.counts.vertex_copies;
  r.out.vertices = static_cast<int64_t>(welded.num_vertices());
  from_flat(welded, V_out, F_out);
  Report out = report(r);
  for (const auto& [name, count] : repair_counts_by_name(repaired.counts)) out.repairs[name] = count;
  return out;
}

Stats stats_of(const MeshStats& s) {
  Stats out;
  out.vertices = s.vertices;
  out.faces = s.faces;
  out.isolated_vertices = s.isolated_vertices;
  out.edges = s.edges;
  out.obtuse = s.obtuse;
  out.boundary_edges = s.boundary_edges;
  out.non_manifold_edges = s.non_manifold_edges;
  out.inconsistent_edges = s.inconsistent_edges;
  out.non_manifold_vertices = s.non_manifold_vertices;
  out.components = s.components;
  out.boundary_loops = s.boundary_loops;
  out.euler_characteristic = s.euler_characteristic;
  out.genus = s.genus;
  out.min_angle = s.min_angle;
  out.max_angle = s.max_angle;
  out.max_angle_limit = s.max_angle_limit;
  out.obtuse_percent = s.obtuse_percent;
  for (std::size_t i = 0; i < out.angle_histogram.size() && i < s.angle_histogram.size(); ++i)
    out.angle_histogram[i] = s.angle_histogram[i];
  out.bbox_diagonal = s.bbox_diagonal;
  return out;
}

}  // namespace

std::string version() { return NINETY_VERSION_STRING; }

Report remesh(const double* V_in, std::size_t nv, const std::int32_t* F_in, std::size_t nf,
              std::vector<double>& V_out, std::vector<std::int32_t>& F_out, const Options& options) {
  return translate_errors([&] {
    return run(to_flat(V_in, nv, F_in, nf), options, V_out, F_out);
  });
}

Report remesh(const std::vector<double>& V_in, const std::vector<std::int32_t>& F_in, std::vector<double>& V_out,
              std::vector<std::int32_t>& F_out, const Options& options) {
  check_shape(V_in, F_in);
  if (&V_in == &V_out || &F_in == &F_out) throw Error("remesh: the output arrays must not be the input arrays");
  return remesh(V_in.data(), V_in.size() / 3, F_in.data(), F_in.size() / 3, V_out, F_out, options);
}

Report remesh(std::vector<double>& V, std::vector<std::int32_t>& F, const Options& options) {
  check_shape(V, F);
  std::vector<double> V_out;
  std::vector<std::int32_t> F_out;
  Report r = remesh(V.data(), V.size() / 3, F.data(), F.size() / 3, V_out, F_out, options);
  V = std::move(V_out);
  F = std::move(F_out);
  return r;
}

Stats stats(const double* V, std::size_t nv, const std::int32_t* F, std::size_t nf, double max_angle) {
  return translate_errors([&] { return stats_of(compute_stats(to_flat(V, nv, F, nf), max_angle)); });
}

Stats stats(const std::vector<double>& V, const std::vector<std::int32_t>& F, double max_angle) {
  check_shape(V, F);
  return stats(V.data(), V.size() / 3, F.data(), F.size() / 3, max_angle);
}

void validate(const double* V, std::size_t nv, const std::int32_t* F, std::size_t nf) {
  translate_errors([&] { validate_mesh(to_flat(V, nv, F, nf), kSource); });
}

void validate(const std::vector<double>& V, const std::vector<std::int32_t>& F) {
  check_shape(V, F);
  validate(V.data(), V.size() / 3, F.data(), F.size() / 3);
}

Contract check(const std::vector<double>& V_in, const std::vector<std::int32_t>& F_in,
               const std::vector<double>& V_out, const std::vector<std::int32_t>& F_out, double max_angle,
               double min_angle) {
  check_shape(V_in, F_in);
  check_shape(V_out, F_out);
  return translate_errors([&] {
    ContractBounds bounds;
    bounds.max_angle = max_angle;
    bounds.min_angle = min_angle;
    const ContractCheck c = check_contract(to_flat(V_in.data(), V_in.size() / 3, F_in.data(), F_in.size() / 3),
                                           to_flat(V_out.data(), V_out.size() / 3, F_out.data(), F_out.size() / 3),
                                           bounds);
    Contract out;
    out.ok = c.ok;
    out.violations = c.violations;
    out.min_angle = c.min_angle;
    out.max_angle = c.max_angle;
    out.above_max = c.above_max;
    out.below_min = c.below_min;
    out.max_distance = c.max_distance;
    out.vertex_ratio = c.vertex_ratio;
    return out;
  });
}

void read_mesh(const std::string& path, std::vector<double>& V, std::vector<std::int32_t>& F) {
  translate_errors([&] { from_flat(ninety::read_mesh(path), V, F); });
}

void write_mesh(const std::string& path, const std::vector<double>& V, const std::vector<std::int32_t>& F) {
  check_shape(V, F);
  translate_errors([&] { ninety::write_mesh(path, to_flat(V.data(), V.size() / 3, F.data(), F.size() / 3)); });
}

}  // namespace ninety
