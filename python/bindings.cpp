// Python bindings of the public API (module ninety._ninety, re-exported by
// the package ninety): numpy arrays in and out, reports and statistics as
// dicts, ninety.Error (a ValueError) for bad input. The GIL is released
// while the engine runs; Ctrl-C ends the run with KeyboardInterrupt.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "ninety/ninety.h"
#include "ninety/svg.h"

namespace py = pybind11;

namespace {

std::vector<double> vertices_from(const py::handle& obj, const char* name) {
  auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(obj);
  if (!a) throw ninety::Error(std::string(name) + " must be an n x 3 array of numbers");
  if (a.size() == 0) return {};
  if (a.ndim() != 2 || a.shape(1) != 3)
    throw ninety::Error(std::string(name) + " must be an n x 3 array, got shape " +
                        std::string(py::str(obj.attr("shape"))));
  return std::vector<double>(a.data(), a.data() + a.size());
}

std::vector<std::int32_t> faces_from(const py::handle& obj, const char* name) {
  py::array raw = py::array::ensure(obj);
  if (!raw) throw ninety::Error(std::string(name) + " must be an m x 3 array of integers");
  const char kind = raw.dtype().kind();
  if (raw.size() > 0 && kind != 'i' && kind != 'u')
    throw ninety::Error(std::string(name) + " must hold integers (vertex indices), got dtype " +
                        std::string(py::str(raw.dtype())));
  auto a = py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>::ensure(raw);
  if (!a) throw ninety::Error(std::string(name) + " must be an m x 3 array of integers");
  if (a.size() == 0) return {};
  if (a.ndim() != 2 || a.shape(1) != 3)
    throw ninety::Error(std::string(name) + " must be an m x 3 array, got shape " +
                        std::string(py::str(raw.attr("shape"))));
  std::vector<std::int32_t> out(static_cast<std::size_t>(a.size()));
  const std::int64_t* p = a.data();
  for (std::size_t i = 0; i < out.size(); ++i) {
    if (p[i] < 0 || p[i] > std::numeric_limits<std::int32_t>::max())
      throw ninety::Error(std::string(name) + "[" + std::to_string(i / 3) + ", " + std::to_string(i % 3) +
                          "] = " + std::to_string(p[i]) + " is not a valid 0-based vertex index");
    out[i] = static_cast<std::int32_t>(p[i]);
  }
  return out;
}

py::array_t<double> vertices_to(const std::vector<double>& V) {
  py::array_t<double> a({static_cast<py::ssize_t>(V.size() / 3), py::ssize_t{3}});
  std::copy(V.begin(), V.end(), a.mutable_data());
  return a;
}

py::array_t<std::int32_t> faces_to(const std::vector<std::int32_t>& F) {
  py::array_t<std::int32_t> a({static_cast<py::ssize_t>(F.size() / 3), py::ssize_t{3}});
  std::copy(F.begin(), F.end(), a.mutable_data());
  return a;
}

py::dict report_dict(const ninety::Report& r) {
  py::dict d;
  d["vertices_in"] = r.in.vertices;
  d["faces_in"] = r.in.faces;
  d["obtuse_in"] = r.in.obtuse;
  d["min_angle_in"] = r.in.min_angle;
  d["max_angle_in"] = r.in.max_angle;
  d["vertices_out"] = r.out.vertices;
  d["faces_out"] = r.out.faces;
  d["obtuse_out"] = r.out.obtuse;
  d["min_angle_out"] = r.out.min_angle;
  d["max_angle_out"] = r.out.max_angle;
  d["passes"] = r.passes;
  d["operator_passes"] = r.operator_passes;
  d["seconds"] = r.seconds;
  d["stop_reason"] = r.stop_reason;
  d["interrupted"] = r.stop_reason == "interrupted";
  d["max_angle_bound"] = r.max_angle_bound;
  d["min_angle_bound"] = r.min_angle_bound;
  d["darts"] = r.darts;
  d["smoothing_moves"] = r.smoothing_moves;
  d["sliver_collapses"] = r.sliver_collapses;
  d["rigid_flips"] = r.rigid_flips;
  d["feature_edges"] = r.feature_edges;
  d["feature_vertices"] = r.feature_vertices;
  d["repairs"] = r.repairs;
  py::dict ops;
  for (const auto& op : r.operators) {
    py::dict counts;
    counts["attempts"] = op.attempts;
    counts["successes"] = op.successes;
    ops[py::str(op.name)] = counts;
  }
  d["operators"] = ops;
  return d;
}

py::dict stats_dict(const ninety::Stats& s) {
  py::dict d;
  d["vertices"] = s.vertices;
  d["faces"] = s.faces;
  d["isolated_vertices"] = s.isolated_vertices;
  d["edges"] = s.edges;
  d["obtuse"] = s.obtuse;
  d["boundary_edges"] = s.boundary_edges;
  d["non_manifold_edges"] = s.non_manifold_edges;
  d["inconsistent_edges"] = s.inconsistent_edges;
  d["non_manifold_vertices"] = s.non_manifold_vertices;
  d["components"] = s.components;
  d["boundary_loops"] = s.boundary_loops;
  d["euler_characteristic"] = s.euler_characteristic;
  d["genus"] = s.genus;
  d["min_angle"] = s.min_angle;
  d["max_angle"] = s.max_angle;
  d["max_angle_limit"] = s.max_angle_limit;
  d["obtuse_percent"] = s.obtuse_percent;
  d["angle_histogram"] = std::vector<std::size_t>(s.angle_histogram.begin(), s.angle_histogram.end());
  d["bbox_diagonal"] = s.bbox_diagonal;
  return d;
}

// Calls a Python callback with the dict `make` builds, holding the GIL. After
// a Python error nothing more is called; the error stays set, to be raised
// once the engine has returned.
template <class MakeDict>
void call_python(const py::object& callback, bool& python_error, const MakeDict& make) {
  py::gil_scoped_acquire gil;
  if (python_error) return;
  try {
    callback(make());
  } catch (py::error_already_set& e) {
    e.restore();
    python_error = true;
  }
}

py::tuple remesh(const py::handle& V, const py::handle& F, double max_angle, py::object min_angle, std::uint64_t seed,
                 int max_passes, double time_limit, int threads, int darts, const std::string& schedule,
                 int relax_after, int failures_per_effort, int smoothing_sweeps, double sliver_degrees, bool strict,
                 double feature_angle, double vertex_budget, py::object progress, py::object within_pass) {
  const std::vector<double> v = vertices_from(V, "V");
  const std::vector<std::int32_t> f = faces_from(F, "F");
  ninety::Options options;
  options.max_angle = max_angle;
  options.min_angle = min_angle.is_none() ? -1.0 : min_angle.cast<double>();
  if (!min_angle.is_none() && options.min_angle < 0)
    throw ninety::Error("option min_angle: must be within [0, 59] or None (the input's own minimum)");
  options.seed = seed;
  options.max_passes = max_passes;
  options.time_limit = time_limit;
  options.threads = threads;
  options.darts = darts;
  options.schedule = schedule;
  options.relax_after = relax_after;
  options.failures_per_effort = failures_per_effort;
  options.smoothing_sweeps = smoothing_sweeps;
  options.sliver_degrees = sliver_degrees;
  options.strict = strict;
  options.feature_angle = feature_angle;
  options.vertex_budget = vertex_budget;

  // Python callbacks run with the GIL; a Python error or a signal ends the
  // run at the next safe point and is raised once the engine returned.
  bool python_error = false;
  if (!progress.is_none())
    options.on_pass = [&](const ninety::PassInfo& pass) {
      call_python(progress, python_error, [&] {
        py::dict d;
        d["operator_pass"] = pass.operator_pass;
        d["operator"] = pass.op;
        d["obtuse_before"] = pass.obtuse_before;
        d["obtuse_after"] = pass.obtuse_after;
        d["attempts"] = pass.attempts;
        d["successes"] = pass.successes;
        return d;
      });
    };
  // Within a pass (a huge mesh's first one takes minutes): where it is.
  if (!within_pass.is_none())
    options.on_progress = [&](const ninety::ProgressInfo& info) {
      call_python(within_pass, python_error, [&] {
        py::dict d;
        d["operator_pass"] = info.operator_pass;
        d["operator"] = info.op;
        d["sweep"] = info.sweep;
        d["attempts"] = info.attempts;
        d["successes"] = info.successes;
        d["waiting"] = info.waiting;
        return d;
      });
    };
  options.should_stop = [&]() {
    py::gil_scoped_acquire gil;
    if (python_error) return true;
    if (PyErr_CheckSignals() != 0) python_error = true;
    return python_error;
  };

  std::vector<double> vo;
  std::vector<std::int32_t> fo;
  ninety::Report report;
  {
    py::gil_scoped_release release;
    report = ninety::remesh(v, f, vo, fo, options);
  }
  if (python_error) throw py::error_already_set();
  return py::make_tuple(vertices_to(vo), faces_to(fo), report_dict(report));
}

}  // namespace

PYBIND11_MODULE(_ninety, m) {
  m.doc() = "ninety: make triangle meshes non-obtuse (see docs/api.md)";
  m.attr("__version__") = ninety::version();
  py::register_exception<ninety::Error>(m, "Error", PyExc_ValueError);

  m.def("remesh", &remesh, py::arg("V"), py::arg("F"), py::kw_only(), py::arg("max_angle") = 90.0,
        py::arg("min_angle") = py::none(), py::arg("seed") = 1, py::arg("max_passes") = 100,
        py::arg("time_limit") = 300.0, py::arg("threads") = 0, py::arg("darts") = 12,
        py::arg("schedule") = "hybrid", py::arg("relax_after") = 0,
        py::arg("failures_per_effort") = 2, py::arg("smoothing_sweeps") = 4, py::arg("sliver_degrees") = 3.0, py::arg("strict") = false,
        py::arg("feature_angle") = 180.0, py::arg("vertex_budget") = 0.04, py::arg("progress") = py::none(), py::arg("within_pass") = py::none(),
        R"(Make a triangle mesh non-obtuse.

V: (n, 3) float array of positions; F: (m, 3) integer array of 0-based vertex
indices, counter-clockwise seen from outside. Non-manifold vertices and
edges, zero-area, duplicate and flipped faces are repaired by the documented
rules and counted in the report's "repairs" (strict=True: ninety.Error for
any defect instead); NaN coordinates or indices out of range are an Error.

max_angle: every angle at most this (60..179 degrees); min_angle: new angles
at least this (0..59), None = the input's own minimum angle; seed: the same
input, options and seed give the same output; max_passes: rounds of the five
operator passes; time_limit: seconds; threads: 0 = all cores; darts: darts per
refinement level; schedule: "hybrid" (the fixed order for one round, then
the built-in learned per-patch policy), "fixed", "random" or "learned";
relax_after: fruitless
rounds before the partial-improvement mode; failures_per_effort: failed
attempts that raise one triangle's effort a level (0: off); smoothing_sweeps:
sweeps of centroid smoothing before the first pass's operator (0: none, nor
the clean-up before them); sliver_degrees: that clean-up collapses the short
edge of each triangle next to an obtuse one whose smallest angle is below this
(0..30, 0: none); strict: refuse any defect instead of repairing it; feature_angle: an edge
whose triangles' normals differ by more than this (0..180 degrees) is a
feature, kept exactly with its ends (180: none); vertex_budget: the vertex
count stays within (1 +- this) times the input's (0..1);
progress: called after every
operator pass with a dict (operator_pass, operator, obtuse_before,
obtuse_after, attempts, successes); within_pass: called within every pass
after each batch of up to 2^18 triangles with a dict (operator_pass, operator,
sweep, attempts, successes, waiting), where a long pass is.

Returns (V_out float64 (k, 3), F_out int32 (l, 3), report dict); the report
has the keys of `ninety remesh --report` (stop_reason is "non-obtuse" when
every angle is within the bound).)");

  m.def(
      "stats",
      [](const py::handle& V, const py::handle& F, double max_angle) {
        const auto v = vertices_from(V, "V");
        const auto f = faces_from(F, "F");
        return stats_dict(ninety::stats(v, f, max_angle));
      },
      py::arg("V"), py::arg("F"), py::kw_only(), py::arg("max_angle") = 90.0,
      "Counts, topology and angle quality of a mesh as a dict (like `ninety stats --json`).");

  m.def(
      "validate",
      [](const py::handle& V, const py::handle& F) {
        const auto v = vertices_from(V, "V");
        const auto f = faces_from(F, "F");
        ninety::validate(v, f);
      },
      py::arg("V"), py::arg("F"), "Raise ninety.Error naming the first defect that keeps remesh() from accepting the mesh.");

  m.def(
      "check",
      [](const py::handle& V_in, const py::handle& F_in, const py::handle& V_out, const py::handle& F_out,
         double max_angle, py::object min_angle) {
        const ninety::Contract c =
            ninety::check(vertices_from(V_in, "V_in"), faces_from(F_in, "F_in"), vertices_from(V_out, "V_out"),
                          faces_from(F_out, "F_out"), max_angle, min_angle.is_none() ? -1.0 : min_angle.cast<double>());
        py::dict d;
        d["ok"] = c.ok;
        d["violations"] = c.violations;
        d["min_angle"] = c.min_angle;
        d["max_angle"] = c.max_angle;
        d["above_max"] = c.above_max;
        d["below_min"] = c.below_min;
        d["max_distance"] = c.max_distance;
        d["vertex_ratio"] = c.vertex_ratio;
        return d;
      },
      py::arg("V_in"), py::arg("F_in"), py::arg("V_out"), py::arg("F_out"), py::kw_only(), py::arg("max_angle") = 90.0,
      py::arg("min_angle") = py::none(), "Verify the quality contract of a run (like `ninety check`); a dict with 'ok'.");

  m.def(
      "read_mesh",
      [](const std::string& path) {
        std::vector<double> V;
        std::vector<std::int32_t> F;
        ninety::read_mesh(path, V, F);
        return py::make_tuple(vertices_to(V), faces_to(F));
      },
      py::arg("path"), "Read .obj, .ply, .off or .stl; returns (V, F).");

  m.def(
      "write_mesh",
      [](const std::string& path, const py::handle& V, const py::handle& F) {
        ninety::write_mesh(path, vertices_from(V, "V"), faces_from(F, "F"));
      },
      py::arg("path"), py::arg("V"), py::arg("F"), "Write .obj, .ply or .off (atomically, exact coordinates) or .stl (float32 coordinates).");

  m.def(
      "render_svg",
      [](const py::list& panels, int panel_width, int panel_height, double azimuth, double elevation,
         const std::string& up, double max_angle, bool edges, double edge_width, bool summary,
         const std::string& title) {
        std::vector<ninety::SvgPanel> ps;
        for (const py::handle& item : panels) {
          const py::tuple t = py::reinterpret_borrow<py::object>(item).cast<py::tuple>();
          if (t.size() != 2 && t.size() != 3) throw ninety::Error("render_svg: each panel is (V, F) or (V, F, caption)");
          ninety::SvgPanel p;
          p.V = vertices_from(t[0], "V");
          p.F = faces_from(t[1], "F");
          if (t.size() == 3) p.caption = t[2].cast<std::string>();
          ps.push_back(std::move(p));
        }
        if (up.size() != 1) throw ninety::Error("render_svg: up must be 'x', 'y' or 'z'");
        ninety::SvgOptions o;
        o.panel_width = panel_width;
        o.panel_height = panel_height;
        o.azimuth = azimuth;
        o.elevation = elevation;
        o.up = up[0];
        o.max_angle = max_angle;
        o.edges = edges;
        o.edge_width = edge_width;
        o.summary = summary;
        o.title = title;
        return ninety::render_svg(ps, o);
      },
      py::arg("panels"), py::kw_only(), py::arg("panel_width") = 420, py::arg("panel_height") = 420,
      py::arg("azimuth") = 30.0, py::arg("elevation") = 20.0, py::arg("up") = "y", py::arg("max_angle") = 90.0,
      py::arg("edges") = true, py::arg("edge_width") = 0.35, py::arg("summary") = true, py::arg("title") = "",
      "SVG of meshes side by side, obtuse triangles red: panels is a list of (V, F) or (V, F, caption).");
}
