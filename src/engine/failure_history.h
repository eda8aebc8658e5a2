// FailureHistory: how many attempts on each bad triangle have failed.
//
// The round-level effort (ScheduleState::effort) rises only when a whole
// round makes little progress, so on a big mesh the few hundred triangles
// that resist the cheap moves are retried cheaply for dozens of rounds while
// the easy ones around them keep the round's progress just above the bar.
// Counting failures per triangle lets the pass driver give a triangle that
// has failed a whole round of operators the effort a stuck round would get,
// at once and only for it.
//
// A record is kept by face slot and stamped with the triangle's corners: a
// slot rewritten by a topology edit starts with a clean history. Writes happen
// in the serial settle step of a pass, reads in the parallel attempts, so the
// history is the same with any thread count.
#pragma once
#include <array>
#include <cstdint>
#include <unordered_map>

#include "mesh/corner_mesh.h"

namespace ninety {

class FailureHistory {
 public:
  // Failed attempts on triangle t as it is now (0 without a record).
  int32_t failures(const CornerMesh& mesh, int32_t t) const;
  // One more failed attempt on t.
  void failed(const CornerMesh& mesh, int32_t t);
  // t is fixed or gone: drop its record.
  void forget(int32_t t) { records_.erase(t); }
  // Drops the records of slots that are dead or now hold another triangle.
  void prune(const CornerMesh& mesh);
  std::size_t size() const { return records_.size(); }

 private:
  struct Record {
    std::array<int32_t, 3> corners;
    int32_t count;
  };
  static std::array<int32_t, 3> corners_of(const CornerMesh& mesh, int32_t t) {
    return {mesh.V[3 * t], mesh.V[3 * t + 1], mesh.V[3 * t + 2]};
  }
  std::unordered_map<int32_t, Record> records_;
};

}  // namespace ninety
