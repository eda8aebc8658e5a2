// PatchChooser: an optional per-candidate operator choice for a pass. A
// pass normally applies one operator to every bad triangle; with a chooser
// (Schedule::patch_chooser) the pass asks it, once per chunk of candidates
// and before the chunk is colored, which operator each candidate gets, and
// reports every attempt back in patch order. Both calls happen outside the
// parallel part, so a chooser needs no locking and, as long as it is
// deterministic itself, the pass stays independent of the thread count.
#pragma once
#include <cstdint>
#include <vector>

#include "kernels/operator.h"
#include "mesh/corner_mesh.h"

namespace ninety {

class PatchChooser {
 public:
  virtual ~PatchChooser() = default;
  // `ops` has one entry per candidate, filled with the pass's operator;
  // overwrite the entries to choose per candidate (worst candidates first).
  virtual void choose(const CornerMesh& mesh, const std::vector<int32_t>& candidates, std::vector<Operator>& ops) = 0;
  // Candidate `index` of the last choose() was attempted with `op`; `ok`:
  // the operator (or the engine's escapes after it) committed a fix.
  // Candidates never attempted (fixed by a neighbour first, deferred to
  // the next chunk, or blocked by the vertex budget) are not reported.
  virtual void attempted(const CornerMesh& mesh, std::size_t index, Operator op, bool ok, int64_t darts) {
    (void)mesh, (void)index, (void)op, (void)ok, (void)darts;
  }
};

}  // namespace ninety
