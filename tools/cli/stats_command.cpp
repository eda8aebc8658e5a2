// `ninety stats IN [--json]`: counts, angles, histogram and topology of a mesh.
#include <cstdio>
#include <optional>

#include "arguments.h"
#include "commands.h"
#include "io/read_mesh.h"
#include "mesh/corner_mesh.h"
#include "mesh/feature_edges.h"
#include "mesh/input_error.h"
#include "quality/mesh_repair.h"
#include "quality/mesh_stats.h"

namespace ninety::cli {

int stats_command(int argc, char** argv) {
  double max_angle = 90.0, feature_angle = 60.0;
  bool json = false;
  Arguments args("stats", "Counts, angles, a histogram and the topology of a mesh.", "IN [OPTIONS]");
  args.positional("IN", "the mesh (.obj, .ply, .off or .stl)");
  args.number("--max-angle", max_angle, 1.0, 180.0, "DEG", "count the angles above this as obtuse");
  args.number("--feature-angle", feature_angle, 0.0, 180.0, "DEG",
              "count the edges whose triangles' normals turn more than this as features");
  args.flag("--json", json, "print JSON instead of text");
  if (!args.parse(argc, argv)) return 0;
  if (args.positional().size() != 1) throw InputError("stats needs exactly one input mesh (ninety stats IN)");
  const std::string in = args.positional()[0];
  const FlatMesh mesh = read_mesh(in);
  MeshStats stats = compute_stats(mesh, max_angle);
  // What remesh would repair; nothing for a mesh it would refuse (NaN
  // coordinates), whose counts are shown all the same.
  std::optional<RepairCounts> repairs;
  int64_t features = -1;  // feature edges of the repaired mesh (mesh/feature_edges.h)
  try {
    const RepairedMesh repaired = repair_mesh(mesh, in);
    repairs = repaired.counts;
    features = static_cast<int64_t>(feature_edges(CornerMesh::from_flat(repaired.mesh), feature_angle).size());
  } catch (const InputError&) {
  }
  if (json) {
    nlohmann::json j = stats_to_json(stats);
    j["file"] = in;
    if (repairs) j["repairs"] = repairs_to_json(*repairs);
    if (features >= 0) j["feature_edges"] = {{"angle", feature_angle}, {"edges", features}};
    std::printf("%s\n", j.dump(2).c_str());
  } else {
    std::printf("%s\n%s", in.c_str(), stats_to_text(stats).c_str());
    if (repairs && (repairs->any() || repairs->unreferenced_vertices > 0))
      std::printf("repairs remesh makes: %s\n", repair_summary(*repairs).c_str());
    if (features >= 0)
      std::printf("feature edges (normals turning more than %g degrees): %lld\n", feature_angle,
                  static_cast<long long>(features));
  }
  return 0;
}

}  // namespace ninety::cli
