// PatchFeatures: the local features of one bad triangle (one patch) that the
// per-patch scheduler's net sees: its angles and edge ratio, the valences of
// its vertices, whether it touches the boundary, how many of its neighbours
// are bad, its own failure history (which operators already failed on this
// triangle, and on its vertices, since they last moved), and a little global
// context (the engine's effort level, the pass, the vertex budget, the
// fraction of obtuse triangles left). All in roughly [0, 1].
//
// The failure history is kept by slot and stamped with the positions it was
// recorded at: a vertex that moved, or a slot reused by a new vertex, starts
// with a clean history, so a stale record never leaks into a new situation.
#pragma once
#include <array>
#include <cstdint>
#include <string>
#include <unordered_map>
#include <vector>

#include "engine/schedule.h"
#include "mesh/corner_mesh.h"
#include "rl/mlp.h"

namespace ninety::rl {

class PatchFeatures {
 public:
  static constexpr int kSize = 14 + 2 * kOperatorCount;
  static std::vector<std::string> names();

  // A new run (forget every history).
  void reset();
  // The global context of the coming pass. `input_vertices` is the run's
  // input vertex count and `vertex_budget` RemeshOptions::vertex_budget.
  void begin_pass(const ScheduleState& state, int64_t input_vertices, double vertex_budget);
  // One column per candidate (kSize x candidates). Remembers the
  // candidates' vertices for record().
  Matrix compute(const CornerMesh& mesh, const std::vector<int32_t>& candidates);
  // Which operators the vertex budget lets act right now (1 = allowed).
  Vector allowed(const CornerMesh& mesh) const;
  // Candidate `index` of the last compute() was attempted with `op`.
  void record(const CornerMesh& mesh, std::size_t index, Operator op, bool ok);

 private:
  struct VertexHistory {
    double x = 0, y = 0, z = 0;
    uint32_t epoch = 0;  // 0: never recorded; +1 each time it starts afresh
    std::array<uint8_t, kOperatorCount> failed{};
  };
  struct FaceHistory {
    std::array<int32_t, 3> v{-1, -1, -1};
    std::array<uint32_t, 3> epoch{};  // of the vertices' histories when recorded
    std::array<uint8_t, kOperatorCount> failed{};
  };
  // The history of vertex v if it is still where it was recorded, else null.
  const VertexHistory* vertex_history(const CornerMesh& mesh, int32_t v) const;
  bool face_history_valid(const CornerMesh& mesh, int32_t t) const;

  // Kept only for the vertices and faces where an attempt failed: most of a
  // big mesh never has a bad triangle after the first passes, so dense
  // arrays would cost ~70 bytes per triangle (the engine's whole budget is
  // 300) for nothing. Only looked up, never iterated: no order to depend on.
  std::unordered_map<int32_t, VertexHistory> vertices_;
  std::unordered_map<int32_t, FaceHistory> faces_;
  std::vector<std::array<int32_t, 4>> candidates_;  // face, then its three vertices
  ScheduleState state_;
  int64_t input_vertices_ = 1;
  double vertex_budget_ = 0.04;
};

}  // namespace ninety::rl
