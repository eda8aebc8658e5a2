// The pass driver (see remesher.h).
#include "engine/remesher.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "kernels/random_stream.h"
#include "mesh/slot_allocator.h"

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
  // More threads than cores is allowed (oversubscribed), e.g. to show that
  // the result does not depend on the thread count.
  if (options_.threads > tbb::info::default_concurrency())
    parallelism_ = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism,
                                                          static_cast<std::size_t>(options_.threads));
  arena_ = options_.threads > 0 ? std::make_unique<tbb::task_arena>(options_.threads)
                                : std::make_unique<tbb::task_arena>();
  boundary_.init(mesh_, *surface_);
  report_.in = summarize(mesh_, options_.max_angle);
  bounds_.max_angle = options_.max_angle;
  bounds_.min_angle = options_.min_angle >= 0 ? options_.min_angle : report_.in.min_angle;
  bounds_.finalize();
  report_.min_angle_bound = bounds_.min_angle;
  report_.max_angle_bound = bounds_.max_angle;
  state_.obtuse = state_.obtuse_initial = report_.in.obtuse;
  const double cos_bad = cos_degrees(bounds_.max_angle);
  for (int32_t t = 0; t < mesh_.face_slots(); ++t)
    if (mesh_.face_alive(t) && smallest_cosine(mesh_, t) < cos_bad) bad_faces_.push_back(t);
  state_.vertices = report_.in.vertices;
}

int64_t Remesher::count_bad() const {
  int64_t n = 0;
  for (int32_t t = 0; t < mesh_.face_slots(); ++t)
    if (mesh_.face_alive(t) && smallest_cosine(mesh_, t) < cos_degrees(bounds_.max_angle)) ++n;
  return n;
}

void Remesher::refresh_bad_faces() {
  // Only a triangle with a moved vertex, or a new one, can have changed
  // status: those are the triangles around the touched vertices.
  const double cos_bad = cos_degrees(bounds_.max_angle);
  if (face_seen_.size() < static_cast<std::size_t>(mesh_.face_slots())) face_seen_.resize(mesh_.face_slots(), 0);
  std::vector<int32_t> candidates;
  candidates.reserve(bad_faces_.size() + touched_.size());
  auto consider = [&](int32_t t) {
    if (face_seen_[t]) return;
    face_seen_[t] = 1;
    candidates.push_back(t);
  };
  for (int32_t t : bad_faces_) consider(t);
  std::vector<int32_t> corners;
  for (int32_t v : touched_) {
    if (v >= mesh_.vertex_slots() || !mesh_.vertex_alive(v)) continue;
    mesh_.corners_around(v, corners);
    for (int32_t c : corners) consider(CornerMesh::face_of(c));
  }
  touched_.clear();
  bad_faces_.clear();
  for (int32_t t : candidates) {
    face_seen_[t] = 0;
    if (mesh_.face_alive(t) && smallest_cosine(mesh_, t) < cos_bad) bad_faces_.push_back(t);
  }
  std::sort(bad_faces_.begin(), bad_faces_.end());
}

bool Remesher::out_of_time() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count() > options_.time_limit;
}

int patch_rings(Operator op, bool wide, int shake_rings) {
  // Two patches may run together when no vertex one writes (or of a triangle
  // it writes) is within reach of what the other reads: graph distance above
  // write reach + read reach. Disjoint balls of radius r guarantee a
  // distance of 2r + 1, so r = ceil((write + read) / 2):
  //   relocation writes the vertex (0) and reads its star's stars (2): r = 1;
  //   ejection and injection write triangles out to ring 2 and read ring 2: r = 2;
  //   attractor and repeller pulls add a ring to both: r = 3;
  //   wider voids add one more; shaking ring s writes ring s and reads ring
  //   s + 2, so it needs s + 1.
  int rings = 1;
  if (op == Operator::Ejection || op == Operator::Injection) rings = 2;
  if (op == Operator::AttractorEjection || op == Operator::RepellerInjection) rings = 3;
  if (wide) ++rings;
  if (shake_rings > 0) rings = std::max(rings, shake_rings + 1);
  return rings;
}

PassResult Remesher::run_pass(Operator op) {
  PassResult result;
  arena_->execute([&] { result = run_pass_here(op); });
  return result;
}

PassResult Remesher::run_pass_here(Operator op) {
  PassResult result;
  result.op = op;
  const double cos_bad = cos_degrees(bounds_.max_angle);
  // Worst first; ties by slot, so the order is the same on every run. The
  // bad set is kept between passes (see refresh_bad_faces), so a pass costs
  // what its candidates cost, not a scan of the whole mesh.
  std::vector<std::pair<double, int32_t>> bad;
  bad.reserve(bad_faces_.size());
  for (int32_t t : bad_faces_) {
    if (!mesh_.face_alive(t)) continue;
    const double c = smallest_cosine(mesh_, t);
    if (c < cos_bad) bad.emplace_back(c, t);
  }
  std::sort(bad.begin(), bad.end());
  result.obtuse_before = static_cast<int64_t>(bad.size());
  touched_.clear();

  // More effort for the few survivors when rounds stop making progress.
  SamplerOptions sampler = options_.sampler;
  const int boost = std::min(state_.effort, 3);
  sampler.darts <<= boost;
  sampler.levels += boost;
  sampler.successes += boost;
  const bool flip = state_.effort >= options_.stuck_rounds_before_flipping;
  const bool relax = state_.effort >= options_.stuck_rounds_before_relaxing;
  const bool shake = state_.effort >= options_.stuck_rounds_before_shaking;
  // The longer a triangle resists, the wider the shaken neighbourhood.
  const int shake_rings = state_.effort >= options_.stuck_rounds_before_shaking + 3 ? 2 : 1;
  const bool wide = state_.effort >= 1;

  // Stuck triangles sit on sharp features more often than not: allow the new
  // triangles to turn further from the removed ones (never a flip).
  AngleBounds bounds = bounds_;
  if (state_.effort >= 3) {
    bounds.fold_angle = state_.effort >= 8 ? 80.0 : 65.0;
    bounds.crease_angle = state_.effort >= 8 ? 85.0 : 75.0;
    bounds.finalize();
  }
  const uint64_t pass_key = static_cast<uint64_t>(state_.operator_pass);
  // Keep the vertex count near the input's: a remesher that halves or
  // doubles the mesh has changed the user's resolution.
  const bool removes = op == Operator::Ejection || op == Operator::AttractorEjection;
  const bool adds = op == Operator::Injection || op == Operator::RepellerInjection;
  const double v_in = static_cast<double>(report_.in.vertices);
  auto budget = [&]() -> int64_t {
    const double v = mesh_.live_vertices();
    if (removes) return static_cast<int64_t>(std::floor(v - (1.0 - options_.vertex_budget) * v_in));
    if (adds) return static_cast<int64_t>(std::floor((1.0 + options_.vertex_budget) * v_in - v));
    return std::numeric_limits<int64_t>::max();
  };

  // Color classes of disjoint patches, run class by class, each class in
  // parallel. Candidates are colored in chunks (bounded memory); a candidate
  // whose patch an earlier class's topology edit touched waits for the next
  // coloring, as does one left without a color.
  // A flip-then-relocate writes triangles out to ring 2 and reads ring 3.
  const int rings = std::max(patch_rings(op, wide, shake ? shake_rings : 0), flip ? 3 : 0);
  constexpr std::size_t kChunk = 1 << 18;
  std::vector<int32_t> pending;
  pending.reserve(bad.size());
  for (const auto& entry : bad) pending.push_back(entry.second);
  std::vector<int32_t> chunk, later, members;
  struct Outcome {
    uint8_t ok = 0, edited = 0, changed = 0;
    int64_t darts = 0;
    std::vector<int32_t> spare_faces, spare_vertices;
    int32_t face_change = 0, vertex_change = 0;
  };
  std::vector<Outcome> outcomes;
  if (dirty_.size() < static_cast<std::size_t>(mesh_.vertex_slots())) dirty_.resize(mesh_.vertex_slots(), 0);
  bool budget_spent = false;
  while (!pending.empty() && !budget_spent) {
    if (out_of_time() || (should_stop && should_stop())) {
      stopped_ = true;
      break;
    }
    // The next chunk, in priority order, of candidates that are still bad.
    chunk.clear();
    later.clear();
    std::size_t next = 0;
    for (; next < pending.size() && chunk.size() < kChunk; ++next) {
      const int32_t t = pending[next];
      if (mesh_.face_alive(t) && smallest_cosine(mesh_, t) < cos_bad) chunk.push_back(t);
    }
    if (chunk.empty()) break;
    coloring_.build(mesh_, chunk, rings);
    std::vector<uint8_t> deferred(chunk.size(), 0);
    if (++dirty_generation_ == 0) {
      std::fill(dirty_.begin(), dirty_.end(), 0);
      dirty_generation_ = 1;
    }
    for (int32_t color = 0; color < coloring_.colors() && !budget_spent; ++color) {
      if (out_of_time() || (should_stop && should_stop())) {
        stopped_ = true;
        break;
      }
      members.clear();
      for (std::size_t i = 0; i < chunk.size(); ++i) {
        if (coloring_.color(i) != color) continue;
        bool touched = false;
        for (const int32_t* v = coloring_.patch_begin(i); v != coloring_.patch_end(i); ++v)
          touched = touched || (static_cast<std::size_t>(*v) < dirty_.size() && dirty_[*v] == dirty_generation_);
        if (touched)
          deferred[i] = 1;
        else
          members.push_back(static_cast<int32_t>(i));
      }
      const int64_t allowed = budget();
      if (allowed <= 0) {
        budget_spent = true;
        break;
      }
      if (static_cast<int64_t>(members.size()) > allowed) {
        members.resize(static_cast<std::size_t>(allowed));
        budget_spent = true;
      }
      // Each patch gets its own slots: at most two more triangles and one
      // more vertex than it frees.
      const int32_t n = static_cast<int32_t>(members.size());
      const std::vector<int32_t> face_slots = mesh_.take_dead_faces(2 * n);
      const std::vector<int32_t> vertex_slots = mesh_.take_dead_vertices(n);
      if (boundary_.segment_of_vertex.size() < static_cast<std::size_t>(mesh_.vertex_slots()))
        boundary_.segment_of_vertex.resize(static_cast<std::size_t>(mesh_.vertex_slots()), -1);
      outcomes.assign(members.size(), Outcome{});
      tbb::parallel_for(tbb::blocked_range<int32_t>(0, n, 1), [&](const tbb::blocked_range<int32_t>& range) {
        for (int32_t j = range.begin(); j < range.end(); ++j) {
          const int32_t t = chunk[members[j]];
          Outcome& o = outcomes[j];
          if (!mesh_.face_alive(t) || smallest_cosine(mesh_, t) >= cos_bad) continue;
          // A time limit is honoured inside a class too (a huge mesh's class
          // can take long); the patches skipped are simply not attempted.
          if (out_of_time()) continue;
          SlotAllocator slots(mesh_, {face_slots[2 * j], face_slots[2 * j + 1]}, {vertex_slots[j]});
          OperatorContext ctx{mesh_, *surface_, boundary_, bounds, sampler, AcceptMode::Strict, wide, 0, &slots};
          RandomStream rng(options_.seed, pass_key, static_cast<uint64_t>(t), static_cast<uint64_t>(op));
          bool ok = apply_operator(op, ctx, t, rng);
          if (!ok && flip && mesh_.face_alive(t) && smallest_cosine(mesh_, t) < cos_bad)
            ok = flip_then_relocate(ctx, t, rng, shake ? options_.assisted_tries : 0);
          if (!ok && relax && mesh_.face_alive(t) && smallest_cosine(mesh_, t) < cos_bad) {
            ctx.mode = AcceptMode::Improving;
            ok = apply_operator(op, ctx, t, rng);
          }
          // Still stuck after several fruitless rounds: change the
          // neighbourhood without making anything worse.
          if (!ok && shake && mesh_.face_alive(t)) {
            ctx.mode = AcceptMode::Strict;
            ok = assisted_relocation(ctx, t, options_.assisted_tries, rng);
          }
          // Rigid vertices (4-valent, nearly right-angled): move the vertex
          // and its neighbours together (reach: shake_rings + 1, as shaking).
          if (!ok && shake && mesh_.face_alive(t)) ok = joint_relocation(ctx, t, shake_rings, rng);
          bool shaken = false;
          if (!ok && shake && mesh_.face_alive(t)) {
            shaken = true;
            shake_neighbourhood(ctx, t, shake_rings, rng);
            ok = mesh_.face_alive(t) && smallest_cosine(mesh_, t) >= cos_bad;
          }
          o.ok = ok;
          o.edited = slots.edited();
          // A failed move leaves the mesh bit-identical; shaking may move
          // vertices and still leave the triangle bad.
          o.changed = ok || o.edited || shaken;
          o.darts = ctx.darts + 1;  // +1 marks an attempt
          o.spare_faces = slots.spare_faces();
          o.spare_vertices = slots.spare_vertices();
          o.face_change = slots.face_change();
          o.vertex_change = slots.vertex_change();
        }
      });
      // Settle in patch order, so the free lists are the same with any thread count.
      if (dirty_.size() < static_cast<std::size_t>(mesh_.vertex_slots())) dirty_.resize(mesh_.vertex_slots(), 0);
      for (int32_t j = 0; j < n; ++j) {
        Outcome& o = outcomes[j];
        if (o.darts == 0) {  // no longer bad when its class came
          mesh_.return_dead_face(face_slots[2 * j]);
          mesh_.return_dead_face(face_slots[2 * j + 1]);
          mesh_.return_dead_vertex(vertex_slots[j]);
          continue;
        }
        ++result.counters.attempts;
        result.counters.successes += o.ok;
        report_.darts += o.darts - 1;
        mesh_.add_live(o.face_change, o.vertex_change);
        for (int32_t f : o.spare_faces) mesh_.return_dead_face(f);
        for (int32_t v : o.spare_vertices) mesh_.return_dead_vertex(v);
        const std::size_t i = static_cast<std::size_t>(members[j]);
        if (o.edited)
          for (const int32_t* v = coloring_.patch_begin(i); v != coloring_.patch_end(i); ++v)
            dirty_[*v] = dirty_generation_;
        // The patch holds every vertex the operator may have written.
        if (o.changed) touched_.insert(touched_.end(), coloring_.patch_begin(i), coloring_.patch_end(i));
      }
    }
    // Deferred and uncolored candidates go first next time, in their order.
    for (std::size_t i = 0; i < chunk.size(); ++i)
      if (deferred[i] || coloring_.color(i) < 0) later.push_back(chunk[i]);
    later.insert(later.end(), pending.begin() + static_cast<std::ptrdiff_t>(next), pending.end());
    pending.swap(later);
  }
  refresh_bad_faces();
  result.obtuse_after = static_cast<int64_t>(bad_faces_.size());
  auto& total = state_.counters[static_cast<int>(op)];
  total.attempts += result.counters.attempts;
  total.successes += result.counters.successes;
  return result;
}

RemeshReport Remesher::run(Schedule& schedule) {
  RemeshReport report;
  arena_->execute([&] { report = run_here(schedule); });
  return report;
}

RemeshReport Remesher::run_here(Schedule& schedule) {
  state_.obtuse_at_round_start = state_.obtuse;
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
    state_.end_pass();
    if (on_pass) on_pass(pass, state_);
    if (stopped_) {
      report_.stop_reason = out_of_time() ? "time-limit" : "interrupted";
      break;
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
