// Mesh statistics: counts, topology (edges, boundary loops, components,
// Euler characteristic, genus) and angle quality (extremes, obtuse faces, a
// histogram), as a struct, as JSON, and as aligned text for people.
#pragma once
#include <cstddef>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "mesh/flat_mesh.h"

namespace ninety {

struct MeshStats {
  std::size_t vertices = 0;  // all vertices, isolated ones included
  std::size_t faces = 0;
  std::size_t isolated_vertices = 0;      // in no face
  std::size_t edges = 0;                  // distinct undirected edges
  std::size_t obtuse = 0;                 // faces with an angle > max_angle_deg + 1e-9
  std::size_t boundary_edges = 0;         // edges with exactly one face
  std::size_t non_manifold_edges = 0;     // edges with more than two faces
  std::size_t inconsistent_edges = 0;     // two faces walking the edge the same way
  std::size_t non_manifold_vertices = 0;  // vertices whose faces form > 1 fan
  std::size_t components = 0;             // face sets connected through shared vertices
  std::size_t boundary_loops = 0;         // closed chains of boundary edges
  // chi = V - E + F, V counting only vertices that are in some face (an
  // isolated vertex would otherwise add a phantom sphere).
  long euler_characteristic = 0;
  // Total genus of the surface, from chi = 2 * components - 2 * genus -
  // boundary_loops, i.e. genus = (2 * components - boundary_loops - chi) / 2;
  // for closed meshes (2 * components - chi) / 2. Exact for orientable
  // manifolds (sphere 0, torus 1, disc 0); a double because a non-manifold
  // or non-orientable mesh can make it a half-integer, which is then a
  // symptom rather than a genus.
  double genus = 0;
  double min_angle = 0;         // degrees, over all corners
  double max_angle = 0;         // degrees, over all corners
  double max_angle_limit = 90;  // the max_angle_deg the obtuse count used
  double obtuse_percent = 0;    // 100 * obtuse / faces
  // Corner angles in 18 bins of 10 degrees: bin i holds [10 i, 10 i + 10),
  // the last one also holds 180 exactly.
  std::vector<std::size_t> angle_histogram = std::vector<std::size_t>(18, 0);
  double bbox_diagonal = 0;  // over all vertices
};

// O(n log n) time (O(n) in practice) and a few bytes per corner of extra
// memory. Faces must index existing vertices (throws std::invalid_argument
// otherwise); anything else -- non-manifold, degenerate -- is counted, not
// rejected.
MeshStats compute_stats(const FlatMesh& mesh, double max_angle_deg = 90.0);

// Every field under its own name; the histogram as an array of counts.
nlohmann::json stats_to_json(const MeshStats& stats);

// Aligned "name  value" lines followed by the angle histogram with bars.
std::string stats_to_text(const MeshStats& stats);

}  // namespace ninety
