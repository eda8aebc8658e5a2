// check_contract: verifies, on meshes as read back from files, the quality
// contract of a run (DESIGN.md): every angle within [min_angle, max_angle]
// (tolerance 1e-9 degrees), every output vertex within 1e-6 of the input's
// bounding-box diagonal from the input surface, the same topology class
// (components, genus, boundary loops, manifold, oriented), output boundary
// vertices on the input boundary and the input's boundary corners kept.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "mesh/flat_mesh.h"
#include "quality/mesh_repair.h"

namespace ninety {

struct ContractCheck {
  bool ok = true;
  std::vector<std::string> violations;  // one line each, the first few of a kind
  double max_angle = 0, min_angle = 180;
  int64_t above_max = 0, below_min = 0;
  double max_distance = 0;           // to the input surface, relative to its bbox diagonal
  double max_boundary_distance = 0;  // of output boundary vertices to the input boundary, relative
  // Of the input (its vertices, side midpoints and face centroids) to the
  // output surface, relative: how far the output strays; large where part
  // of the surface was dropped.
  double max_reverse_distance = 0;
  // Of the input's feature lines (ContractBounds::feature_angle; points
  // along each feature edge) to the output surface, relative: how well the
  // creases were kept.
  int64_t feature_edges = 0;
  double max_feature_distance = 0;
  // Interior edges of the output whose opposite angles sum above 180
  // degrees (a violation with ContractBounds::delaunay), and the largest
  // turn between neighbouring triangles' normals before and after.
  int64_t non_delaunay_edges = 0;
  double max_turn_in = 0, max_turn_out = 0;
  RepairCounts repairs;  // what the repair of the input did (the engine ran on its result)
  int64_t corners_missing = 0;
  double vertex_ratio = 1;  // output / input vertices
};

struct ContractBounds {
  double max_angle = 90.0;
  double min_angle = -1.0;  // negative: the input's own minimum angle
  double angle_tolerance = 1e-9;
  double distance_tolerance = 1e-6;  // relative to the bbox diagonal
  double corner_angle = 30.0;        // boundary turning angle that makes a corner
  // Relative to the bbox diagonal: beyond it the output dropped part of the
  // input. Loose, as sharp features are not kept yet (a coarse mesh's tips
  // are cut by a few hundredths).
  double reverse_distance_tolerance = 0.05;
  double feature_angle = 60.0;  // degrees: the feature edges measured (mesh/feature_edges.h)
  bool delaunay = false;        // every interior edge of the output locally Delaunay (1e-9 degrees)
};

ContractCheck check_contract(const FlatMesh& input, const FlatMesh& output, const ContractBounds& bounds = {});
nlohmann::json contract_to_json(const ContractCheck& check);

}  // namespace ninety
