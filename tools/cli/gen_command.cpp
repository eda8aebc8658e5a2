// `ninety gen KIND --size N -o OUT`: generated meshes for tests and
// benchmarks (see tools/generate): marching-cubes isosurfaces of implicit
// shapes, jittered subdivisions of a given mesh, and open surfaces; any of
// them with holes punched (--holes N, up to --hole-faces faces each).
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "arguments.h"
#include "commands.h"
#include "generate/implicit_shapes.h"
#include "generate/jitter.h"
#include "generate/open_surfaces.h"
#include "generate/punch_holes.h"
#include "generate/subdivide.h"
#include "io/read_mesh.h"
#include "io/write_mesh.h"
#include "mesh/input_error.h"
#include "quality/mesh_validation.h"

namespace ninety::cli {

namespace {

FlatMesh generate_kind(const std::string& kind, std::size_t size, uint64_t seed, const Arguments& args) {
  const double target = static_cast<double>(size);
  if (auto shape = generate::shape_from_name(kind == "gyroid" ? "gyroid_ball" : kind))
    return generate::shape_by_triangle_count(*shape, size, seed);
  if (kind == "subdivide") {
    const std::string in = args.text("input", "");
    if (in.empty()) throw InputError("gen subdivide needs --input MESH");
    std::vector<int32_t> face_lines;
    FlatMesh mesh = read_mesh(in, &face_lines);
    validate_mesh(mesh, in, &face_lines);
    int levels = 0;
    while (static_cast<double>(mesh.num_faces()) * std::pow(4.0, levels) < target * 0.75) ++levels;
    return generate::subdivide_midpoint(mesh, levels);
  }
  if (kind == "planar-holes") {
    const double edge = std::clamp(std::sqrt(4.7 / target), 2e-4, 0.1);
    return generate::planar_polygon_with_holes(edge, seed);
  }
  if (kind == "hemisphere") return generate::hemisphere(std::max(1, static_cast<int>(std::sqrt(target / 4))), seed);
  if (kind == "cylinder") {
    const int around = std::max(3, static_cast<int>(std::sqrt(target / 2)));
    return generate::open_cylinder(around, std::max(1, static_cast<int>(target / (2.0 * around))), seed);
  }
  throw InputError("gen: unknown kind '" + kind +
                   "' (sphere, torus, blobs, gyroid, subdivide, planar-holes, hemisphere, cylinder)");
}

}  // namespace

int gen_command(int argc, char** argv) {
  Arguments args(argc, argv, 2, {"output", "size", "seed", "jitter", "input", "holes", "hole-faces"}, {});
  if (args.positional().size() != 1) throw InputError("gen needs a kind (ninety gen KIND --size N -o OUT)");
  const std::string out = args.text("output", "");
  if (out.empty()) throw InputError("gen needs an output file: -o OUT");
  const auto size = static_cast<std::size_t>(args.integer("size", 100000, 8, 400000000));
  const uint64_t seed = args.unsigned_integer("seed", 1);
  const double jitter = args.number("jitter", 0.0, 0.0, 0.45);
  const int holes = static_cast<int>(args.integer("holes", 0, 0, 10000000));
  const int hole_faces = static_cast<int>(args.integer("hole-faces", 40, 1, 10000000));
  if (args.has("input")) check_output_differs_from_input(args.text("input", ""), out);
  FlatMesh mesh = generate_kind(args.positional()[0], size, seed, args);
  if (jitter > 0) generate::jitter_vertices(mesh, jitter, seed);
  // Then an open scan's holes, on any kind.
  if (holes > 0) generate::punch_holes(mesh, holes, hole_faces, seed);
  write_mesh(out, mesh);
  std::printf("%s: %zu vertices, %zu triangles\n", out.c_str(), mesh.num_vertices(), mesh.num_faces());
  return 0;
}

}  // namespace ninety::cli
