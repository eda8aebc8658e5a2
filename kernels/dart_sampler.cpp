// Dart throwing with refinement of the candidate pool (see dart_sampler.h).
#include "kernels/dart_sampler.h"

#include <algorithm>
#include <cmath>

namespace ninety {

namespace {

double piece_measure(const SampleDomain& d, std::size_t i) {
  const Vec3* p = &d.points[i * static_cast<std::size_t>(d.arity)];
  if (d.arity == 2) return norm(p[1] - p[0]);
  return 0.5 * norm(cross(p[1] - p[0], p[2] - p[0]));
}

// (u, v) uniform in the unit square; only u for a segment.
Vec3 point_in_piece(const SampleDomain& d, std::size_t i, double u, double v) {
  const Vec3* p = &d.points[i * static_cast<std::size_t>(d.arity)];
  if (d.arity == 2) return p[0] + u * (p[1] - p[0]);
  // Uniform on the triangle: fold the unit square.
  if (u + v > 1) {
    u = 1 - u;
    v = 1 - v;
  }
  return p[0] + u * (p[1] - p[0]) + v * (p[2] - p[0]);
}

Vec3 mid(Vec3 a, Vec3 b) { return 0.5 * (a + b); }

}  // namespace

// std::upper_bound without its unpredictable branch (a conditional move per
// halving): darts land at random, so every branch was a coin toss, and the
// search was a third of a dart's cost. `Lanes` searches in lock step: one
// search is a chain of dependent loads, and independent chains overlap.
template <int Lanes>
void search_in_lanes(const std::vector<double>& cumulative, const double* r, std::size_t stride, std::size_t* out) {
  const std::size_t n = cumulative.size();
  if (n == 0) {
    for (int j = 0; j < Lanes; ++j) out[j] = 0;
    return;
  }
  const double* data = cumulative.data();
  double key[Lanes];
  const double* base[Lanes];
  for (int j = 0; j < Lanes; ++j) {
    key[j] = r[static_cast<std::size_t>(j) * stride];
    base[j] = data;
  }
  for (std::size_t len = n; len > 1;) {
    const std::size_t half = len / 2;
    for (int j = 0; j < Lanes; ++j) base[j] = base[j][half] <= key[j] ? base[j] + half : base[j];
    len -= half;
  }
  for (int j = 0; j < Lanes; ++j) out[j] = static_cast<std::size_t>(base[j] - data) + (*base[j] <= key[j] ? 1 : 0);
}

void pieces_at_or_below4(const std::vector<double>& cumulative, const double* r, std::size_t stride, std::size_t out[4]) {
  search_in_lanes<4>(cumulative, r, stride, out);
}

std::size_t pieces_at_or_below(const std::vector<double>& cumulative, double r) {
  std::size_t out;
  search_in_lanes<1>(cumulative, &r, 1, &out);
  return out;
}

SampleResult throw_darts(const SampleDomain& domain, const std::vector<Vec3>& seeds, const SamplerOptions& options,
                         RandomStream& rng, const ScoreFunction& score, const PruneFunction& prune) {
  SampleResult best;
  int successes = 0;
  auto consider = [&](Vec3 p) {
    ++best.darts;
    double s = score(p);
    if (!std::isfinite(s)) return;
    ++successes;
    if (!best.found || s > best.score) {
      best.found = true;
      best.point = p;
      best.score = s;
    }
  };
  for (Vec3 s : seeds) consider(s);

  // The pool is the caller's domain until a refinement replaces it, and its
  // cumulative measure is recomputed only then.
  const SampleDomain* current = &domain;
  // Scratch kept per thread: a sample is a few microseconds, an allocation
  // a good part of one. (`domain` may not be one of these: it is the caller's.)
  thread_local SampleDomain refined, children, kept;
  thread_local std::vector<double> cumulative;
  thread_local std::vector<Vec3> darts;
  thread_local std::vector<double> draws;  // per dart: measure, then the piece's one or two coordinates
  thread_local std::vector<std::size_t> piece;
  double total = 0;
  bool measured = false;
  for (int level = 0; level <= options.levels && current->size() > 0; ++level) {
    const SampleDomain& pool = *current;
    if (!measured) {
      cumulative.resize(pool.size());
      total = 0;
      for (std::size_t i = 0; i < pool.size(); ++i) cumulative[i] = (total += piece_measure(pool, i));
      measured = true;
    }
    if (!(total > 0)) break;
    // The level's darts first, then their scores, and the darts in three
    // phases: the stream's numbers (in the order one dart at a time draws
    // them), the piece searches, four in lock step (one search is a chain
    // of dependent loads; four chains overlap), then the points. A pull at
    // the top effort throws ~600 darts on one pool: 1.12-1.20x per call
    // (ninety_kernel_bench), the same darts.
    const std::size_t count = static_cast<std::size_t>(options.darts);
    darts.resize(count);
    draws.resize(3 * count);
    piece.resize(count);
    for (std::size_t d = 0; d < count; ++d) {
      draws[3 * d] = rng.uniform() * total;
      draws[3 * d + 1] = rng.uniform();
      draws[3 * d + 2] = pool.arity == 3 ? rng.uniform() : 0.0;
    }
    std::size_t d = 0;
    for (; d + 4 <= count; d += 4) {
      std::size_t found[4];
      pieces_at_or_below4(cumulative, &draws[3 * d], 3, found);
      for (int j = 0; j < 4; ++j) piece[d + j] = std::min(found[j], pool.size() - 1);
    }
    for (; d < count; ++d) piece[d] = std::min(pieces_at_or_below(cumulative, draws[3 * d]), pool.size() - 1);
    for (d = 0; d < count; ++d) darts[d] = point_in_piece(pool, piece[d], draws[3 * d + 1], draws[3 * d + 2]);
    for (const Vec3& dart : darts) consider(dart);
    if (successes >= options.successes || level == options.levels) break;
    // Without an exclusion test, splitting would not change where darts land.
    if (!prune && pool.arity == 3) continue;

    // Refine: split every piece, drop children no point of which can be acceptable.
    children.clear();
    children.arity = pool.arity;
    children.points.reserve(pool.points.size() * 4);
    for (std::size_t i = 0; i < pool.size(); ++i) {
      const Vec3* p = &pool.points[i * static_cast<std::size_t>(pool.arity)];
      if (pool.arity == 2) {
        Vec3 m = mid(p[0], p[1]);
        children.points.insert(children.points.end(), {p[0], m, m, p[1]});
        continue;
      }
      Vec3 m01 = mid(p[0], p[1]), m12 = mid(p[1], p[2]), m20 = mid(p[2], p[0]);
      const Vec3 kids[4][3] = {{p[0], m01, m20}, {m01, p[1], m12}, {m20, m12, p[2]}, {m01, m12, m20}};
      for (const auto& k : kids)
        if (!prune || !prune(k[0], k[1], k[2])) children.points.insert(children.points.end(), {k[0], k[1], k[2]});
    }
    // Keep the pool bounded: take an evenly spread subset.
    const std::size_t cap = static_cast<std::size_t>(options.max_pool);
    if (children.size() > cap) {
      kept.clear();
      kept.arity = children.arity;
      const std::size_t offset = rng.next() % children.size();
      for (std::size_t j = 0; j < cap; ++j) {
        std::size_t i = (offset + j * children.size() / cap) % children.size();
        const Vec3* p = &children.points[i * static_cast<std::size_t>(children.arity)];
        kept.points.insert(kept.points.end(), p, p + children.arity);
      }
      children.points.swap(kept.points);
    }
    refined.arity = children.arity;
    refined.points.swap(children.points);
    current = &refined;
    measured = false;
  }
  return best;
}

}  // namespace ninety
