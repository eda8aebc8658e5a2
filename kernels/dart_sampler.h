// DartSampler: throws random darts on the input-surface triangles under a
// void, keeps the best acceptable one, and refines the candidate pool (each
// triangle split in four, children wholly inside an exclusion region
// dropped) a bounded number of levels. On a boundary the pool is segments of
// the input boundary polyline instead, split in two.
#pragma once
#include <cstdint>
#include <functional>
#include <vector>

#include "mesh/random_stream.h"
#include "mesh/vec3.h"

namespace ninety {

struct SamplerOptions {
  int darts = 12;       // darts per refinement level
  int levels = 3;       // refinement levels after the first
  int successes = 3;    // stop once this many acceptable darts were found
  int max_pool = 384;   // cap on candidate pieces per level
};

// Candidate pieces: triangles (3 points each) or segments (2 points each).
struct SampleDomain {
  int arity = 3;
  std::vector<Vec3> points;
  std::size_t size() const { return points.size() / static_cast<std::size_t>(arity); }
  void clear() { points.clear(); }
};

struct SampleResult {
  bool found = false;
  Vec3 point;
  double score = 0;
  int64_t darts = 0;
};

using ScoreFunction = std::function<double(Vec3)>;             // -inf: not acceptable
using PruneFunction = std::function<bool(Vec3, Vec3, Vec3)>;   // true: piece wholly excluded

// How many entries of a nondecreasing array are <= r (std::upper_bound's
// index), without branches: the piece a dart at cumulative measure r lands in.
std::size_t pieces_at_or_below(const std::vector<double>& cumulative, double r);
// The same for r[0], r[stride], r[2 * stride], r[3 * stride], in lock step.
void pieces_at_or_below4(const std::vector<double>& cumulative, const double* r, std::size_t stride, std::size_t out[4]);

// `seeds` are deterministic candidates (e.g. the ring centroid projected on
// the surface) tried before any dart.
SampleResult throw_darts(const SampleDomain& domain, const std::vector<Vec3>& seeds, const SamplerOptions& options,
                         RandomStream& rng, const ScoreFunction& score, const PruneFunction& prune);

}  // namespace ninety
