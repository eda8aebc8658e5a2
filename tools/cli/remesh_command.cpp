// `ninety remesh IN -o OUT ...`: makes a mesh non-obtuse (see README.md).
#include <cctype>
#include <chrono>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <filesystem>
#include <cstdio>
#include <memory>
#include <string>
#include <utility>

#include <tbb/global_control.h>

#include "arguments.h"
#include "commands.h"
#include "engine/pass_checker.h"
#include "engine/remesher.h"
#include "io/read_mesh.h"
#include "io/write_mesh.h"
#include "mesh/input_error.h"
#include "quality/mesh_repair.h"
#include "quality/mesh_validation.h"
#include "report_json.h"
#include "stop_signals.h"
#include "rl/schedule_factory.h"

namespace ninety::cli {

namespace {

// Refuses, before any work is done, an output the run could not write.
void check_output_target(const std::string& path, bool is_mesh) {
  namespace fs = std::filesystem;
  std::string ext = fs::path(path).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (is_mesh && ext != ".obj" && ext != ".ply" && ext != ".off" && ext != ".stl")
    throw InputError(path + ": unknown mesh file extension '" + ext + "' for the output (use .obj, .ply, .off or .stl)");
  const fs::path dir = fs::path(path).parent_path();
  if (!dir.empty() && !fs::is_directory(dir)) throw InputError(path + ": cannot write: no such file or directory '" + dir.string() + "'");
}

}  // namespace

int remesh_command(int argc, char** argv) {
  // SIGINT/SIGTERM end the run at the next safe point (between operators);
  // the mesh so far is written, which keeps the contract like any other.
  install_stop_signals();
  RemeshOptions opt;
  opt.max_angle = 90.0;
  opt.seed = 1;
  opt.threads = 0;
  std::string out, report_path, schedule_name = "hybrid";
  bool check = false, strict = false;
  Arguments args("remesh", "Makes a triangle mesh non-obtuse: every angle at most --max-angle, the others kept.",
                 "IN -o OUT [OPTIONS]");
  args.positional("IN", "the input mesh (.obj, .ply, .off or .stl)");
  args.text("-o,--output", out, "OUT", "the output mesh (.obj, .ply, .off or .stl)");
  args.number("--max-angle", opt.max_angle, 60.0, 179.0, "DEG", "every angle at most this");
  args.number_or_auto("--min-angle", opt.min_angle, 0.0, 59.0,
                      "new angles at least this; auto: the input's own minimum angle");
  args.unsigned_integer("--seed", opt.seed, "the random seed; the same input, options and seed give the same output");
  args.integer("--max-passes", opt.max_passes, 1, 1000000, "rounds of the schedule, each the five operator passes");
  args.number("--time-limit", opt.time_limit, 0.0, 1e9, "SEC", "the wall-clock limit; the best mesh so far is written");
  args.text("--report", report_path, "FILE.json", "the run's report as JSON");
  args.integer("--threads", opt.threads, 0, 4096, "worker threads, 0: all cores; the output does not depend on it");
  args.integer("--darts", opt.sampler.darts, 1, 100000, "darts per refinement level of the sampler");
  args.text("--schedule", schedule_name, "S", "the operator order: hybrid, fixed, random, learned, patch-random or POLICY.json");
  args.integer("--relax-after", opt.stuck_rounds_before_relaxing, 0, 1000,
               "fruitless rounds before the partial-improvement mode is tried");
  args.integer("--failures-per-effort", opt.failures_per_effort, 0, 1000000,
               "a triangle failed this often gets one more effort level; 0: never");
  args.integer("--smoothing-sweeps", opt.smoothing_sweeps, 0, 1000, "centroid-smoothing sweeps before the first pass; 0: none, nor the clean-up");
  args.number("--sliver-degrees", opt.sliver_degrees, 0.0, 30.0, "DEG",
              "the clean-up collapses slivers next to obtuse triangles below this angle; 0: none");
  args.number("--vertex-budget", opt.vertex_budget, 0.0, 1.0, "B",
              "the vertex count stays within (1 +- B) times the input's; widen it for CAD tessellations");
  args.number("--feature-angle", opt.feature_angle, 0.0, 180.0, "DEG",
              "edges whose triangles' normals turn more than this are kept exactly, with their ends; 180: none");
  args.flag("--check", check, "verify the whole contract after every pass; stop with an error on a breach");
  args.flag("--strict", strict, "refuse any defect of the input instead of repairing it");
  args.flag("--quiet", opt.quiet, "no progress lines on stderr");
  if (!args.parse(argc, argv)) return 0;
  if (args.positional().size() != 1) throw InputError("remesh needs exactly one input mesh (ninety remesh IN -o OUT)");
  const std::string in = args.positional()[0];
  if (out.empty()) throw InputError("remesh needs an output file: -o OUT");

  // hybrid (the default), fixed, random, learned or a trained policy file
  // (rl/schedule_factory.h); made before any work so a bad name or a
  // corrupt policy fails at once.
  std::unique_ptr<Schedule> schedule;
  try {
    schedule = rl::make_schedule(schedule_name, opt.seed, opt.vertex_budget);
  } catch (const InputError& e) {
    throw InputError(std::string("option --schedule: ") + e.what());
  }

  check_output_differs_from_input(in, out);
  if (!report_path.empty()) check_output_differs_from_input(in, report_path);
  check_output_target(out, true);
  if (!report_path.empty()) check_output_target(report_path, false);
  // --threads holds for reading and validating too, not only for the engine.
  std::unique_ptr<tbb::global_control> thread_limit;
  if (opt.threads > 0)
    thread_limit = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism,
                                                         static_cast<std::size_t>(opt.threads));
  std::vector<int32_t> face_lines;
  FlatMesh input = read_mesh(in, &face_lines);
  // --strict refuses every defect, naming the first; by default meaningful
  // ones are repaired (quality/mesh_repair.h) and said.
  if (strict) validate_mesh(input, in, &face_lines);
  RepairedMesh repaired = repair_mesh(std::move(input), in, &face_lines);
  face_lines = {};
  if (!opt.quiet && (repaired.counts.any() || repaired.counts.unreferenced_vertices > 0))
    std::fprintf(stderr, "%s: repaired: %s\n", in.c_str(), repair_summary(repaired.counts).c_str());
  // The default floor is the smallest angle of the faces with area.
  if (opt.min_angle < 0 && repaired.counts.any()) opt.min_angle = repaired.min_angle;

  const auto started = std::chrono::steady_clock::now();
  auto seconds_since = [](std::chrono::steady_clock::time_point t) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
  };
  Remesher remesher(std::move(repaired.mesh), opt, repaired.pinned);
  remesher.should_stop = [] { return stop_requested(); };
  if (!opt.quiet)
    std::fprintf(stderr, "set up: %lld triangles, %lld obtuse  %8.2f s\n",
                 static_cast<long long>(remesher.mesh().live_faces()),
                 static_cast<long long>(remesher.tracked_bad()), seconds_since(started));
  // Within a pass, a line at most every few seconds: a huge mesh's first
  // pass takes minutes, and a silent terminal looks like a hang.
  constexpr double kProgressEvery = 5.0;
  auto last_line = std::chrono::steady_clock::now();
  remesher.on_smoothing = [&](const SmoothingProgress& p) {
    if (opt.quiet) return;
    std::fprintf(stderr, "pass    1 smoothing           sweep %d: %lld moved of %lld, %lld obtuse left  %8.2f s\n",
                 p.sweep + 1, static_cast<long long>(p.moved), static_cast<long long>(p.tried),
                 static_cast<long long>(p.obtuse), seconds_since(started));
  };
  remesher.on_cleanup = [&](const CleanupProgress& p) {
    if (opt.quiet) return;
    std::fprintf(stderr, "pass    1 clean-up            %lld of %lld slivers collapsed, %lld of %lld rigid vertices flipped, %lld obtuse left  %8.2f s\n",
                 static_cast<long long>(p.collapsed), static_cast<long long>(p.slivers), static_cast<long long>(p.flipped),
                 static_cast<long long>(p.rigid), static_cast<long long>(p.obtuse), seconds_since(started));
  };
  remesher.on_progress = [&](const PassProgress& p) {
    if (opt.quiet || seconds_since(last_line) < kProgressEvery) return;
    last_line = std::chrono::steady_clock::now();
    std::fprintf(stderr, "pass %4d %-19s sweep %d: %lld tried, %lld fixed, %lld to go  %8.2f s\n",
                 p.operator_pass, schedule->patch_chooser() ? "per-patch" : operator_name(p.op), p.sweep + 1,
                 static_cast<long long>(p.attempts), static_cast<long long>(p.successes),
                 static_cast<long long>(p.waiting), seconds_since(started));
  };
  std::unique_ptr<PassChecker> checker;
  if (check) checker = std::make_unique<PassChecker>(remesher);
  remesher.on_pass = [&](const PassResult& pass, const ScheduleState& state) {
    if (checker) {
      const std::string broken = checker->check(remesher);
      if (!broken.empty())
        throw std::runtime_error("--check: after pass " + std::to_string(state.operator_pass) + " (" +
                                 operator_name(pass.op) + "): " + broken);
    }
    last_line = std::chrono::steady_clock::now();
    if (!opt.quiet)
      std::fprintf(stderr, "pass %4d %-19s obtuse %9lld -> %9lld  (%lld/%lld)  %8.2f s\n", state.operator_pass,
                   schedule->patch_chooser() ? "per-patch" : operator_name(pass.op),
                   static_cast<long long>(pass.obtuse_before),
                   static_cast<long long>(pass.obtuse_after), static_cast<long long>(pass.counters.successes),
                   static_cast<long long>(pass.counters.attempts), seconds_since(started));
  };
  RemeshReport report = remesher.run(*schedule);

  const FlatMesh written = weld_repaired(remesher.result(), remesher.result_index_of_input_vertices(), repaired);
  // A split vertex's copies are one vertex in the files, as in the input.
  report.in.vertices -= repaired.counts.vertex_copies;
  report.out.vertices = static_cast<int64_t>(written.num_vertices());
  write_mesh(out, written);
  if (!report_path.empty()) {
    nlohmann::json json = report_to_json(report);
    json["repairs"] = repairs_to_json(repaired.counts);
    write_text_atomically(report_path, json.dump(2) + "\n");
  }
  std::fprintf(stdout,
               "%s: %lld obtuse of %lld -> %lld of %lld, vertices %lld -> %lld, min angle %.4f -> %.4f, "
               "max angle %.4f -> %.4f, %d passes, %.2f s (%s)\n",
               in.c_str(), static_cast<long long>(report.in.obtuse), static_cast<long long>(report.in.faces),
               static_cast<long long>(report.out.obtuse), static_cast<long long>(report.out.faces),
               static_cast<long long>(report.in.vertices), static_cast<long long>(report.out.vertices),
               report.in.min_angle, report.out.min_angle, report.in.max_angle, report.out.max_angle, report.passes,
               report.seconds, report.stop_reason.c_str());
  if (report.stop_reason != "non-obtuse")
    std::fprintf(stderr, "ninety remesh: stopped (%s) with %lld obtuse triangles left; wrote the best mesh so far\n",
                 report.stop_reason.c_str(), static_cast<long long>(report.out.obtuse));
  return report.stop_reason == "interrupted" ? 3 : 0;
}

}  // namespace ninety::cli
