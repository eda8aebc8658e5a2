// ninety: the public C++ API. Makes triangle meshes non-obtuse (every angle
// at most 90 degrees, or a bound you choose) without letting the smallest
// angle fall, with every vertex on the input surface.
//
// Meshes are libigl-style flat arrays:
//   V: n x 3 vertex positions, row-major doubles (x0 y0 z0 x1 y1 z1 ...),
//   F: m x 3 vertex indices, row-major int32, 0-based, counter-clockwise
//      seen from outside.
// Options and results are plain structs; errors are ninety::Error. This
// header uses the standard library only; include <ninety/eigen.h> for the
// Eigen overloads and <ninety/svg.h> for the SVG renderer. See docs/api.md.
#pragma once
#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace ninety {

// Everything the API throws for bad input or options (the engine's message:
// what is wrong and where; faces and vertices in messages are numbered from
// 1, and the message says so) and, with "internal error: " in front, for an
// engine failure. std::bad_alloc passes through unchanged.
class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& message) : std::runtime_error(message) {}
};

// The library's version, "MAJOR.MINOR.PATCH".
std::string version();

// What one pass of the run did (for Options::on_pass).
struct PassInfo {
  int operator_pass = 0;        // number of this single-operator pass, from 1 (the CLI's "pass N")
  std::string op;               // "relocation", "ejection", "injection", "attractor_ejection", "repeller_injection"
  std::int64_t obtuse_before = 0, obtuse_after = 0;
  std::int64_t attempts = 0, successes = 0;
};

// Where a running pass is (for Options::on_progress).
struct ProgressInfo {
  int operator_pass = 0;        // number of the pass under way, from 1, as in PassInfo
  std::string op;               // its operator, as in PassInfo::op
  int sweep = 0;                // 0-based sweep of the pass over its bad triangles
  std::int64_t attempts = 0, successes = 0;  // so far in this pass
  std::int64_t waiting = 0;     // triangles of this sweep not yet attempted
};

struct Options {
  double max_angle = 90.0;   // degrees: every angle at most this, 60..179
  double min_angle = -1.0;   // degrees, 0..59; negative = the input's own minimum angle
  std::uint64_t seed = 1;    // the same input, options and seed give the same output
  int max_passes = 100;      // rounds of the schedule (one round = the five operator passes), >= 1
  double time_limit = 300.0; // wall-clock seconds, >= 0; the run always ends
  int threads = 0;           // worker threads, 0 = all cores (the result does not depend on it)
  int darts = 12;            // darts per refinement level of the sampler, >= 1
  // "hybrid" (the fixed order for one round, then the built-in learned
  // per-patch policy), "fixed" (the reference order), "random" or
  // "learned" (the built-in policy from the first pass); see docs/rl.md.
  std::string schedule = "hybrid";
  int relax_after = 0;       // fruitless rounds before the partial-improvement mode, >= 0
  int failures_per_effort = 2;  // failed attempts that raise one triangle's effort a level, >= 0 (0: off)
  int smoothing_sweeps = 4;  // sweeps of centroid smoothing before the first pass's operator, >= 0 (0: none, nor the clean-up before them)
  // The clean-up before those sweeps collapses the short edge of every triangle
  // next to an obtuse one whose smallest angle is below this, 0..30 degrees (0: none).
  double sliver_degrees = 3.0;
  // An edge whose two triangles' normals differ by more than this, 0..180
  // degrees, is a feature: its ends stay and the edge stays in the mesh, so
  // the creases of a machined part come out exactly. 180: no features.
  double feature_angle = 180.0;
  // The vertex count stays within (1 +- this) times the input's, 0..1:
  // widen it for anisotropic inputs (CAD tessellations, whose long slivers
  // need many vertices removed or added).
  double vertex_budget = 0.04;
  // false: meaningful defects (non-manifold vertices and edges, zero-area,
  // duplicate and flipped faces) are repaired by the documented rules
  // (README, "Real meshes") and counted in Report::repairs; true: any
  // defect is an Error, as validate() says.
  bool strict = false;
  // Optional: called after every operator pass, on the calling thread.
  std::function<void(const PassInfo&)> on_pass;
  // Optional: called within every pass after each batch of up to 2^18
  // triangles, on the calling thread (a 20M-triangle first pass takes minutes).
  std::function<void(const ProgressInfo&)> on_progress;
  // Optional: polled between triangles; returning true ends the run at the
  // next safe point with stop_reason "interrupted" (the mesh so far is kept).
  std::function<bool()> should_stop;
};

// Angle statistics of a mesh at the start or the end of a run.
struct Quality {
  std::int64_t vertices = 0, faces = 0, obtuse = 0;
  double min_angle = 0, max_angle = 0;  // degrees
};

struct OperatorReport {
  std::string name;  // as in PassInfo::op
  std::int64_t attempts = 0, successes = 0;
};

struct Report {
  Quality in, out;
  int passes = 0;           // rounds of the schedule
  int operator_passes = 0;  // single-operator passes
  double seconds = 0;
  double min_angle_bound = 0, max_angle_bound = 90;  // the bounds used
  // "non-obtuse" (done), "max-passes", "time-limit" or "interrupted"; in
  // every case the output is the best mesh so far and no worse than the input.
  std::string stop_reason;
  std::vector<OperatorReport> operators;  // the five operators, in schedule order
  std::int64_t darts = 0;
  std::int64_t smoothing_moves = 0;  // vertices moved by the centroid smoothing, all sweeps
  std::int64_t sliver_collapses = 0;  // short edges of slivers collapsed by the clean-up before it
  std::int64_t rigid_flips = 0;       // rigid vertices given a neighbour by that clean-up
  std::int64_t feature_edges = 0;     // feature edges of the input (Options::feature_angle), all kept
  std::int64_t feature_vertices = 0;  // their ends, kept in place
  // What the repair of the input did, by kind ("split_vertices",
  // "non_manifold_edges", "duplicate_faces", ...; all kinds listed, 0 for none).
  std::map<std::string, std::int64_t> repairs;
  bool done() const { return stop_reason == "non-obtuse"; }
};

// Counts, topology and angle quality of a mesh (like `ninety stats`).
struct Stats {
  std::size_t vertices = 0;  // all vertices, isolated ones included
  std::size_t faces = 0;
  std::size_t isolated_vertices = 0;      // in no face
  std::size_t edges = 0;                  // distinct undirected edges
  std::size_t obtuse = 0;                 // faces with an angle > max_angle_limit + 1e-9
  std::size_t boundary_edges = 0;         // edges with exactly one face
  std::size_t non_manifold_edges = 0;     // edges with more than two faces
  std::size_t inconsistent_edges = 0;     // two faces walking the edge the same way
  std::size_t non_manifold_vertices = 0;  // vertices whose faces form more than one fan
  std::size_t components = 0;             // face sets connected through shared vertices
  std::size_t boundary_loops = 0;
  long euler_characteristic = 0;          // V - E + F, V counting vertices in some face
  double genus = 0;                       // (2 components - boundary_loops - chi) / 2
  double min_angle = 0, max_angle = 0;    // degrees, over all corners
  double max_angle_limit = 90;            // the bound the obtuse count used
  double obtuse_percent = 0;              // 100 * obtuse / faces
  std::array<std::size_t, 18> angle_histogram{};  // corner angles in bins of 10 degrees
  double bbox_diagonal = 0;
};

// The quality contract of a run, verified on (input, output) meshes.
struct Contract {
  bool ok = true;
  std::vector<std::string> violations;  // one line each
  double min_angle = 180, max_angle = 0;  // of the output, degrees
  std::int64_t above_max = 0, below_min = 0;  // output corners outside the bounds
  double max_distance = 0;  // output vertices to the input surface, relative to its bbox diagonal
  double vertex_ratio = 1;  // output / input vertices
};

// --- Remeshing ---------------------------------------------------------------

// Remeshes (V_in, F_in) into (V_out, F_out), which are overwritten and may not
// alias the input. The input needs finite coordinates and indices in range
// (Error otherwise); its other defects are repaired (Options::strict) and
// isolated vertices dropped. nv and nf count vertices and faces.
// The vertices the engine kept (moved or not) keep their relative input order
// in V_out, and so do the faces it kept in F_out; an input that needs no
// change comes back as it was (without its isolated vertices, if any).
Report remesh(const double* V_in, std::size_t nv, const std::int32_t* F_in, std::size_t nf,
              std::vector<double>& V_out, std::vector<std::int32_t>& F_out, const Options& options = {});

Report remesh(const std::vector<double>& V_in, const std::vector<std::int32_t>& F_in,
              std::vector<double>& V_out, std::vector<std::int32_t>& F_out, const Options& options = {});

// In place: V and F are replaced by the result.
Report remesh(std::vector<double>& V, std::vector<std::int32_t>& F, const Options& options = {});

// --- Inspection --------------------------------------------------------------

// Any triangle soup whose faces index existing vertices is accepted (other
// defects are counted, not rejected); Error for an index out of range.
Stats stats(const double* V, std::size_t nv, const std::int32_t* F, std::size_t nf, double max_angle = 90.0);
Stats stats(const std::vector<double>& V, const std::vector<std::int32_t>& F, double max_angle = 90.0);

// Throws Error naming the first defect that keeps remesh() from accepting the mesh.
void validate(const double* V, std::size_t nv, const std::int32_t* F, std::size_t nf);
void validate(const std::vector<double>& V, const std::vector<std::int32_t>& F);

// Verifies the contract of a run (like `ninety check`): every output angle in
// [min_angle, max_angle] (min_angle < 0: the input's own minimum) within 1e-9
// degrees, output vertices on the input surface, the same topology class.
Contract check(const std::vector<double>& V_in, const std::vector<std::int32_t>& F_in,
               const std::vector<double>& V_out, const std::vector<std::int32_t>& F_out,
               double max_angle = 90.0, double min_angle = -1.0);

// --- Files -------------------------------------------------------------------

// .obj, .ply, .off or .stl by extension (polygons are triangulated on read;
// STL corners are welded into shared vertices by exact position).
void read_mesh(const std::string& path, std::vector<double>& V, std::vector<std::int32_t>& F);
// Atomic write; coordinates round-trip exactly, except in .stl (float32).
void write_mesh(const std::string& path, const std::vector<double>& V, const std::vector<std::int32_t>& F);

}  // namespace ninety
