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
#include "generate/machined_parts.h"
#include "generate/open_surfaces.h"
#include "generate/punch_holes.h"
#include "generate/subdivide.h"
#include "io/read_mesh.h"
#include "io/write_mesh.h"
#include "mesh/input_error.h"
#include "quality/mesh_validation.h"

namespace ninety::cli {

namespace {

// Midpoint subdivision to about `target` triangles.
FlatMesh subdivided_to(const FlatMesh& mesh, double target) {
  int levels = 0;
  while (static_cast<double>(mesh.num_faces()) * std::pow(4.0, levels) < target * 0.75) ++levels;
  return generate::subdivide_midpoint(mesh, levels);
}

bool is_machined_part(const std::string& kind) { return kind == "box" || kind == "capped-cylinder"; }

FlatMesh generate_kind(const std::string& kind, std::size_t size, uint64_t seed, const std::string& in) {
  const double target = static_cast<double>(size);
  if (auto shape = generate::shape_from_name(kind == "gyroid" ? "gyroid_ball" : kind))
    return generate::shape_by_triangle_count(*shape, size, seed);
  if (kind == "subdivide") {
    if (in.empty()) throw InputError("gen subdivide needs --input MESH");
    std::vector<int32_t> face_lines;
    FlatMesh mesh = read_mesh(in, &face_lines);
    validate_mesh(mesh, in, &face_lines);
    return subdivided_to(mesh, target);
  }
  if (kind == "box") return subdivided_to(generate::bevelled_box(0.2), target);
  if (kind == "capped-cylinder") return subdivided_to(generate::capped_cylinder(48), target);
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
                   "' (sphere, torus, blobs, gyroid, subdivide, planar-holes, hemisphere, cylinder, box, "
                   "capped-cylinder)");
}

}  // namespace

int gen_command(int argc, char** argv) {
  std::string out, in;
  int64_t size = 100000;
  uint64_t seed = 1;
  double jitter = 0.0;
  int holes = 0, hole_faces = 40;
  Arguments args("gen", "Generated meshes for tests and benchmarks.", "KIND --size N -o OUT [OPTIONS]");
  args.positional("KIND",
                  "sphere, torus, blobs, gyroid, subdivide, planar-holes, hemisphere, cylinder, "
                  "box or capped-cylinder (machined parts: subdivided, jittered within their faces)");
  args.text("-o,--output", out, "OUT", "the mesh written (.obj, .ply, .off or .stl)");
  args.integer("--size", size, 8, 400000000, "about this many triangles");
  args.unsigned_integer("--seed", seed, "the seed of the random choices");
  args.number("--jitter", jitter, 0.0, 0.45, "A", "move the vertices at random by up to this");
  args.text("--input", in, "MESH", "the mesh that subdivide subdivides");
  args.integer("--holes", holes, 0, 10000000, "punch this many holes");
  args.integer("--hole-faces", hole_faces, 1, 10000000, "faces per hole at most");
  if (!args.parse(argc, argv)) return 0;
  if (args.positional().size() != 1) throw InputError("gen needs a kind (ninety gen KIND --size N -o OUT)");
  if (out.empty()) throw InputError("gen needs an output file: -o OUT");
  if (args.given("--input")) check_output_differs_from_input(in, out);
  const std::string& kind = args.positional()[0];
  FlatMesh mesh = generate_kind(kind, static_cast<std::size_t>(size), seed, in);
  // A machined part is scan-like by default, its creases and bevels exact.
  if (is_machined_part(kind)) {
    generate::jitter_vertices(mesh, args.given("--jitter") ? jitter : 0.3, seed, true);
  } else if (jitter > 0) {
    generate::jitter_vertices(mesh, jitter, seed);
  }
  // Then an open scan's holes, on any kind.
  if (holes > 0) generate::punch_holes(mesh, holes, hole_faces, seed);
  write_mesh(out, mesh);
  std::printf("%s: %zu vertices, %zu triangles\n", out.c_str(), mesh.num_vertices(), mesh.num_faces());
  return 0;
}

}  // namespace ninety::cli
