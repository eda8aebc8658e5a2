// `ninety stats IN [--json]`: counts, angles, histogram and topology of a mesh.
#include <cstdio>
#include <optional>

#include "arguments.h"
#include "commands.h"
#include "io/read_mesh.h"
#include "mesh/input_error.h"
#include "quality/mesh_repair.h"
#include "quality/mesh_stats.h"

namespace ninety::cli {

int stats_command(int argc, char** argv) {
  double max_angle = 90.0;
  bool json = false;
  Arguments args("stats", "Counts, angles, a histogram and the topology of a mesh.", "IN [OPTIONS]");
  args.positional("IN", "the mesh (.obj, .ply, .off or .stl)");
  args.number("--max-angle", max_angle, 1.0, 180.0, "DEG", "count the angles above this as obtuse");
  args.flag("--json", json, "print JSON instead of text");
  if (!args.parse(argc, argv)) return 0;
  if (args.positional().size() != 1) throw InputError("stats needs exactly one input mesh (ninety stats IN)");
  const std::string in = args.positional()[0];
  const FlatMesh mesh = read_mesh(in);
  MeshStats stats = compute_stats(mesh, max_angle);
  // What remesh would repair; nothing for a mesh it would refuse (NaN
  // coordinates), whose counts are shown all the same.
  std::optional<RepairCounts> repairs;
  try {
    repairs = repair_mesh(mesh, in).counts;
  } catch (const InputError&) {
  }
  if (json) {
    nlohmann::json j = stats_to_json(stats);
    j["file"] = in;
    if (repairs) j["repairs"] = repairs_to_json(*repairs);
    std::printf("%s\n", j.dump(2).c_str());
  } else {
    std::printf("%s\n%s", in.c_str(), stats_to_text(stats).c_str());
    if (repairs && (repairs->any() || repairs->unreferenced_vertices > 0))
      std::printf("repairs remesh makes: %s\n", repair_summary(*repairs).c_str());
  }
  return 0;
}

}  // namespace ninety::cli
