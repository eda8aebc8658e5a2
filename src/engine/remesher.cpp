// The pass driver (see remesher.h).
#include "engine/remesher.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "kernels/random_stream.h"

namespace ninety {

namespace {
constexpr double kDegree = 3.14159265358979323846 / 180.0;

Vec3 corner_position(const CornerMesh& mesh, int32_t c) { return position(mesh, mesh.V[c]); }

// The largest cosine... here the smallest cosine of a triangle's angles (its largest angle).
double smallest_cosine(const CornerMesh& mesh, int32_t t) {
  double worst = 1.0;
  for (int k = 0; k < 3; ++k) {
    const int32_t c = 3 * t + k;
    Vec3 p = corner_position(mesh, c);
    Vec3 u = corner_position(mesh, CornerMesh::next(c)) - p, v = corner_position(mesh, CornerMesh::prev(c)) - p;
    worst = std::min(worst, dot(u, v) / std::sqrt(norm2(u) * norm2(v)));
  }
  return worst;
}
}  // namespace

QualitySummary summarize(const CornerMesh& mesh, double max_angle) {
  QualitySummary s;
  s.vertices = mesh.live_vertices();
  s.faces = mesh.live_faces();
  s.min_angle = 180;
  s.max_angle = 0;
  const double cos_max = cos_degrees(max_angle);
  for (int32_t t = 0; t < mesh.face_slots(); ++t) {
    if (!mesh.face_alive(t)) continue;
    Vec3 a = corner_position(mesh, 3 * t), b = corner_position(mesh, 3 * t + 1), c = corner_position(mesh, 3 * t + 2);
    double ang[3];
    triangle_angles(a, b, c, ang);
    s.min_angle = std::min({s.min_angle, ang[0], ang[1], ang[2]});
    s.max_angle = std::max({s.max_angle, ang[0], ang[1], ang[2]});
    if (is_bad_triangle(a, b, c, cos_max)) ++s.obtuse;
  }
  return s;
}

Remesher::Remesher(const FlatMesh& input, const RemeshOptions& options)
    : options_(options), surface_(new SurfaceIndex(input)), mesh_(CornerMesh::from_flat(input)) {
  start_ = std::chrono::steady_clock::now();
  boundary_.init(mesh_, *surface_);
  report_.in = summarize(mesh_, options_.max_angle);
  bounds_.max_angle = options_.max_angle;
  bounds_.min_angle = options_.min_angle >= 0 ? options_.min_angle : report_.in.min_angle;
  bounds_.finalize();
  report_.min_angle_bound = bounds_.min_angle;
  report_.max_angle_bound = bounds_.max_angle;
  state_.obtuse = state_.obtuse_initial = report_.in.obtuse;
  state_.vertices = report_.in.vertices;
}

int64_t Remesher::count_bad() const {
  int64_t n = 0;
  for (int32_t t = 0; t < mesh_.face_slots(); ++t)
    if (mesh_.face_alive(t) && smallest_cosine(mesh_, t) < cos_degrees(bounds_.max_angle)) ++n;
  return n;
}

bool Remesher::out_of_time() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count() > options_.time_limit;
}

PassResult Remesher::run_pass(Operator op) {
  PassResult result;
  result.op = op;
  const double cos_bad = cos_degrees(bounds_.max_angle);
  // Worst first; ties by slot, so the order is the same on every run.
  std::vector<std::pair<double, int32_t>> bad;
  for (int32_t t = 0; t < mesh_.face_slots(); ++t) {
    if (!mesh_.face_alive(t)) continue;
    double c = smallest_cosine(mesh_, t);
    if (c < cos_bad) bad.emplace_back(c, t);
  }
  std::sort(bad.begin(), bad.end());
  result.obtuse_before = static_cast<int64_t>(bad.size());

  // More effort for the few survivors when rounds stop making progress.
  SamplerOptions sampler = options_.sampler;
  const int boost = std::min(state_.effort, 3);
  sampler.darts <<= boost;
  sampler.levels += boost;
  sampler.successes += boost;
  const bool relax = state_.effort >= options_.stuck_rounds_before_relaxing;

  // Stuck triangles sit on sharp features more often than not: allow the new
  // triangles to turn further from the removed ones (never a flip).
  AngleBounds bounds = bounds_;
  if (state_.effort >= 3) {
    bounds.fold_angle = 65.0;
    bounds.crease_angle = 75.0;
    bounds.finalize();
  }
  OperatorContext ctx{mesh_, *surface_, boundary_, bounds, sampler, AcceptMode::Strict, state_.effort >= 1, 0};
  const uint64_t pass_key = static_cast<uint64_t>(state_.operator_pass);
  // Keep the vertex count near the input's: a remesher that halves or
  // doubles the mesh has changed the user's resolution.
  const bool removes = op == Operator::Ejection || op == Operator::AttractorEjection;
  const bool adds = op == Operator::Injection || op == Operator::RepellerInjection;
  const double v_in = static_cast<double>(report_.in.vertices);
  auto within_budget = [&] {
    const double v = mesh_.live_vertices();
    if (removes) return v - 1 >= (1.0 - options_.vertex_budget) * v_in;
    if (adds) return v + 1 <= (1.0 + options_.vertex_budget) * v_in;
    return true;
  };
  std::size_t visited = 0;
  for (const auto& [c, t] : bad) {
    if ((++visited & 255) == 0 && (out_of_time() || (should_stop && should_stop()))) {
      stopped_ = true;
      break;
    }
    if (!mesh_.face_alive(t) || smallest_cosine(mesh_, t) >= cos_bad) continue;
    if (!within_budget()) break;
    RandomStream rng(options_.seed, pass_key, static_cast<uint64_t>(t), static_cast<uint64_t>(op));
    ++result.counters.attempts;
    ctx.mode = AcceptMode::Strict;
    bool ok = apply_operator(op, ctx, t, rng);
    if (!ok && relax && mesh_.face_alive(t) && smallest_cosine(mesh_, t) < cos_bad) {
      ctx.mode = AcceptMode::Improving;
      ok = apply_operator(op, ctx, t, rng);
    }
    // Still stuck after several fruitless rounds: change the neighbourhood
    // without making anything worse, so the next passes see a new problem.
    if (!ok && state_.effort >= options_.stuck_rounds_before_shaking && mesh_.face_alive(t)) {
      ctx.mode = AcceptMode::Strict;
      shake_neighbourhood(ctx, t, rng);
      ok = mesh_.face_alive(t) && smallest_cosine(mesh_, t) >= cos_bad;
    }
    if (ok) ++result.counters.successes;
  }
  report_.darts += ctx.darts;
  result.obtuse_after = count_bad();
  auto& total = state_.counters[static_cast<int>(op)];
  total.attempts += result.counters.attempts;
  total.successes += result.counters.successes;
  return result;
}

RemeshReport Remesher::run(Schedule& schedule) {
  int64_t obtuse_at_round_start = state_.obtuse;
  report_.stop_reason = "non-obtuse";
  while (state_.obtuse > 0) {
    if (state_.operator_pass >= options_.max_passes * kOperatorCount) {
      report_.stop_reason = "max-passes";
      break;
    }
    if (out_of_time()) {
      report_.stop_reason = "time-limit";
      break;
    }
    if (should_stop && should_stop()) {
      report_.stop_reason = "interrupted";
      break;
    }
    const Operator op = schedule.next(state_);
    PassResult pass = run_pass(op);
    state_.obtuse = pass.obtuse_after;
    state_.vertices = mesh_.live_vertices();
    ++state_.operator_pass;
    if (on_pass) on_pass(pass, state_);
    if (stopped_) {
      report_.stop_reason = out_of_time() ? "time-limit" : "interrupted";
      break;
    }
    if (state_.operator_pass % kOperatorCount == 0) {
      state_.effort = state_.obtuse < obtuse_at_round_start ? std::max(0, state_.effort - 1) : state_.effort + 1;
      obtuse_at_round_start = state_.obtuse;
    }
  }
  report_.operator_passes = state_.operator_pass;
  report_.passes = (state_.operator_pass + kOperatorCount - 1) / kOperatorCount;
  report_.operators = state_.counters;
  report_.out = summarize(mesh_, options_.max_angle);
  report_.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  return report_;
}

}  // namespace ninety
