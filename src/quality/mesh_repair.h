// repair_mesh: turns a mesh as scanners and modellers write it into an
// oriented manifold the engine can remesh, by documented rules that drop no
// part of the surface, and says what it repaired (README: "Real meshes").
//
// Rules, in order:
//   1. A face with a repeated vertex index is dropped (it has no area).
//   2. A face on the same three vertices as an earlier one (in either
//      orientation) is dropped: the first stays.
//   3. A zero-area face (validate_mesh's test) is removed without a hole:
//      a needle (its shortest side below kNeedleRatio of its longest) by
//      collapsing that side onto its lower-numbered end, which is an input
//      vertex, so every vertex stays on the input surface; a cap (a vertex
//      on the opposite side) by flipping that side with the face across;
//      a cap whose long side is on the boundary is dropped (the boundary
//      then runs through its third vertex). What no rule applies to stays.
//   4. Each connected sheet is oriented as the majority of its faces are;
//      where no orientation is consistent (a Moebius band) the edge where
//      the orientations meet becomes a seam.
//   5. An edge with three or more faces is a seam: each face keeps it as a
//      boundary edge of its own sheet.
//   6. A vertex whose faces form several fans (across the non-seam edges)
//      is split, one copy per fan, the first fan keeping the vertex.
// The ends of every seam and every split vertex are pinned: the engine
// neither moves nor removes them and never splits a seam edge, so when the
// copies are welded back (weld_repaired) the seams and pinch points come
// out exactly as they were. Unreferenced vertices are counted (the engine
// drops them).
//
// A mesh without defects (mesh_has_defects false) costs one parallel scan
// and comes back unchanged, with no vertex pinned.
#pragma once
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "mesh/flat_mesh.h"

namespace ninety {

// A zero-area face whose shortest side is below this share of its longest
// is a needle (collapsed), else a cap (flipped).
constexpr double kNeedleRatio = 1e-3;

struct RepairCounts {
  int64_t repeated_vertex_faces = 0;  // dropped (rule 1)
  int64_t duplicate_faces = 0;        // dropped (rule 2)
  int64_t zero_area_faces = 0;        // zero-area faces in the input (rule 3)
  int64_t needles_collapsed = 0;      // sides collapsed (rule 3)
  int64_t caps_flipped = 0;           // long sides flipped (rule 3)
  int64_t boundary_caps_dropped = 0;  // (rule 3)
  int64_t zero_area_left = 0;         // zero-area faces no rule applied to
  int64_t reoriented_faces = 0;       // (rule 4)
  int64_t orientation_seams = 0;      // edges (rule 4)
  int64_t non_manifold_edges = 0;     // seams (rule 5)
  int64_t split_vertices = 0;         // vertices given more copies (rule 6)
  int64_t vertex_copies = 0;          // copies added (rule 6)
  int64_t pinned_vertices = 0;        // of the repaired mesh
  int64_t unreferenced_vertices = 0;  // in no face, dropped by the engine
  // Whether anything was repaired (the unreferenced vertices aside).
  bool any() const;
};

struct RepairedMesh {
  FlatMesh mesh;  // an oriented manifold; the input's vertices first, then the copies
  // Per vertex of `mesh`: the input vertex it stands for (itself for the
  // input's own).
  std::vector<int32_t> source_vertex;
  std::vector<uint8_t> pinned;  // per vertex of `mesh`, 1 = pinned; empty when none is
  RepairCounts counts;
  // The smallest angle over the faces of `mesh` with non-zero area
  // (degrees): the floor of the default contract.
  double min_angle = 0;
};

// Throws InputError (validate_mesh_meaning's messages) for a mesh with no
// sensible meaning: no faces, NaN or infinite coordinates, indices out of
// range. `face_lines` (may be null) locates those messages as in
// validate_mesh.
RepairedMesh repair_mesh(FlatMesh input, const std::string& source,
                         const std::vector<int32_t>* face_lines = nullptr);

// The engine's result with the copies welded back into the vertices they
// stand for: `result_index` gives, per vertex of repaired.mesh, its index
// in `result` or -1 (Remesher::result_index_of_input_vertices). The copies'
// entries leave the vertex list; the order is otherwise kept.
FlatMesh weld_repaired(FlatMesh result, const std::vector<int32_t>& result_index, const RepairedMesh& repaired);

// "repaired: 38 vertices split, ..." (the kinds that occurred), "" when none.
std::string repair_summary(const RepairCounts& counts);
// Every kind under its name (as in the report's "repairs"), in one order.
std::vector<std::pair<std::string, int64_t>> repair_counts_by_name(const RepairCounts& counts);
nlohmann::json repairs_to_json(const RepairCounts& counts);

}  // namespace ninety
