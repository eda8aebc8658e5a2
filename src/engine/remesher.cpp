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
#include "mesh/degrees.h"
#include "mesh/feature_edges.h"
#include "mesh/random_stream.h"
#include "mesh/slot_allocator.h"
#include "mesh/spatial_reorder.h"

namespace ninety {

namespace {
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
    constexpr double kSlack = 1e-9;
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
      cos_min_angle = std::cos(part.min_angle * kRadiansPerDegree);
      cos_max_angle = std::cos(part.max_angle * kRadiansPerDegree);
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
  const FeatureSummary features = keep_feature_edges(mesh_, options_.feature_angle);
  report_.feature_edges = features.edges;
  report_.feature_vertices = features.vertices;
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
  // further top attempts, which shortens the longest tails and lets the
  // largest meshes reach zero (see docs/benchmarks.md,
  // "Why the code is as it is", effort cycle).
  const int top = top_effort(options_);
  return e <= top ? e : std::min(e % (2 * top + 1), top);
}

PassResult Remesher::run_pass(Operator op, PatchChooser* chooser) {
  PassResult result;
  arena_->execute([&] { result = run_pass_here(op, chooser); });
  return result;
}

namespace {
// The operators the vertex budget limits.
bool removes(Operator o) { return o == Operator::Ejection || o == Operator::AttractorEjection; }
bool adds(Operator o) { return o == Operator::Injection || o == Operator::RepellerInjection; }

// The radius of a candidate's patch: its operator's and its plan's (see
// patch_rings). A flip-then-relocate writes triangles out to ring 2 and
// reads ring 3.
int patch_radius(Operator o, const EffortPlan& plan) {
  return std::max(patch_rings(o, plan.wide_for(o), plan.shake ? plan.shake_rings : 0), plan.flip ? 3 : 0);
}

// The faces whose smallest cosine is below `below`, worst first; ties by
// slot, so the order is the same on every run.
std::vector<int32_t> worst_first(const CornerMesh& mesh, const std::vector<int32_t>& faces, double below,
                                 std::vector<double>& cosines) {
  std::vector<std::pair<double, int32_t>> order;
  order.reserve(faces.size());
  smallest_cosines(mesh, faces.data(), faces.size(), cosines);
  for (std::size_t i = 0; i < faces.size(); ++i)
    if (cosines[i] < below) order.emplace_back(cosines[i], faces[i]);
  std::sort(order.begin(), order.end());
  std::vector<int32_t> sorted;
  sorted.reserve(order.size());
  for (const auto& entry : order) sorted.push_back(entry.second);
  return sorted;
}

// Candidates are colored in chunks of at most this many: bounded memory.
constexpr std::size_t kChunk = 1 << 18;
}  // namespace

// One pass: its candidates, the chunk, radius group and color class it is
// at, and the scratch of its steps, kept across chunks so a pass allocates
// little.
struct Remesher::Pass {
  // One class member's attempt: made in parallel, settled in order.
  struct Outcome {
    uint8_t ok = 0, edited = 0, changed = 0, escaped = 0;
    int64_t darts = 0;
    std::vector<int32_t> spare_faces, spare_vertices;
    int32_t face_change = 0, vertex_change = 0;
  };
  Operator op = Operator::Relocation;
  PatchChooser* chooser = nullptr;
  PassResult result;
  double cos_bad = 0;
  std::vector<EffortPlan> plans;  // by effort
  uint64_t pass_key = 0;
  double v_in = 0;  // the vertex count the budget keeps the mesh near (budget_left)
  int sweep = 0;
  bool budget_spent = false;
  std::vector<int32_t> pending;  // the sweep's candidates not yet run, in priority order
  std::size_t next = 0;          // pending[next, end) are in no chunk yet
  std::vector<double> cosines;
  std::vector<int32_t> chunk, later;  // later: the next pending
  std::vector<Operator> ops;      // per candidate of the chunk
  std::vector<uint16_t> efforts;  // per candidate of the chunk
  std::vector<uint8_t> radius;    // per candidate of the chunk
  std::vector<int32_t> by_rings;  // chunk indices, by patch radius
  int rings = 0;                  // the radius group's patch radius
  std::vector<int32_t> group, group_index;  // one radius group: faces, chunk indices
  std::vector<uint8_t> deferred;            // per group candidate
  std::vector<int32_t> class_start, class_members;  // one coloring: group indices by color
  std::vector<int32_t> members, member_faces, visit;  // one class: group indices, faces, attempt order
  std::vector<int32_t> face_slots, vertex_slots;      // one class: the slots of its patches
  std::vector<Outcome> outcomes;                      // one class: per member
};

PassResult Remesher::run_pass_here(Operator op, PatchChooser* chooser) {
  // The first pass opens with the centroid smoothing; its before count is
  // the one before the smoothing, so the pass shows what both did.
  const int64_t obtuse_at_start = static_cast<int64_t>(bad_faces_.size());
  if (!smoothed_) smooth_bad_neighbourhoods();
  Pass pass = start_pass(op, chooser);
  PassResult& result = pass.result;
  result.obtuse_before = obtuse_at_start;
  // A pass sweeps its candidates, then sweeps again over the bad triangles
  // its own edits touched (start_next_sweep). A sweep takes its candidates
  // a chunk at a time, a chunk's in groups of equal patch radius, a group's
  // in color classes of disjoint patches, class by class, each class in
  // parallel. A candidate whose patch an earlier class's topology edit
  // touched waits for the next coloring, as does one left without a color.
  for (;; ++pass.sweep) {
    const OperatorCounters at_start = result.counters;
    while (!pass.pending.empty() && !pass.budget_spent && !stop_requested()) {
      if (!take_chunk(pass)) break;
      for (std::size_t first = 0; first < pass.by_rings.size() && !stopped_ && !pass.budget_spent;) {
        first = take_radius_group(pass, first);
        if (!pass.group.empty()) run_radius_group(pass);
      }
      pass.later.insert(pass.later.end(), pass.pending.begin() + static_cast<std::ptrdiff_t>(pass.next),
                        pass.pending.end());
      pass.pending.swap(pass.later);
      if (on_progress)
        on_progress({state_.operator_pass + 1, op, pass.sweep, result.counters.attempts, result.counters.successes,
                     static_cast<int64_t>(pass.pending.size())});
    }
    if (!start_next_sweep(pass, at_start)) break;
  }
  result.obtuse_after = static_cast<int64_t>(bad_faces_.size());
  history_.prune(mesh_);
  for (int k = 0; k < kOperatorCount; ++k) {
    state_.counters[k].attempts += result.by_operator[k].attempts;
    state_.counters[k].successes += result.by_operator[k].successes;
  }
  return result;
}

Remesher::Pass Remesher::start_pass(Operator op, PatchChooser* chooser) {
  Pass pass;
  pass.op = op;
  pass.chooser = chooser;
  pass.result.op = op;
  pass.cos_bad = cos_degrees(bounds_.max_angle);
  // The bad set is kept between passes (see refresh_bad_faces), so a pass
  // costs what its candidates cost, not a scan of the whole mesh.
  pass.pending = worst_first(mesh_, bad_faces_, pass.cos_bad, pass.cosines);
  // The effort each candidate gets: the round's, or more for a triangle
  // that has failed a whole round of operators on its own (FailureHistory).
  for (int e = 0; e <= top_effort(options_); ++e) pass.plans.push_back(plan_for(e));
  pass.pass_key = static_cast<uint64_t>(state_.operator_pass);
  // Keep the vertex count near the input's: a remesher that halves or
  // doubles the mesh has changed the user's resolution. The vertices the
  // clean-up merged with a near-duplicate are no part of it (on marching-
  // cubes meshes they were 3-4% of all, nearly the whole budget).
  pass.v_in = static_cast<double>(report_.in.vertices - report_.sliver_collapses);
  if (dirty_.size() < static_cast<std::size_t>(mesh_.vertex_slots())) dirty_.resize(mesh_.vertex_slots(), 0);
  return pass;
}

bool Remesher::stop_requested() {
  if (!out_of_time() && !(should_stop && should_stop())) return false;
  stopped_ = true;
  return true;
}

bool Remesher::take_chunk(Pass& pass) {
  pass.chunk.clear();
  pass.later.clear();
  pass.next = 0;
  while (pass.next < pass.pending.size() && pass.chunk.size() < kChunk) {
    // A window at a time, so a long list is not judged far ahead.
    const std::size_t window = std::min(pass.pending.size() - pass.next, kChunk - pass.chunk.size());
    smallest_cosines(mesh_, pass.pending.data() + pass.next, window, pass.cosines);
    for (std::size_t i = 0; i < window; ++i)
      if (pass.cosines[i] < pass.cos_bad) pass.chunk.push_back(pass.pending[pass.next + i]);
    pass.next += window;
  }
  if (pass.chunk.empty()) return false;
  pass.ops.assign(pass.chunk.size(), pass.op);
  if (pass.chooser) pass.chooser->choose(mesh_, pass.chunk, pass.ops);
  pass.efforts.resize(pass.chunk.size());
  for (std::size_t i = 0; i < pass.chunk.size(); ++i)
    pass.efforts[i] = static_cast<uint16_t>(effort_for(pass.chunk[i]));
  // Candidates are colored in groups of equal patch radius, narrowest
  // first: one coloring must use the widest radius of its candidates
  // (mixed radii would not keep patches of different reach apart), so
  // one escalated triangle would otherwise widen every patch of the
  // chunk, with more colors and more deferrals. Each group is colored
  // after the previous one has run, on the mesh as it is then.
  pass.radius.resize(pass.chunk.size());
  pass.by_rings.resize(pass.chunk.size());
  for (std::size_t i = 0; i < pass.chunk.size(); ++i) {
    pass.radius[i] = static_cast<uint8_t>(patch_radius(pass.ops[i], pass.plans[pass.efforts[i]]));
    pass.by_rings[i] = static_cast<int32_t>(i);
  }
  std::stable_sort(pass.by_rings.begin(), pass.by_rings.end(),
                   [&](int32_t a, int32_t b) { return pass.radius[a] < pass.radius[b]; });
  return true;
}

std::size_t Remesher::take_radius_group(Pass& pass, std::size_t first) {
  pass.rings = pass.radius[pass.by_rings[first]];
  pass.group.clear();
  pass.group_index.clear();
  std::size_t end = first;
  for (; end < pass.by_rings.size() && pass.radius[pass.by_rings[end]] == pass.rings; ++end) {
    const int32_t i = pass.by_rings[end];
    const int32_t t = pass.chunk[i];
    // An earlier group may have fixed or removed it.
    if (first > 0 && (!mesh_.face_alive(t) || smallest_cosine(mesh_, t) >= pass.cos_bad)) continue;
    pass.group.push_back(t);
    pass.group_index.push_back(i);
  }
  return end;
}

void Remesher::run_radius_group(Pass& pass) {
  color_group(pass);
  for (int32_t color = 0; color < coloring_.colors() && !pass.budget_spent && !stop_requested(); ++color) {
    take_class(pass, color);
    if (!keep_within_budget(pass)) break;
    attempt_class(pass);
    settle_class(pass);
  }
  // Deferred and uncolored candidates go first next time, in their order.
  for (std::size_t i = 0; i < pass.group.size(); ++i)
    if (pass.deferred[i] || coloring_.color(i) < 0) pass.later.push_back(pass.group[i]);
}

void Remesher::color_group(Pass& pass) {
  coloring_.build(mesh_, pass.group, pass.rings);
  // Each class's candidates in group order (a counting sort by color):
  // a class goes through its own, not through the whole group.
  std::vector<int32_t>& class_start = pass.class_start;
  class_start.assign(static_cast<std::size_t>(coloring_.colors()) + 1, 0);
  for (std::size_t i = 0; i < pass.group.size(); ++i)
    if (coloring_.color(i) >= 0) ++class_start[static_cast<std::size_t>(coloring_.color(i)) + 1];
  for (std::size_t c = 0; c + 1 < class_start.size(); ++c) class_start[c + 1] += class_start[c];
  pass.class_members.resize(class_start.back());
  {
    std::vector<int32_t> fill(class_start.begin(), class_start.end() - 1);
    for (std::size_t i = 0; i < pass.group.size(); ++i)
      if (coloring_.color(i) >= 0)
        pass.class_members[static_cast<std::size_t>(fill[static_cast<std::size_t>(coloring_.color(i))]++)] =
            static_cast<int32_t>(i);
  }
  pass.deferred.assign(pass.group.size(), 0);
  if (++dirty_generation_ == 0) {
    std::fill(dirty_.begin(), dirty_.end(), 0);
    dirty_generation_ = 1;
  }
}

void Remesher::take_class(Pass& pass, int32_t color) {
  pass.members.clear();
  const auto c = static_cast<std::size_t>(color);
  for (int32_t k = pass.class_start[c]; k < pass.class_start[c + 1]; ++k) {
    const auto i = static_cast<std::size_t>(pass.class_members[static_cast<std::size_t>(k)]);
    bool touched = false;
    for (const int32_t* v = coloring_.patch_begin(i); v != coloring_.patch_end(i); ++v)
      touched = touched || (static_cast<std::size_t>(*v) < dirty_.size() && dirty_[*v] == dirty_generation_);
    if (touched)
      pass.deferred[i] = 1;
    else
      pass.members.push_back(static_cast<int32_t>(i));
  }
}

bool Remesher::keep_within_budget(Pass& pass) {
  std::vector<int32_t>& members = pass.members;
  if (pass.chooser) {
    // Mixed operators: a spent budget blocks only the operators it
    // limits; the pass goes on with the others.
    int64_t remove_left = budget_left(pass, Operator::Ejection), add_left = budget_left(pass, Operator::Injection);
    std::size_t kept = 0;
    for (int32_t i : members) {
      const Operator o = pass.ops[static_cast<std::size_t>(pass.group_index[i])];
      int64_t* left = removes(o) ? &remove_left : adds(o) ? &add_left : nullptr;
      if (left && *left <= 0) continue;
      if (left) --*left;
      members[kept++] = i;
    }
    members.resize(kept);
    return true;
  }
  const int64_t allowed = budget_left(pass, pass.op);
  if (allowed <= 0) {
    pass.budget_spent = true;
    return false;
  }
  if (static_cast<int64_t>(members.size()) > allowed) {
    members.resize(static_cast<std::size_t>(allowed));
    pass.budget_spent = true;
  }
  return true;
}

int64_t Remesher::budget_left(const Pass& pass, Operator o) const {
  const double v = mesh_.live_vertices();
  if (removes(o)) return static_cast<int64_t>(std::floor(v - (1.0 - options_.vertex_budget) * pass.v_in));
  if (adds(o)) return static_cast<int64_t>(std::floor((1.0 + options_.vertex_budget) * pass.v_in - v));
  return std::numeric_limits<int64_t>::max();
}

void Remesher::attempt_class(Pass& pass) {
  // Each patch gets its own slots: at most two more triangles and one
  // more vertex than it frees.
  const int32_t n = static_cast<int32_t>(pass.members.size());
  pass.face_slots = mesh_.take_dead_faces(2 * n);
  pass.vertex_slots = mesh_.take_dead_vertices(n);
  if (boundary_.segment_of_vertex.size() < static_cast<std::size_t>(mesh_.vertex_slots()))
    boundary_.segment_of_vertex.resize(static_cast<std::size_t>(mesh_.vertex_slots()), -1);
  pass.outcomes.assign(pass.members.size(), Pass::Outcome{});
  // Attempted in space order, settled in patch order (see spatial_order.h).
  pass.member_faces.resize(pass.members.size());
  for (std::size_t j = 0; j < pass.members.size(); ++j) pass.member_faces[j] = pass.group[pass.members[j]];
  spatial_order(mesh_, pass.member_faces, pass.visit);
  const uint64_t sweep_key = pass.pass_key + (static_cast<uint64_t>(pass.sweep) << 32);
  const bool escapes = pass.sweep == 0 || options_.escapes_every_sweep;
  tbb::parallel_for(tbb::blocked_range<int32_t>(0, n, 1), [&](const tbb::blocked_range<int32_t>& range) {
    for (int32_t k = range.begin(); k < range.end(); ++k) {
      const int32_t j = pass.visit[k];
      const int32_t t = pass.group[pass.members[j]];
      const std::size_t in_chunk = static_cast<std::size_t>(pass.group_index[pass.members[j]]);
      const Operator op_t = pass.ops[in_chunk];
      const EffortPlan& plan = pass.plans[pass.efforts[in_chunk]];
      Pass::Outcome& o = pass.outcomes[j];
      if (!mesh_.face_alive(t) || smallest_cosine(mesh_, t) >= pass.cos_bad) continue;
      // A time limit is honoured inside a class too (a huge mesh's class
      // can take long); the patches skipped are simply not attempted.
      if (out_of_time()) continue;
      SlotAllocator slots(mesh_, {pass.face_slots[2 * j], pass.face_slots[2 * j + 1]}, {pass.vertex_slots[j]});
      OperatorContext ctx{mesh_, *surface_, boundary_, plan.bounds, plan.sampler, AcceptMode::Strict,
                          plan.wide_for(op_t), 0, &slots};
      RandomStream rng(options_.seed, sweep_key, static_cast<uint64_t>(t), static_cast<uint64_t>(op_t));
      bool shaken = false, escaped = false;
      const bool ok = attempt_with_escapes(ctx, op_t, plan, t, pass.cos_bad, options_.assisted_tries, escapes, rng,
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
}

void Remesher::settle_class(Pass& pass) {
  // In patch order, so the free lists are the same with any thread count.
  PassResult& result = pass.result;
  if (dirty_.size() < static_cast<std::size_t>(mesh_.vertex_slots())) dirty_.resize(mesh_.vertex_slots(), 0);
  const int32_t n = static_cast<int32_t>(pass.members.size());
  for (int32_t j = 0; j < n; ++j) {
    Pass::Outcome& o = pass.outcomes[j];
    if (o.darts == 0) {  // no longer bad when its class came
      mesh_.return_dead_face(pass.face_slots[2 * j]);
      mesh_.return_dead_face(pass.face_slots[2 * j + 1]);
      mesh_.return_dead_vertex(pass.vertex_slots[j]);
      continue;
    }
    const std::size_t g = static_cast<std::size_t>(pass.members[j]);      // in the group
    const std::size_t i = static_cast<std::size_t>(pass.group_index[g]);  // in the chunk
    auto& by_op = result.by_operator[static_cast<int>(pass.ops[i])];
    ++by_op.attempts;
    by_op.successes += o.ok;
    ++result.counters.attempts;
    result.counters.successes += o.ok;
    (pass.sweep == 0 ? result.escape_runs_first_sweep : result.escape_runs_later_sweeps) += o.escaped;
    report_.darts += o.darts - 1;
    if (pass.chooser) pass.chooser->attempted(mesh_, i, pass.ops[i], o.ok != 0, o.darts - 1);
    if (o.ok)
      history_.forget(pass.chunk[i]);
    else
      history_.failed(mesh_, pass.chunk[i]);
    mesh_.add_live(o.face_change, o.vertex_change);
    for (int32_t f : o.spare_faces) mesh_.return_dead_face(f);
    for (int32_t v : o.spare_vertices) mesh_.return_dead_vertex(v);
    if (o.edited)
      for (const int32_t* v = coloring_.patch_begin(g); v != coloring_.patch_end(g); ++v) dirty_[*v] = dirty_generation_;
    // The patch holds every vertex the operator may have written.
    if (o.changed) mark_touched(coloring_.patch_begin(g), coloring_.patch_end(g));
  }
}

bool Remesher::start_next_sweep(Pass& pass, const OperatorCounters& at_start) {
  const int64_t tried = pass.result.counters.attempts - at_start.attempts;
  const int64_t fixed = pass.result.counters.successes - at_start.successes;
  // Again while a sweep still fixes a good share of what it tries: a cheap
  // operator finishes what it can before the next one runs. Only a
  // relocation pass sweeps again: relocation is cheap per attempt, while a
  // failed attractor or repeller attempt costs a dozen relocations.
  const bool again = pass.op == Operator::Relocation && !stopped_ && !pass.budget_spent &&
                     pass.sweep + 1 < options_.sweeps_per_pass && fixed > 0 &&
                     static_cast<double>(fixed) >= options_.sweep_success_share * static_cast<double>(tried);
  std::vector<int32_t> retry;
  refresh_bad_faces(again ? &retry : nullptr);
  if (retry.empty()) return false;
  // The next sweep's candidates: the bad triangles this one's edits
  // touched (their neighbourhoods changed, so the operator may now succeed
  // there), worst first again (all are bad: no bound cuts them).
  pass.pending = worst_first(mesh_, retry, std::numeric_limits<double>::infinity(), pass.cosines);
  return true;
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
