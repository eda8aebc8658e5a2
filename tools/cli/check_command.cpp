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
  ContractBounds bounds;
  bounds.max_angle = 90.0;
  bool json = false;
  Arguments args("check", "Verifies the quality contract of OUT against IN: exit 0 when it holds, 1 when not.",
                 "IN OUT [OPTIONS]");
  args.positional("IN", "the input mesh");
  args.positional("OUT", "the remeshed mesh");
  args.number("--max-angle", bounds.max_angle, 1.0, 180.0, "DEG", "the largest angle allowed");
  args.number_or_auto("--min-angle", bounds.min_angle, 0.0, 60.0,
                      "the smallest angle allowed; auto: the input's smallest");
  args.number("--feature-angle", bounds.feature_angle, 0.0, 180.0, "DEG",
              "the feature lines whose distance to OUT is reported: edges whose normals turn more");
  args.flag("--delaunay", bounds.delaunay, "also require every interior edge of OUT to be locally Delaunay");
  args.flag("--json", json, "print JSON instead of text");
  if (!args.parse(argc, argv)) return 0;
  if (args.positional().size() != 2) throw InputError("check needs the input and the output mesh (ninety check IN OUT)");
  const FlatMesh input = read_mesh(args.positional()[0]), output = read_mesh(args.positional()[1]);
  const ContractCheck c = check_contract(input, output, bounds);
  if (json) {
    std::printf("%s\n", contract_to_json(c).dump(2).c_str());
  } else {
    std::printf("%s: %s (angles %.12g .. %.12g, distance %.3g diagonals, vertices x%.4f)\n",
                args.positional()[1].c_str(), c.ok ? "contract holds" : "CONTRACT BROKEN", c.min_angle, c.max_angle,
                c.max_distance, c.vertex_ratio);
    // The contract bounds the first distance; these say how far the output strays.
    std::printf("  input to output: %.3g diagonals; feature lines (%lld edges above %g degrees): %.3g\n",
                c.max_reverse_distance, static_cast<long long>(c.feature_edges), bounds.feature_angle,
                c.max_feature_distance);
    std::printf("  largest turn between neighbouring triangles: %.3f -> %.3f degrees; %lld edges not locally Delaunay\n",
                c.max_turn_in, c.max_turn_out, static_cast<long long>(c.non_delaunay_edges));
    for (const auto& v : c.violations) std::printf("  %s\n", v.c_str());
  }
  return c.ok ? 0 : 1;
}

}  // namespace ninety::cli
