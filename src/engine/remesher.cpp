// The pass driver (see remesher.h).
#include "engine/remesher.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "engine/spatial_order.h"
#include "kernels/short_edge_collapse.h"
#include "kernels/wedge_injection.h"
#include "mesh/random_stream.h"
#include "mesh/slot_allocator.h"
#include "mesh/spatial_reorder.h"

namespace ninety {

namespace {
constexpr double kDegree = 3.14159265358979323846 / 180.0;

Vec3 corner_position(const CornerMesh& mesh, int32_t c) { return position(mesh, mesh.V[c]); }

// The smallest cosine of a triangle's angles: that of its largest angle.
double smallest_cosine(const CornerMesh& mesh, int32_t t) {
  double worst = 1.0;
  for (int k = 0; k < 3; ++k) worst = std::min(worst, corner_cosine(mesh, 3 * t + k));
  return worst;
}

// smallest_cosine of faces[0, n) into out, in parallel (the mesh does not
// change meanwhile); 2 (above any cosine) for a dead face. The passes ask
// it of every candidate, and asked in order it was a serial tenth of a
// fast pass.
void smallest_cosines(const CornerMesh& mesh, const int32_t* faces, std::size_t n, std::vector<double>& out) {
  out.resize(n);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 4096), [&](const tbb::blocked_range<std::size_t>& r) {
    for (std::size_t i = r.begin(); i < r.end(); ++i)
      out[i] = mesh.face_alive(faces[i]) ? smallest_cosine(mesh, faces[i]) : 2.0;
  });
}

// One candidate's attempt: its operator, then the escapes its effort plan
// allows, in order of cost. True when the triangle is no longer bad;
// `shaken` when the last resort moved vertices (which may leave it bad).
// Without `escapes`, a shaking plan goes from the cheap retries straight to
// the shaking (see RemeshOptions::escapes_every_sweep); `escaped` says
// whether the costly escapes ran.
bool attempt_with_escapes(OperatorContext& ctx, Operator op, const EffortPlan& plan, int32_t t, double cos_bad,
                          int assisted_tries, bool escapes, RandomStream& rng, bool& shaken, bool& escaped) {
  CornerMesh& mesh = ctx.mesh;
  auto still_bad = [&] { return mesh.face_alive(t) && smallest_cosine(mesh, t) < cos_bad; };
  bool ok = apply_operator(op, ctx, t, rng);
  if (!ok && plan.flip && still_bad()) ok = flip_then_relocate(ctx, t, rng, plan.shake ? assisted_tries : 0);
  if (!ok && plan.relax && still_bad()) {
    ctx.mode = AcceptMode::Improving;
    ok = apply_operator(op, ctx, t, rng);
  }
  if (ok || !plan.shake) return ok;
  // Still stuck after several fruitless rounds: change the neighbourhood
  // without making anything worse.
  ctx.mode = AcceptMode::Strict;
  if (!escapes) {
    if (!mesh.face_alive(t)) return false;
    shaken = true;
    shake_neighbourhood(ctx, t, plan.shake_rings, rng);
    return mesh.face_alive(t) && smallest_cosine(mesh, t) >= cos_bad;
  }
  escaped = true;
  // An angle no move of its vertex can fix (a boundary vertex short of
  // triangles, a wide boundary corner): split it with a new vertex in a
  // wedge of a neighbour's star (reach: two rings). Its own stream, so a
  // failure leaves the ladder's as it was.
  {
    RandomStream own = rng;
    if (mesh.face_alive(t) && wedge_injection(ctx, t, own)) return true;
  }
  if (mesh.face_alive(t) && assisted_relocation(ctx, t, assisted_tries, rng)) return true;
  // Rigid vertices (4-valent, nearly right-angled): move the vertex and its
  // neighbours together (reach: shake_rings + 1, as shaking).
  if (mesh.face_alive(t) && joint_relocation(ctx, t, plan.shake_rings, rng)) return true;
  // A rigid vertex whose neighbours have no triangle to spare (a
  // two-triangle boundary vertex beside a five-valent one): bring it one
  // from further away by two flips, then move jointly (reach: three rings,
  // as shaking two).
  if (plan.shake_rings >= 2 && mesh.face_alive(t) && valence_transfer(ctx, t, rng)) return true;
  // Thin triangles beside it (nearly coincident vertices, short edges on a
  // saddle) pin its vertices: coarsen there (reach: three rings).
  if (plan.sliver_degrees > 0 && mesh.face_alive(t) && collapse_slivers_beside(ctx, t, plan.sliver_degrees))
    return !still_bad();
  if (!mesh.face_alive(t)) return false;
  shaken = true;
  shake_neighbourhood(ctx, t, plan.shake_rings, rng);
  return mesh.face_alive(t) && smallest_cosine(mesh, t) >= cos_bad;
}
}  // namespace

// Runs body(first, last) over fixed blocks of face slots in parallel and
// returns one result per block, in block order: joined in that order, the
// result is the same with any thread count.
template <class Part, class Body>
std::vector<Part> over_face_blocks(const CornerMesh& mesh, const Body& body) {
  constexpr int32_t kBlock = 1 << 14;
  const int32_t slots = mesh.face_slots();
  const int32_t blocks = (slots + kBlock - 1) / kBlock;
  std::vector<Part> parts(static_cast<std::size_t>(blocks));
  tbb::parallel_for(0, blocks, [&](int32_t b) {
    parts[static_cast<std::size_t>(b)] = body(b * kBlock, std::min(slots, (b + 1) * kBlock));
  });
  return parts;
}

QualitySummary summarize(const CornerMesh& mesh, double max_angle) {
  const double cos_max = cos_degrees(max_angle);
  const auto parts = over_face_blocks<QualitySummary>(mesh, [&](int32_t first, int32_t last) {
    QualitySummary part;
    part.min_angle = 180;
    part.max_angle = 0;
    // The angles (atan2, as everywhere they are reported) only of triangles
    // that may hold a new extreme: a cosine within kSlack of the extremes'
    // cosines, a slack far above the rounding of either. The atan2s were
    // most of the time of this loop, twice per run; the result is the same.
    constexpr double kSlack = 1e-9, kDegree = 3.14159265358979323846 / 180.0;
    double cos_min_angle = -1.0, cos_max_angle = 1.0;  // of part.min_angle, part.max_angle
    for (int32_t t = first; t < last; ++t) {
      if (!mesh.face_alive(t)) continue;
      Vec3 a = corner_position(mesh, 3 * t), p = corner_position(mesh, 3 * t + 1), c = corner_position(mesh, 3 * t + 2);
      if (is_bad_triangle(a, p, c, cos_max)) ++part.obtuse;
      const Vec3 corner[3] = {a, p, c};
      bool may_be_extreme = false;
      for (int k = 0; k < 3 && !may_be_extreme; ++k) {
        const Vec3 u = corner[(k + 1) % 3] - corner[k], v = corner[(k + 2) % 3] - corner[k];
        const double cosine = dot(u, v) / std::sqrt(norm2(u) * norm2(v));
        // NaN (a zero-length side) is a candidate too: atan2 decides it.
        may_be_extreme = !(cosine < cos_min_angle - kSlack && cosine > cos_max_angle + kSlack);
      }
      if (!may_be_extreme) continue;
      double ang[3];
      triangle_angles(a, p, c, ang);
      part.min_angle = std::min({part.min_angle, ang[0], ang[1], ang[2]});
      part.max_angle = std::max({part.max_angle, ang[0], ang[1], ang[2]});
      cos_min_angle = std::cos(part.min_angle * kDegree);
      cos_max_angle = std::cos(part.max_angle * kDegree);
    }
    return part;
  });
  QualitySummary s;
  s.vertices = mesh.live_vertices();
  s.faces = mesh.live_faces();
  s.min_angle = 180;
  s.max_angle = 0;
  for (const QualitySummary& part : parts) {
    s.min_angle = std::min(s.min_angle, part.min_angle);
    s.max_angle = std::max(s.max_angle, part.max_angle);
    s.obtuse += part.obtuse;
  }
  return s;
}

std::vector<int32_t> bad_face_slots(const CornerMesh& mesh, double max_angle) {
  const double cos_bad = cos_degrees(max_angle);
  const auto parts = over_face_blocks<std::vector<int32_t>>(mesh, [&](int32_t first, int32_t last) {
    std::vector<int32_t> part;
    for (int32_t t = first; t < last; ++t)
      if (mesh.face_alive(t) && smallest_cosine(mesh, t) < cos_bad) part.push_back(t);
    return part;
  });
  std::vector<int32_t> bad;
  for (const auto& part : parts) bad.insert(bad.end(), part.begin(), part.end());
  return bad;
}

Remesher::Remesher(FlatMesh input, const RemeshOptions& options) : Remesher(std::move(input), options, {}) {}

Remesher::Remesher(FlatMesh input, const RemeshOptions& options, const std::vector<uint8_t>& pinned)
    : options_(options) {
  if (!pinned.empty() && pinned.size() != input.num_vertices())
    throw std::invalid_argument("Remesher: pinned needs one entry per input vertex");
  // More threads than cores is allowed (oversubscribed), e.g. to show that
  // the result does not depend on the thread count.
  if (options_.threads > tbb::info::default_concurrency())
    parallelism_ = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism,
                                                          static_cast<std::size_t>(options_.threads));
  arena_ = options_.threads > 0 ? std::make_unique<tbb::task_arena>(options_.threads)
                                : std::make_unique<tbb::task_arena>();
  // Both are built from the input in Morton order (neighbours in space near
  // in memory; see mesh/spatial_reorder.h), and input_order_ keeps the way
  // back for result(). The surface's triangle BVH (Embree's build) and the
  // corner table do not depend on each other: built side by side, on the
  // run's threads (a loop of two, whose guarantees the TSan build states;
  // scripts/tsan/). The input's edge buckets, made once for the corner
  // table, then give the surface its boundary.
  arena_->execute([&] {
    SpatialReorder slots = spatially_reorder(input);
    input_order_.vertices = std::move(slots.vertex_slot);
    input_order_.faces = std::move(slots.face_slot);
    EdgeBuckets buckets;
    tbb::parallel_for(0, 2, [&](int part) {
      if (part == 0) {
        surface_ = std::make_unique<SurfaceIndex>(input, SurfaceIndex::BoundaryLater{});
      } else {
        buckets = bucket_edges(input.faces, input.num_vertices());
        mesh_ = CornerMesh::from_flat(input, buckets);
      }
    });
    surface_->index_boundary(input.faces, buckets);
  });
  input = FlatMesh{};  // held by mesh_ and surface_ now
  if (std::find(pinned.begin(), pinned.end(), uint8_t{1}) != pinned.end()) {
    mesh_.pinned.assign(static_cast<std::size_t>(mesh_.vertex_slots()), 0);
    for (std::size_t i = 0; i < pinned.size(); ++i)
      if (pinned[i]) mesh_.pinned[static_cast<std::size_t>(input_order_.vertices[i])] = 1;
  }
  start_ = std::chrono::steady_clock::now();
  boundary_.init(mesh_, *surface_);
  arena_->execute([&] { report_.in = summarize(mesh_, options_.max_angle); });
  bounds_.max_angle = options_.max_angle;
  bounds_.min_angle = options_.min_angle >= 0 ? options_.min_angle : report_.in.min_angle;
  bounds_.finalize();
  report_.min_angle_bound = bounds_.min_angle;
  report_.max_angle_bound = bounds_.max_angle;
  state_.obtuse = state_.obtuse_initial = report_.in.obtuse;
  arena_->execute([&] { bad_faces_ = bad_face_slots(mesh_, bounds_.max_angle); });
  state_.vertices = report_.in.vertices;
}

std::vector<int32_t> Remesher::result_index_of_input_vertices() const {
  // result() lists the live input vertices first, in the input's order.
  std::vector<int32_t> index(input_order_.vertices.size(), -1);
  int32_t next = 0;
  for (std::size_t i = 0; i < index.size(); ++i)
    if (mesh_.vertex_alive(input_order_.vertices[i])) index[i] = next++;
  return index;
}

int64_t Remesher::count_bad() const {
  int64_t n = 0;
  arena_->execute([&] { n = static_cast<int64_t>(bad_face_slots(mesh_, bounds_.max_angle).size()); });
  return n;
}

void Remesher::mark_touched(const int32_t* begin, const int32_t* end) {
  // Each vertex once: a large pass touches most vertices many times over.
  for (const int32_t* v = begin; v != end; ++v) {
    if (static_cast<std::size_t>(*v) >= vertex_marked_.size()) vertex_marked_.resize(static_cast<std::size_t>(*v) + 1, 0);
    if (vertex_marked_[*v]) continue;
    vertex_marked_[*v] = 1;
    touched_.push_back(*v);
  }
}

void Remesher::refresh_bad_faces(std::vector<int32_t>* touched_bad) {
  // Only a triangle with a moved vertex, or a new one, can have changed
  // status: those are the triangles around the touched vertices. They are
  // gathered and tested in parallel; the candidates are a set, sorted, so
  // the result is the same with any thread count.
  const double cos_bad = cos_degrees(bounds_.max_angle);
  if (face_seen_.size() < static_cast<std::size_t>(mesh_.face_slots())) face_seen_.resize(mesh_.face_slots(), 0);
  constexpr uint8_t kCandidate = 1, kTouched = 2;
  // Each block of touched vertices keeps the faces it saw first (the flag
  // is set atomically: neighbouring vertices share faces).
  constexpr std::size_t kBlock = 4096;
  const std::size_t blocks = (touched_.size() + kBlock - 1) / kBlock;
  std::vector<std::vector<int32_t>> found(blocks);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, blocks, 1), [&](const tbb::blocked_range<std::size_t>& range) {
    thread_local std::vector<int32_t> corners;
    for (std::size_t b = range.begin(); b < range.end(); ++b)
      for (std::size_t i = b * kBlock; i < std::min(touched_.size(), (b + 1) * kBlock); ++i) {
        const int32_t v = touched_[i];
        vertex_marked_[v] = 0;
        if (v >= mesh_.vertex_slots() || !mesh_.vertex_alive(v)) continue;
        mesh_.corners_around(v, corners);
        for (int32_t c : corners) {
          const int32_t t = CornerMesh::face_of(c);
          if (!(__atomic_fetch_or(&face_seen_[t], kCandidate | kTouched, __ATOMIC_RELAXED) & kCandidate))
            found[b].push_back(t);
        }
      }
  });
  std::vector<int32_t> candidates;
  std::size_t total = bad_faces_.size();
  for (const auto& f : found) total += f.size();
  candidates.reserve(total);
  for (const auto& f : found) candidates.insert(candidates.end(), f.begin(), f.end());
  found.clear();
  for (int32_t t : bad_faces_) {
    if (!face_seen_[t]) candidates.push_back(t);
    face_seen_[t] |= kCandidate;
  }
  touched_.clear();
  bad_faces_.clear();
  if (touched_bad) touched_bad->clear();
  std::sort(candidates.begin(), candidates.end());
  // 1: still bad, 2: still bad and touched.
  std::vector<uint8_t> verdict(candidates.size());
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, candidates.size(), 2048), [&](const tbb::blocked_range<std::size_t>& range) {
    for (std::size_t i = range.begin(); i < range.end(); ++i) {
      const int32_t t = candidates[i];
      const uint8_t flags = face_seen_[t];
      face_seen_[t] = 0;
      if (!mesh_.face_alive(t) || smallest_cosine(mesh_, t) >= cos_bad) continue;
      verdict[i] = (flags & kTouched) ? 2 : 1;
    }
  });
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    if (!verdict[i]) continue;
    bad_faces_.push_back(candidates[i]);
    if (touched_bad && verdict[i] == 2) touched_bad->push_back(candidates[i]);
  }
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

int Remesher::effort_for(int32_t t) const {
  int e = state_.effort;
  if (options_.failures_per_effort > 0) e = std::max(e, history_.failures(mesh_, t) / options_.failures_per_effort);
  // Past the top the effort stays there as long as the climb took, then
  // starts again from the cheapest plan and climbs again: a triangle the
  // top plan has not fixed during that dwell also gets the lower plans
  // again (fewer darts, no shaking, the tighter fold bounds) between its
  // further top attempts. 27 generated 30k meshes at engine seeds 1-8: the
  // same minimum angles and survivors, 150 s against 165 s, the longest
  // tails shortest (a torus 9.3 -> 2.5 s); the 20M sphere reached zero in
  // 63 rounds where it had kept 2 triangles through 100.
  const int top = top_effort(options_);
  return e <= top ? e : std::min(e % (2 * top + 1), top);
}

PassResult Remesher::run_pass(Operator op, PatchChooser* chooser) {
  PassResult result;
  arena_->execute([&] { result = run_pass_here(op, chooser); });
  return result;
}

PassResult Remesher::run_pass_here(Operator op, PatchChooser* chooser) {
  PassResult result;
  result.op = op;
  // The first pass opens with the centroid smoothing; its before count is
  // the one before the smoothing, so the pass shows what both did.
  const int64_t obtuse_at_start = static_cast<int64_t>(bad_faces_.size());
  if (!smoothed_) smooth_bad_neighbourhoods();
  const double cos_bad = cos_degrees(bounds_.max_angle);
  // Worst first; ties by slot, so the order is the same on every run. The
  // bad set is kept between passes (see refresh_bad_faces), so a pass costs
  // what its candidates cost, not a scan of the whole mesh.
  std::vector<std::pair<double, int32_t>> bad;
  bad.reserve(bad_faces_.size());
  std::vector<double> cosines;
  smallest_cosines(mesh_, bad_faces_.data(), bad_faces_.size(), cosines);
  for (std::size_t i = 0; i < bad_faces_.size(); ++i)
    if (cosines[i] < cos_bad) bad.emplace_back(cosines[i], bad_faces_[i]);
  std::sort(bad.begin(), bad.end());
  result.obtuse_before = obtuse_at_start;

  // The effort each candidate gets: the round's, or more for a triangle
  // that has failed a whole round of operators on its own (FailureHistory).
  std::vector<EffortPlan> plans;
  for (int e = 0; e <= top_effort(options_); ++e) plans.push_back(plan_for(e));
  const uint64_t pass_key = static_cast<uint64_t>(state_.operator_pass);
  // Keep the vertex count near the input's: a remesher that halves or
  // doubles the mesh has changed the user's resolution. The vertices the
  // clean-up merged with a near-duplicate are no part of it (on marching-
  // cubes meshes they were 3-4% of all, nearly the whole budget).
  auto removes = [](Operator o) { return o == Operator::Ejection || o == Operator::AttractorEjection; };
  auto adds = [](Operator o) { return o == Operator::Injection || o == Operator::RepellerInjection; };
  const double v_in = static_cast<double>(report_.in.vertices - report_.sliver_collapses);
  auto budget = [&](Operator o) -> int64_t {
    const double v = mesh_.live_vertices();
    if (removes(o)) return static_cast<int64_t>(std::floor(v - (1.0 - options_.vertex_budget) * v_in));
    if (adds(o)) return static_cast<int64_t>(std::floor((1.0 + options_.vertex_budget) * v_in - v));
    return std::numeric_limits<int64_t>::max();
  };

  // Color classes of disjoint patches, run class by class, each class in
  // parallel. Candidates are colored in chunks (bounded memory); a candidate
  // whose patch an earlier class's topology edit touched waits for the next
  // coloring, as does one left without a color.
  // A flip-then-relocate writes triangles out to ring 2 and reads ring 3.
  auto rings_of = [&](Operator o, const EffortPlan& plan) {
    return std::max(patch_rings(o, plan.wide_for(o), plan.shake ? plan.shake_rings : 0),
                    plan.flip ? 3 : 0);
  };
  constexpr std::size_t kChunk = 1 << 18;
  std::vector<int32_t> pending;
  pending.reserve(bad.size());
  for (const auto& entry : bad) pending.push_back(entry.second);
  std::vector<int32_t> chunk, later, members;
  std::vector<Operator> ops;      // per candidate of the chunk
  std::vector<uint16_t> efforts;  // per candidate of the chunk
  std::vector<int32_t> by_rings;  // chunk indices, by patch radius
  std::vector<uint8_t> radius;    // per candidate of the chunk
  std::vector<int32_t> group, group_index;  // one radius group: faces, chunk indices
  std::vector<int32_t> member_faces, visit;  // one class: faces, attempt order
  std::vector<int32_t> class_start, class_members;  // one coloring: group indices by color
  struct Outcome {
    uint8_t ok = 0, edited = 0, changed = 0, escaped = 0;
    int64_t darts = 0;
    std::vector<int32_t> spare_faces, spare_vertices;
    int32_t face_change = 0, vertex_change = 0;
  };
  std::vector<Outcome> outcomes;
  if (dirty_.size() < static_cast<std::size_t>(mesh_.vertex_slots())) dirty_.resize(mesh_.vertex_slots(), 0);
  bool budget_spent = false;
  // A pass sweeps its candidates, then sweeps again over the bad triangles
  // its own edits touched (their neighbourhoods changed, so the operator may
  // now succeed there), while a sweep still fixes a good share of what it
  // tries: a cheap operator finishes what it can before the next one runs.
  for (int sweep = 0;; ++sweep) {
    const uint64_t sweep_key = pass_key + (static_cast<uint64_t>(sweep) << 32);
    const OperatorCounters at_start = result.counters;
    while (!pending.empty() && !budget_spent) {
      if (out_of_time() || (should_stop && should_stop())) {
        stopped_ = true;
        break;
      }
      // The next chunk, in priority order, of candidates that are still bad.
      chunk.clear();
      later.clear();
      std::size_t next = 0;
      while (next < pending.size() && chunk.size() < kChunk) {
        // A window at a time, so a long list is not judged far ahead.
        const std::size_t window = std::min(pending.size() - next, kChunk - chunk.size());
        smallest_cosines(mesh_, pending.data() + next, window, cosines);
        for (std::size_t i = 0; i < window; ++i)
          if (cosines[i] < cos_bad) chunk.push_back(pending[next + i]);
        next += window;
      }
      if (chunk.empty()) break;
      ops.assign(chunk.size(), op);
      if (chooser) chooser->choose(mesh_, chunk, ops);
      efforts.resize(chunk.size());
      for (std::size_t i = 0; i < chunk.size(); ++i) efforts[i] = static_cast<uint16_t>(effort_for(chunk[i]));
      // Candidates are colored in groups of equal patch radius, narrowest
      // first: one coloring must use the widest radius of its candidates
      // (mixed radii would not keep patches of different reach apart), so
      // one escalated triangle would otherwise widen every patch of the
      // chunk, with more colors and more deferrals. Each group is colored
      // after the previous one has run, on the mesh as it is then.
      radius.resize(chunk.size());
      by_rings.resize(chunk.size());
      for (std::size_t i = 0; i < chunk.size(); ++i) {
        radius[i] = static_cast<uint8_t>(rings_of(ops[i], plans[efforts[i]]));
        by_rings[i] = static_cast<int32_t>(i);
      }
      std::stable_sort(by_rings.begin(), by_rings.end(), [&](int32_t a, int32_t b) { return radius[a] < radius[b]; });
      for (std::size_t g0 = 0, g1 = 0; g0 < by_rings.size() && !stopped_ && !budget_spent; g0 = g1) {
        const int rings = radius[by_rings[g0]];
        group.clear();
        group_index.clear();
        for (g1 = g0; g1 < by_rings.size() && radius[by_rings[g1]] == rings; ++g1) {
          const int32_t i = by_rings[g1];
          // An earlier group may have fixed or removed it.
          if (g0 > 0 && (!mesh_.face_alive(chunk[i]) || smallest_cosine(mesh_, chunk[i]) >= cos_bad)) continue;
          group.push_back(chunk[i]);
          group_index.push_back(i);
        }
        if (group.empty()) continue;
        coloring_.build(mesh_, group, rings);
        // Each class's candidates in group order (a counting sort by color):
        // a class goes through its own, not through the whole group.
        class_start.assign(static_cast<std::size_t>(coloring_.colors()) + 1, 0);
        for (std::size_t i = 0; i < group.size(); ++i)
          if (coloring_.color(i) >= 0) ++class_start[static_cast<std::size_t>(coloring_.color(i)) + 1];
        for (std::size_t c = 0; c + 1 < class_start.size(); ++c) class_start[c + 1] += class_start[c];
        class_members.resize(class_start.back());
        {
          std::vector<int32_t> fill(class_start.begin(), class_start.end() - 1);
          for (std::size_t i = 0; i < group.size(); ++i)
            if (coloring_.color(i) >= 0) class_members[static_cast<std::size_t>(fill[static_cast<std::size_t>(coloring_.color(i))]++)] = static_cast<int32_t>(i);
        }
        std::vector<uint8_t> deferred(group.size(), 0);
        if (++dirty_generation_ == 0) {
          std::fill(dirty_.begin(), dirty_.end(), 0);
          dirty_generation_ = 1;
        }
        for (int32_t color = 0; color < coloring_.colors() && !budget_spent; ++color) {
          if (out_of_time() || (should_stop && should_stop())) {
            stopped_ = true;
            break;
          }
          // members: indices into the group.
          members.clear();
          for (int32_t k = class_start[static_cast<std::size_t>(color)]; k < class_start[static_cast<std::size_t>(color) + 1]; ++k) {
            const auto i = static_cast<std::size_t>(class_members[static_cast<std::size_t>(k)]);
            bool touched = false;
            for (const int32_t* v = coloring_.patch_begin(i); v != coloring_.patch_end(i); ++v)
              touched = touched || (static_cast<std::size_t>(*v) < dirty_.size() && dirty_[*v] == dirty_generation_);
            if (touched)
              deferred[i] = 1;
            else
              members.push_back(static_cast<int32_t>(i));
          }
          if (chooser) {
            // Mixed operators: a spent budget blocks only the operators it
            // limits; the pass goes on with the others.
            int64_t remove_left = budget(Operator::Ejection), add_left = budget(Operator::Injection);
            std::size_t kept = 0;
            for (int32_t i : members) {
              const Operator o = ops[static_cast<std::size_t>(group_index[i])];
              int64_t* left = removes(o) ? &remove_left : adds(o) ? &add_left : nullptr;
              if (left && *left <= 0) continue;
              if (left) --*left;
              members[kept++] = i;
            }
            members.resize(kept);
          } else {
            const int64_t allowed = budget(op);
            if (allowed <= 0) {
              budget_spent = true;
              break;
            }
            if (static_cast<int64_t>(members.size()) > allowed) {
              members.resize(static_cast<std::size_t>(allowed));
              budget_spent = true;
            }
          }
          // Each patch gets its own slots: at most two more triangles and one
          // more vertex than it frees.
          const int32_t n = static_cast<int32_t>(members.size());
          const std::vector<int32_t> face_slots = mesh_.take_dead_faces(2 * n);
          const std::vector<int32_t> vertex_slots = mesh_.take_dead_vertices(n);
          if (boundary_.segment_of_vertex.size() < static_cast<std::size_t>(mesh_.vertex_slots()))
            boundary_.segment_of_vertex.resize(static_cast<std::size_t>(mesh_.vertex_slots()), -1);
          outcomes.assign(members.size(), Outcome{});
          // Attempted in space order, settled in patch order (see spatial_order.h).
          member_faces.resize(members.size());
          for (std::size_t j = 0; j < members.size(); ++j) member_faces[j] = group[members[j]];
          spatial_order(mesh_, member_faces, visit);
          tbb::parallel_for(tbb::blocked_range<int32_t>(0, n, 1), [&](const tbb::blocked_range<int32_t>& range) {
            for (int32_t k = range.begin(); k < range.end(); ++k) {
              const int32_t j = visit[k];
              const int32_t t = group[members[j]];
              const std::size_t in_chunk = static_cast<std::size_t>(group_index[members[j]]);
              const Operator op_t = ops[in_chunk];
              const EffortPlan& plan = plans[efforts[in_chunk]];
              Outcome& o = outcomes[j];
              if (!mesh_.face_alive(t) || smallest_cosine(mesh_, t) >= cos_bad) continue;
              // A time limit is honoured inside a class too (a huge mesh's class
              // can take long); the patches skipped are simply not attempted.
              if (out_of_time()) continue;
              SlotAllocator slots(mesh_, {face_slots[2 * j], face_slots[2 * j + 1]}, {vertex_slots[j]});
              OperatorContext ctx{mesh_, *surface_, boundary_, plan.bounds, plan.sampler, AcceptMode::Strict,
                                  plan.wide_for(op_t), 0, &slots};
              RandomStream rng(options_.seed, sweep_key, static_cast<uint64_t>(t), static_cast<uint64_t>(op_t));
              bool shaken = false, escaped = false;
              const bool escapes = sweep == 0 || options_.escapes_every_sweep;
              const bool ok = attempt_with_escapes(ctx, op_t, plan, t, cos_bad, options_.assisted_tries, escapes, rng,
                                                   shaken, escaped);
              o.ok = ok;
              o.escaped = escaped;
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
            const std::size_t g = static_cast<std::size_t>(members[j]);  // in the group
            const std::size_t i = static_cast<std::size_t>(group_index[g]);  // in the chunk
            auto& by_op = result.by_operator[static_cast<int>(ops[i])];
            ++by_op.attempts;
            by_op.successes += o.ok;
            ++result.counters.attempts;
            result.counters.successes += o.ok;
            (sweep == 0 ? result.escape_runs_first_sweep : result.escape_runs_later_sweeps) += o.escaped;
            report_.darts += o.darts - 1;
            if (chooser) chooser->attempted(mesh_, i, ops[i], o.ok != 0, o.darts - 1);
            if (o.ok)
              history_.forget(chunk[i]);
            else
              history_.failed(mesh_, chunk[i]);
            mesh_.add_live(o.face_change, o.vertex_change);
            for (int32_t f : o.spare_faces) mesh_.return_dead_face(f);
            for (int32_t v : o.spare_vertices) mesh_.return_dead_vertex(v);
            if (o.edited)
              for (const int32_t* v = coloring_.patch_begin(g); v != coloring_.patch_end(g); ++v)
                dirty_[*v] = dirty_generation_;
            // The patch holds every vertex the operator may have written.
            if (o.changed) mark_touched(coloring_.patch_begin(g), coloring_.patch_end(g));
          }
        }
        // Deferred and uncolored candidates go first next time, in their order.
        for (std::size_t i = 0; i < group.size(); ++i)
          if (deferred[i] || coloring_.color(i) < 0) later.push_back(group[i]);
      }
      later.insert(later.end(), pending.begin() + static_cast<std::ptrdiff_t>(next), pending.end());
      pending.swap(later);
      if (on_progress)
        on_progress({state_.operator_pass + 1, op, sweep, result.counters.attempts, result.counters.successes,
                     static_cast<int64_t>(pending.size())});
    }
    const int64_t tried = result.counters.attempts - at_start.attempts;
    const int64_t fixed = result.counters.successes - at_start.successes;
    // Only a relocation pass sweeps again: relocation is cheap per attempt,
    // while a failed attractor or repeller attempt costs a dozen relocations.
    const bool again = op == Operator::Relocation && !stopped_ && !budget_spent &&
                       sweep + 1 < options_.sweeps_per_pass && fixed > 0 &&
                       static_cast<double>(fixed) >= options_.sweep_success_share * static_cast<double>(tried);
    std::vector<int32_t> retry;
    refresh_bad_faces(again ? &retry : nullptr);
    if (retry.empty()) break;
    // Worst first again, ties by slot.
    std::vector<std::pair<double, int32_t>> order;
    order.reserve(retry.size());
    smallest_cosines(mesh_, retry.data(), retry.size(), cosines);
    for (std::size_t i = 0; i < retry.size(); ++i) order.emplace_back(cosines[i], retry[i]);
    std::sort(order.begin(), order.end());
    pending.clear();
    for (const auto& entry : order) pending.push_back(entry.second);
  }
  result.obtuse_after = static_cast<int64_t>(bad_faces_.size());
  history_.prune(mesh_);
  for (int k = 0; k < kOperatorCount; ++k) {
    state_.counters[k].attempts += result.by_operator[k].attempts;
    state_.counters[k].successes += result.by_operator[k].successes;
  }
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
    PassResult pass = run_pass(op, schedule.patch_chooser());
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
