// `ninety stats IN [--json]`: counts, angles, histogram and topology of a mesh.
#include <cstdio>

#include "arguments.h"
#include "commands.h"
#include "io/read_mesh.h"
#include "mesh/input_error.h"
#include "quality/mesh_stats.h"

namespace ninety::cli {

int stats_command(int argc, char** argv) {
  Arguments args(argc, argv, 2, {"max-angle"}, {"json"});
  if (args.positional().size() != 1) throw InputError("stats needs exactly one input mesh (ninety stats IN)");
  const std::string in = args.positional()[0];
  const double max_angle = args.number("max-angle", 90.0, 1.0, 180.0);
  MeshStats stats = compute_stats(read_mesh(in), max_angle);
  if (args.has("json")) {
    nlohmann::json j = stats_to_json(stats);
    j["file"] = in;
    std::printf("%s\n", j.dump(2).c_str());
  } else {
    std::printf("%s\n%s", in.c_str(), stats_to_text(stats).c_str());
  }
  return 0;
}

}  // namespace ninety::cli
