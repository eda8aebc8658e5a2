// Feature edges: where the surface turns sharply (a machined part's
// creases), kept as they are.
//
// An interior edge is a feature when the normals of its two triangles differ
// by more than `feature_angle` degrees (180: none). Both ends of every
// feature edge are pinned (no operator moves or removes a pinned vertex)
// and the edge is kept (CornerMesh::edge_is_kept: the void builders and the
// flip refuse to remove it), so every feature edge of the input is an edge
// of the output and the feature lines come out exactly. Other edges between
// feature vertices may go.
//
// Inputs: the corner table (an oriented manifold), the angle. Returns what
// was found.
#pragma once
#include <cstdint>
#include <utility>
#include <vector>

#include "mesh/corner_mesh.h"

namespace ninety {

struct FeatureSummary {
  int64_t edges = 0;     // feature edges
  int64_t vertices = 0;  // their ends, each once
};

// The feature edges themselves, each once as (from, to) of one of its triangles.
std::vector<std::pair<int32_t, int32_t>> feature_edges(const CornerMesh& mesh, double feature_angle);

// Pins the ends (kPinnedOnFeature, unless pinned already) and fills
// mesh.kept_edges.
FeatureSummary keep_feature_edges(CornerMesh& mesh, double feature_angle);

}  // namespace ninety
