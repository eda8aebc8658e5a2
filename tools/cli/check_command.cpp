// `ninety check IN OUT`: verifies the quality contract of OUT against IN, as
// read from the files; exit 0 when it holds, 1 when it does not.
#include <cstdio>

#include "arguments.h"
#include "commands.h"
#include "io/read_mesh.h"
#include "mesh/input_error.h"
#include "quality/contract_check.h"

namespace ninety::cli {

int check_command(int argc, char** argv) {
  Arguments args(argc, argv, 2, {"max-angle", "min-angle", "feature-angle"}, {"json"});
  if (args.positional().size() != 2) throw InputError("check needs the input and the output mesh (ninety check IN OUT)");
  ContractBounds bounds;
  bounds.max_angle = args.number("max-angle", 90.0, 1.0, 180.0);
  const std::string min_text = args.text("min-angle", "auto");
  bounds.min_angle = min_text == "auto" ? -1.0 : args.number("min-angle", 0.0, 0.0, 60.0);
  bounds.feature_angle = args.number("feature-angle", bounds.feature_angle, 0.0, 180.0);
  const FlatMesh input = read_mesh(args.positional()[0]), output = read_mesh(args.positional()[1]);
  const ContractCheck c = check_contract(input, output, bounds);
  if (args.has("json")) {
    std::printf("%s\n", contract_to_json(c).dump(2).c_str());
  } else {
    std::printf("%s: %s (angles %.12g .. %.12g, distance %.3g diagonals, vertices x%.4f)\n",
                args.positional()[1].c_str(), c.ok ? "contract holds" : "CONTRACT BROKEN", c.min_angle, c.max_angle,
                c.max_distance, c.vertex_ratio);
    // The contract bounds the first distance; these say how far the output strays.
    std::printf("  input to output: %.3g diagonals; feature lines (%lld edges above %g degrees): %.3g\n",
                c.max_reverse_distance, static_cast<long long>(c.feature_edges), bounds.feature_angle,
                c.max_feature_distance);
    for (const auto& v : c.violations) std::printf("  %s\n", v.c_str());
  }
  return c.ok ? 0 : 1;
}

}  // namespace ninety::cli
