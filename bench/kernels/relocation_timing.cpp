// ninety_kernel_bench: the relocation kernel alone, on fixed inputs, timed
// per call. A whole remeshing run varies by up to 20% from run to run on a
// shared machine, far more than a kernel change of a few percent; the same
// calls on the same stars, repeated, vary by a few percent, so a kernel can
// be compared with its previous version before the whole run is measured.
//
// Inputs: a jittered subdivision of the bundled femur (mild, scan-like) and
// a marching-cubes sphere (slivers, half the triangles obtuse). Calls: for
// every bad triangle, its largest-angle vertex relocated in each mode a pass
// uses (strict; improving, its retry; and the attractor's non-worsening pull
// toward the ring's centre at the top effort's dart budget, the call that
// throws most of the darts of a marching-cubes run). A moved vertex is put
// back, so every repetition makes the same calls on the same stars.
//
// Output: JSON, per input and mode, the calls, how many found a point, the
// darts, and the median over --runs repetitions of the nanoseconds per
// call. With --baseline PATH, that binary (an older build of this program)
// and this one run in turn, one repetition per process, and each entry gets
// its ratio and whether both threw the same darts (the same work).
//
// usage: ninety_kernel_bench [--runs 7] [--data DIR] [--baseline PATH]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "generate/implicit_shapes.h"
#include "generate/jitter.h"
#include "generate/subdivide.h"
#include "io/read_mesh.h"
#include "kernels/operator.h"

using namespace ninety;
using json = nlohmann::json;

namespace {

struct Input {
  std::string name;
  FlatMesh flat;
};

// One input prepared as the engine prepares it: surface, corner table,
// boundary, bounds (the input's smallest angle as the floor), bad triangles.
struct Prepared {
  std::string name;
  std::unique_ptr<SurfaceIndex> surface;
  CornerMesh mesh;
  BoundaryTrack track;
  AngleBounds bounds;
  std::vector<int32_t> vertices;  // the largest-angle vertex of each bad triangle
  int rounds = 1;  // times over the vertices per repetition, for a few tenths of a second each
};

std::unique_ptr<Prepared> prepare(const Input& in) {
  auto p = std::make_unique<Prepared>();
  p->name = in.name;
  p->surface = std::make_unique<SurfaceIndex>(in.flat);
  p->mesh = CornerMesh::from_flat(in.flat);
  p->track.init(p->mesh, *p->surface);
  double min_angle = 180;
  for (int32_t t = 0; t < p->mesh.face_slots(); ++t) {
    double ang[3];
    triangle_angles(position(p->mesh, p->mesh.V[3 * t]), position(p->mesh, p->mesh.V[3 * t + 1]),
                    position(p->mesh, p->mesh.V[3 * t + 2]), ang);
    min_angle = std::min({min_angle, ang[0], ang[1], ang[2]});
  }
  p->bounds.max_angle = 90;
  p->bounds.min_angle = min_angle;
  p->bounds.finalize();
  const double cos_max = cos_degrees(90);
  for (int32_t t = 0; t < p->mesh.face_slots(); ++t) {
    const CornerMesh& m = p->mesh;
    if (!is_bad_triangle(position(m, m.V[3 * t]), position(m, m.V[3 * t + 1]), position(m, m.V[3 * t + 2]), cos_max))
      continue;
    const int32_t v = m.V[largest_angle_corner(m, t)];
    if (!m.is_boundary_vertex(v)) p->vertices.push_back(v);
  }
  // About 20,000 calls a repetition whatever the input: short timings are
  // mostly the machine's noise. Fixed by the input, so a baseline build
  // makes exactly the same calls.
  p->rounds = std::max<int>(1, static_cast<int>(20000 / std::max<std::size_t>(p->vertices.size(), 1)));
  return p;
}

enum class Mode { Strict, Improving, Pull };
const char* mode_name(Mode m) { return m == Mode::Strict ? "strict" : m == Mode::Improving ? "improving" : "pull"; }

struct Tally {
  int64_t calls = 0, found = 0, darts = 0;
  double seconds = 0;
};

// Every listed vertex relocated once in `mode`, each put back after.
Tally time_calls(Prepared& p, Mode mode) {
  Tally tally;
  SamplerOptions sampler;
  if (mode == Mode::Pull) {  // the top effort's budget (Remesher::plan_for, three doublings)
    sampler.darts <<= 3;
    sampler.levels += 3;
    sampler.successes += 3;
  }
  OperatorContext ctx{p.mesh, *p.surface, p.track, p.bounds, sampler};
  std::vector<int32_t> corners;
  const auto start = std::chrono::steady_clock::now();
  for (std::size_t k = 0; k < p.vertices.size() * static_cast<std::size_t>(p.rounds); ++k) {
    const std::size_t i = k % p.vertices.size();
    const int32_t v = p.vertices[i];
    const Vec3 old = position(p.mesh, v);
    RandomStream rng(1, 0x6b65726e, static_cast<uint64_t>(i), static_cast<uint64_t>(mode));
    bool found = false;
    if (mode == Mode::Pull) {
      // The attractor's pull (attractor_repeller.cpp): toward half way to
      // the ring's centre, refusing anything farther from the centre.
      Vec3 center;
      int32_t n = 0;
      p.mesh.corners_around(v, corners);
      for (int32_t c : corners) {
        center = center + position(p.mesh, p.mesh.V[CornerMesh::next(c)]);
        ++n;
      }
      center = (1.0 / n) * center;
      const double old_d = norm(old - center);
      const Vec3 target = old + 0.5 * (center - old);
      Preference prefer = [&](Vec3 q) {
        return norm(q - center) >= old_d ? -std::numeric_limits<double>::infinity() : -norm(q - target);
      };
      found = relocate_vertex(ctx, v, AcceptMode::NonWorsening, rng, prefer);
    } else {
      found = relocate_vertex(ctx, v, mode == Mode::Strict ? AcceptMode::Strict : AcceptMode::Improving, rng);
    }
    tally.found += found;
    p.mesh.x[v] = old.x;
    p.mesh.y[v] = old.y;
    p.mesh.z[v] = old.z;
  }
  tally.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  tally.calls = static_cast<int64_t>(p.vertices.size()) * p.rounds;
  tally.darts = ctx.darts;
  return tally;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

std::string arg(int argc, char** argv, const std::string& name, const std::string& fallback) {
  for (int i = 1; i + 1 < argc; ++i)
    if (name == argv[i]) return argv[i + 1];
  return fallback;
}

// One repetition of a build of this program: its entries.
bool run_child(const std::string& path, const std::string& data, json& out) {
  const std::string command = "'" + path + "' --runs 1 --data '" + data + "'";
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return false;
  std::string text;
  char buffer[4096];
  for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0;) text.append(buffer, n);
  if (pclose(pipe) != 0) return false;
  out = json::parse(text, nullptr, false);
  return !out.is_discarded() && out.contains("entries");
}

}  // namespace

int main(int argc, char** argv) {
  for (int i = 1; i < argc; i += 2) {
    const std::string a = argv[i];
    if ((a != "--runs" && a != "--data" && a != "--baseline") || i + 1 >= argc) {
      std::fprintf(stderr, "usage: ninety_kernel_bench [--runs 7] [--data DIR] [--baseline PATH]\n%s: %s\n", argv[0],
                   (a + (i + 1 >= argc ? " needs a value" : ": unknown option")).c_str());
      return 2;
    }
  }
  const std::string runs_text = arg(argc, argv, "--runs", "7");
  const int runs = std::atoi(runs_text.c_str());
  if (runs < 1 || runs_text.find_first_not_of("0123456789") != std::string::npos) {
    std::fprintf(stderr, "%s: --runs %s: expected a positive whole number\n", argv[0], runs_text.c_str());
    return 2;
  }
  const std::string data = arg(argc, argv, "--data", NINETY_SOURCE_DIR "/data");
  const std::string baseline = arg(argc, argv, "--baseline", "");
  // The children are started through the shell, each path in single quotes.
  for (const std::string& path : {std::string(argv[0]), data, baseline})
    if (path.find('\'') != std::string::npos) {
      std::fprintf(stderr, "%s: %s: a path with a single quote is not supported\n", argv[0], path.c_str());
      return 2;
    }

  // The entries, by input and mode; a repetition fills them in this order.
  const char* const input_names[] = {"femur_subdivided_jittered", "mc_sphere_30k"};
  const Mode modes[] = {Mode::Strict, Mode::Improving, Mode::Pull};
  struct Entry {
    std::string input, mode;
    Tally first;
    std::vector<double> ns, baseline_ns;
    int64_t baseline_darts = -1;
  };
  std::vector<Entry> entries;
  for (const char* name : input_names)
    for (Mode m : modes) entries.push_back({name, mode_name(m), {}, {}, {}, -1});

  if (baseline.empty()) {
    // Timed here. (With a baseline, the children time; this process only
    // starts them, so it neither builds the inputs nor warms them up.)
    std::vector<Input> inputs;
    try {
      FlatMesh femur = read_mesh(data + "/fd_femur.obj");
      FlatMesh subdivided = generate::subdivide_midpoint(femur, 2);
      generate::jitter_vertices(subdivided, 0.05, 1);
      inputs.push_back({input_names[0], std::move(subdivided)});
    } catch (const std::exception& e) {
      std::fprintf(stderr, "%s: %s\n", argv[0], e.what());
      return 1;
    }
    inputs.push_back({input_names[1], generate::shape_by_triangle_count(generate::Shape::Sphere, 30000, 1)});
    std::vector<std::unique_ptr<Prepared>> prepared;
    for (const Input& in : inputs) prepared.push_back(prepare(in));
    // One untimed repetition first: the first calls otherwise pay for the
    // caches and pages the preparation left cold.
    for (const auto& p : prepared)
      for (Mode m : modes) time_calls(*p, m);
    for (int r = 0; r < runs; ++r) {
      std::size_t e = 0;
      for (const auto& p : prepared)
        for (Mode m : modes) {
          const Tally t = time_calls(*p, m);
          Entry& entry = entries[e++];
          if (r == 0) entry.first = t;
          entry.ns.push_back(t.calls ? 1e9 * t.seconds / static_cast<double>(t.calls) : 0.0);
        }
    }
  } else {
    // Both binaries run the same way, one repetition per process, in turn.
    for (int r = 0; r < runs; ++r)
      for (const std::string& binary : {std::string(argv[0]), baseline}) {
        json other;
        if (!run_child(binary, data, other)) {
          std::fprintf(stderr, "%s: %s did not run or printed no entries\n", argv[0], binary.c_str());
          return 1;
        }
        const bool mine = binary != baseline;
        for (Entry& entry : entries)
          for (const json& o : other["entries"])
            if (o["input"] == entry.input && o["mode"] == entry.mode) {
              (mine ? entry.ns : entry.baseline_ns).push_back(o["ns_per_call"].get<double>());
              int64_t& darts = mine ? entry.first.darts : entry.baseline_darts;
              darts = o["darts"].get<int64_t>();
              if (mine) {
                entry.first.calls = o["calls"].get<int64_t>();
                entry.first.found = o["found"].get<int64_t>();
              }
            }
      }
  }

  json out;
  out["runs"] = runs;
  for (const Entry& entry : entries) {
    json j;
    j["input"] = entry.input;
    j["mode"] = entry.mode;
    j["calls"] = entry.first.calls;
    j["found"] = entry.first.found;
    j["darts"] = entry.first.darts;
    j["ns_per_call"] = median(entry.ns);
    if (!entry.baseline_ns.empty()) {
      j["baseline_ns_per_call"] = median(entry.baseline_ns);
      j["speedup"] = median(entry.baseline_ns) / median(entry.ns);
      // The same darts: the same calls doing the same work, only faster or slower.
      j["same_darts"] = entry.baseline_darts == entry.first.darts;
    }
    out["entries"].push_back(j);
  }
  std::printf("%s\n", out.dump(1).c_str());
  return 0;
}
