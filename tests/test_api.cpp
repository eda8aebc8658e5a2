// The public API (include/ninety/*.h): flat arrays and Eigen matrices in and
// out, the same result as the engine driven directly, input and option
// errors as ninety::Error, callbacks, the SVG renderer.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <regex>
#include <string>
#include <vector>

#include "engine/remesher.h"
#include "engine/schedule.h"
#include "generate/implicit_shapes.h"
#include "kernels/fan_constraints.h"
#include "io/read_mesh.h"
#include "ninety/eigen.h"
#include "ninety/ninety.h"
#include "ninety/svg.h"
#include "quality/mesh_stats.h"
#include "test_support.h"

namespace {

struct Arrays {
  std::vector<double> V;
  std::vector<std::int32_t> F;
};

Arrays femur() {
  Arrays a;
  ninety::read_mesh(ninety::test::bundled("dr_femur.obj"), a.V, a.F);
  return a;
}

Arrays flat_arrays(const ninety::FlatMesh& m) {
  Arrays a;
  for (std::size_t i = 0; i < m.num_vertices(); ++i) {
    a.V.push_back(m.x[i]);
    a.V.push_back(m.y[i]);
    a.V.push_back(m.z[i]);
  }
  a.F = m.faces;
  return a;
}

// An octahedron: closed, oriented, equilateral faces.
Arrays octahedron() {
  Arrays a;
  a.V = {1, 0, 0, -1, 0, 0, 0, 1, 0, 0, -1, 0, 0, 0, 1, 0, 0, -1};
  a.F = {0, 2, 4, 2, 1, 4, 1, 3, 4, 3, 0, 4, 2, 0, 5, 1, 2, 5, 3, 1, 5, 0, 3, 5};
  return a;
}

ninety::Options one_thread() {
  ninety::Options o;
  o.threads = 1;
  return o;
}

template <typename F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const ninety::Error& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace

TEST_CASE("api: remesh on flat arrays makes the bundled femur non-obtuse within the contract", "[api]") {
  const Arrays in = femur();
  REQUIRE(in.V.size() == 3 * 4143);
  const ninety::Stats before = ninety::stats(in.V, in.F);
  CHECK(before.obtuse == 1035);
  CHECK(before.faces == 8282);

  std::vector<double> V;
  std::vector<std::int32_t> F;
  const ninety::Report r = ninety::remesh(in.V, in.F, V, F, one_thread());
  CHECK(r.done());
  CHECK(r.stop_reason == "non-obtuse");
  CHECK(r.in.obtuse == 1035);
  CHECK(r.out.obtuse == 0);
  CHECK(r.out.vertices == static_cast<std::int64_t>(V.size() / 3));
  CHECK(r.out.faces == static_cast<std::int64_t>(F.size() / 3));
  CHECK(r.out.max_angle <= 90.0);
  CHECK(r.out.min_angle >= r.in.min_angle - 1e-9);
  CHECK(r.min_angle_bound == Approx(r.in.min_angle));
  REQUIRE(r.operators.size() == 5);
  CHECK(r.operators[0].name == "relocation");
  CHECK(r.operators[4].name == "repeller_injection");
  std::int64_t successes = 0;
  for (const auto& op : r.operators) successes += op.successes;
  CHECK(successes > 0);

  const ninety::Stats after = ninety::stats(V, F);
  CHECK(after.obtuse == 0);
  CHECK(after.max_angle <= 90.0 + 1e-9);
  CHECK(after.genus == before.genus);
  CHECK(after.components == before.components);
  const ninety::Contract c = ninety::check(in.V, in.F, V, F);
  CHECK(c.ok);
  CHECK(c.violations.empty());
  CHECK(c.max_distance <= 1e-6);

  // In place gives the same arrays.
  Arrays same = in;
  const ninety::Report r2 = ninety::remesh(same.V, same.F, one_thread());
  CHECK(same.V == V);
  CHECK(same.F == F);
  CHECK(r2.out.obtuse == r.out.obtuse);
}

TEST_CASE("api: the report's angle extremes are exactly those of every corner, in and out", "[api]") {
  // The report skips the angles of triangles that cannot hold an extreme
  // (their cosines are far from the extremes'); the result must be exactly
  // the extremes of every corner's angle. A marching-cubes sphere has
  // angles below a degree and above 160.
  auto extremes = [](const ninety::FlatMesh& m) {
    double lo = 180, hi = 0;
    for (std::size_t f = 0; f < m.num_faces(); ++f) {
      ninety::Vec3 p[3];
      for (int k = 0; k < 3; ++k) {
        const auto v = static_cast<std::size_t>(m.faces[3 * f + k]);
        p[k] = {m.x[v], m.y[v], m.z[v]};
      }
      double a[3];
      ninety::triangle_angles(p[0], p[1], p[2], a);
      lo = std::min({lo, a[0], a[1], a[2]});
      hi = std::max({hi, a[0], a[1], a[2]});
    }
    return std::make_pair(lo, hi);
  };
  const ninety::FlatMesh sphere = ninety::generate::isosurface(ninety::generate::Shape::Sphere, 24, 3);
  REQUIRE(extremes(sphere).first < 1.0);
  REQUIRE(extremes(sphere).second > 160.0);
  for (const auto& mesh : {sphere, ninety::read_mesh(ninety::test::bundled("dr_femur.obj"))}) {
    ninety::RemeshOptions options;
    options.threads = 1;
    options.quiet = true;
    options.max_passes = 1;
    ninety::Remesher remesher(mesh, options);
    ninety::FixedSchedule schedule;
    const ninety::RemeshReport report = remesher.run(schedule);
    const auto in = extremes(mesh), out = extremes(remesher.result());
    CHECK(report.in.min_angle == in.first);
    CHECK(report.in.max_angle == in.second);
    CHECK(report.out.min_angle == out.first);
    CHECK(report.out.max_angle == out.second);
  }
}

TEST_CASE("api: remesh gives exactly what the engine gives for the same options", "[api]") {
  const ninety::FlatMesh mesh = ninety::read_mesh(ninety::test::bundled("fd_femur.obj"));
  ninety::RemeshOptions engine_options;
  engine_options.threads = 1;
  engine_options.quiet = true;
  engine_options.max_angle = 88;
  engine_options.seed = 7;
  ninety::Remesher remesher(mesh, engine_options);
  ninety::FixedSchedule schedule;
  const ninety::RemeshReport engine_report = remesher.run(schedule);
  const Arrays expected = flat_arrays(remesher.result());

  const Arrays in = flat_arrays(mesh);
  ninety::Options o = one_thread();
  o.max_angle = 88;
  o.seed = 7;
  std::vector<double> V;
  std::vector<std::int32_t> F;
  const ninety::Report r = ninety::remesh(in.V, in.F, V, F, o);
  CHECK(V == expected.V);
  CHECK(F == expected.F);
  CHECK(r.stop_reason == engine_report.stop_reason);
  CHECK(r.out.obtuse == engine_report.out.obtuse);
  CHECK(r.passes == engine_report.passes);
  CHECK(r.max_angle_bound == 88);

  // The statistics are the engine's too.
  const ninety::MeshStats s = ninety::compute_stats(mesh, 88);
  const ninety::Stats t = ninety::stats(in.V, in.F, 88);
  CHECK(t.obtuse == s.obtuse);
  CHECK(t.edges == s.edges);
  CHECK(t.min_angle == s.min_angle);
  CHECK(t.max_angle_limit == 88);
  CHECK(std::equal(t.angle_histogram.begin(), t.angle_histogram.end(), s.angle_histogram.begin()));
}

TEST_CASE("api: Eigen overloads take libigl-style matrices of any storage order", "[api]") {
  const Arrays in = femur();
  const Eigen::Index n = static_cast<Eigen::Index>(in.V.size() / 3), m = static_cast<Eigen::Index>(in.F.size() / 3);
  Eigen::MatrixXd V(n, 3);
  Eigen::MatrixXi F(m, 3);
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = 0; j < 3; ++j) V(i, j) = in.V[static_cast<std::size_t>(3 * i + j)];
  for (Eigen::Index i = 0; i < m; ++i)
    for (Eigen::Index j = 0; j < 3; ++j) F(i, j) = in.F[static_cast<std::size_t>(3 * i + j)];

  CHECK(ninety::stats(V, F).obtuse == 1035);
  CHECK_NOTHROW(ninety::validate(V, F));
  const Eigen::Matrix<unsigned, Eigen::Dynamic, 3> UF = F.cast<unsigned>();
  CHECK(ninety::stats(V, UF).obtuse == 1035);

  std::vector<double> flat_V;
  std::vector<std::int32_t> flat_F;
  ninety::remesh(in.V, in.F, flat_V, flat_F, one_thread());

  Eigen::MatrixXd V2;
  Eigen::MatrixXi F2;
  const ninety::Report r = ninety::remesh(V, F, V2, F2, one_thread());
  CHECK(r.done());
  REQUIRE(V2.rows() == static_cast<Eigen::Index>(flat_V.size() / 3));
  REQUIRE(F2.rows() == static_cast<Eigen::Index>(flat_F.size() / 3));
  REQUIRE(V2.cols() == 3);
  bool same = true;
  for (Eigen::Index i = 0; i < V2.rows(); ++i)
    for (Eigen::Index j = 0; j < 3; ++j) same = same && V2(i, j) == flat_V[static_cast<std::size_t>(3 * i + j)];
  for (Eigen::Index i = 0; i < F2.rows(); ++i)
    for (Eigen::Index j = 0; j < 3; ++j) same = same && F2(i, j) == flat_F[static_cast<std::size_t>(3 * i + j)];
  CHECK(same);

  // Row-major, 64-bit indices, in place.
  Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor> RV = V;
  Eigen::Matrix<long long, Eigen::Dynamic, 3, Eigen::RowMajor> RF = F.cast<long long>();
  ninety::remesh(RV, RF, one_thread());
  CHECK(RV.rows() == V2.rows());
  CHECK(RV == V2);
  CHECK(RF.cast<int>() == F2);

  // Shapes and index ranges are checked.
  Eigen::MatrixXd bad_V(4, 2);
  bad_V.setZero();
  CHECK_THROWS_AS(ninety::stats(bad_V, F), ninety::Error);
  Eigen::MatrixXi bad_F = F;
  bad_F(3, 1) = -2;
  CHECK_THAT(error_of([&] { ninety::validate(V, bad_F); }), Catch::Contains("F(3, 1) = -2"));
  Eigen::Matrix<long long, Eigen::Dynamic, 3> huge_F = F.cast<long long>();
  huge_F(0, 0) = 1LL << 40;
  CHECK_THROWS_AS(ninety::validate(V, huge_F), ninety::Error);
}

TEST_CASE("api: bad input and options throw ninety::Error with the engine's message and change nothing", "[api]") {
  Arrays oct = octahedron();
  CHECK_NOTHROW(ninety::validate(oct.V, oct.F));
  const ninety::Stats s = ninety::stats(oct.V, oct.F);
  CHECK(s.obtuse == 0);
  CHECK(s.genus == 0);
  CHECK(s.max_angle == Approx(60));

  // An ninety::Error is a std::runtime_error.
  try {
    ninety::validate(std::vector<double>{0, 0}, std::vector<std::int32_t>{});
    FAIL("no error");
  } catch (const std::runtime_error& e) {
    CHECK_THAT(e.what(), Catch::Contains("not a multiple of 3"));
  }
  CHECK_THAT(error_of([&] { ninety::stats(oct.V, std::vector<std::int32_t>{0, 1, 9}); }),
             Catch::Contains("9"));

  // validate_mesh's messages, numbered from 1 as they say.
  Arrays zero = oct;
  zero.V.insert(zero.V.end(), {2, 0, 0});
  zero.F.insert(zero.F.end(), {0, 6, 0});
  CHECK_THAT(error_of([&] { ninety::validate(zero.V, zero.F); }), Catch::Contains("input mesh: face 9"));
  Arrays flipped = oct;
  std::swap(flipped.F[0], flipped.F[1]);
  const std::string inconsistent = error_of([&] { ninety::validate(flipped.V, flipped.F); });
  CHECK_THAT(inconsistent, Catch::Contains("inconsistent orientation"));
  CHECK_THAT(inconsistent, Catch::Contains("numbered from 1"));
  Arrays nan = oct;
  nan.V[4] = std::nan("");
  CHECK_THROWS_AS(ninety::validate(nan.V, nan.F), ninety::Error);

  // With strict, remesh validates first and leaves in-place arrays alone
  // on error; by default it reorients the flipped face and says so.
  Arrays before = flipped;
  ninety::Options strict;
  strict.strict = true;
  CHECK(error_of([&] { ninety::remesh(flipped.V, flipped.F, strict); }) == inconsistent);
  CHECK(flipped.V == before.V);
  CHECK(flipped.F == before.F);
  const ninety::Report repaired = ninety::remesh(flipped.V, flipped.F);
  CHECK(repaired.repairs.at("reoriented_faces") == 1);
  CHECK(ninety::check(oct.V, oct.F, flipped.V, flipped.F).ok);

  auto option_error = [&](auto set) {
    ninety::Options o;
    set(o);
    Arrays a = octahedron();
    return error_of([&] { ninety::remesh(a.V, a.F, o); });
  };
  CHECK_THAT(option_error([](ninety::Options& o) { o.max_angle = 50; }), Catch::Contains("option max_angle"));
  CHECK_THAT(option_error([](ninety::Options& o) { o.max_angle = std::nan(""); }), Catch::Contains("option max_angle"));
  CHECK_THAT(option_error([](ninety::Options& o) { o.min_angle = 70; }), Catch::Contains("option min_angle"));
  CHECK_THAT(option_error([](ninety::Options& o) { o.max_passes = 0; }), Catch::Contains("option max_passes"));
  CHECK_THAT(option_error([](ninety::Options& o) { o.time_limit = -1; }), Catch::Contains("option time_limit"));
  CHECK_THAT(option_error([](ninety::Options& o) { o.threads = -1; }), Catch::Contains("option threads"));
  CHECK_THAT(option_error([](ninety::Options& o) { o.darts = 0; }), Catch::Contains("option darts"));
  CHECK_THAT(option_error([](ninety::Options& o) { o.schedule = "learned.policy"; }),
             Catch::Contains("unknown schedule 'learned.policy'"));
  CHECK(ninety::Options().schedule == "hybrid");
  for (const char* name : {"hybrid", "fixed", "random", "learned"}) {
    ninety::Options o;
    o.schedule = name;
    Arrays a = octahedron();
    CHECK_NOTHROW(ninety::remesh(a.V, a.F, o));
  }

  std::vector<double> V;
  std::vector<std::int32_t> F;
  CHECK_THAT(error_of([&] { ninety::read_mesh("/nonexistent/mesh.obj", V, F); }),
             Catch::Contains("/nonexistent/mesh.obj"));
}

TEST_CASE("api: an already non-obtuse mesh comes back as it was; isolated vertices are dropped", "[api]") {
  Arrays oct = octahedron();
  std::vector<double> V;
  std::vector<std::int32_t> F;
  const ninety::Report r = ninety::remesh(oct.V, oct.F, V, F, one_thread());
  CHECK(r.done());
  CHECK(r.passes == 0);
  CHECK(V == oct.V);
  CHECK(F == oct.F);

  Arrays extra = oct;
  extra.V.insert(extra.V.end(), {5, 5, 5});
  ninety::remesh(extra.V, extra.F, V, F, one_thread());
  CHECK(V == oct.V);
  CHECK(F == oct.F);
}

TEST_CASE("api: on_pass reports every pass and should_stop ends the run with the mesh so far", "[api]") {
  const Arrays in = femur();
  ninety::Options o = one_thread();
  std::vector<ninety::PassInfo> passes;
  // The last progress report before each pass ends, and those that disagree with it.
  std::vector<ninety::ProgressInfo> last_progress;
  int progress_mismatched = 0;
  o.on_progress = [&](const ninety::ProgressInfo& p) {
    if (last_progress.size() == passes.size()) last_progress.push_back(p);
    if (p.operator_pass != static_cast<int>(passes.size()) + 1 || p.attempts < last_progress.back().attempts)
      ++progress_mismatched;
    last_progress.back() = p;
  };
  o.on_pass = [&](const ninety::PassInfo& p) { passes.push_back(p); };
  std::vector<double> V;
  std::vector<std::int32_t> F;
  const ninety::Report r = ninety::remesh(in.V, in.F, V, F, o);
  REQUIRE(!passes.empty());
  CHECK(progress_mismatched == 0);
  REQUIRE(last_progress.size() == passes.size());
  for (std::size_t i = 0; i < passes.size(); ++i) {
    CHECK(last_progress[i].op == passes[i].op);
    CHECK(last_progress[i].attempts == passes[i].attempts);
    CHECK(last_progress[i].successes == passes[i].successes);
  }
  CHECK(static_cast<int>(passes.size()) == r.operator_passes);
  CHECK(passes.front().op == "relocation");
  CHECK(passes.front().operator_pass == 1);
  CHECK(passes.front().obtuse_before == 1035);
  CHECK(passes.back().obtuse_after == 0);

  int polls = 0;
  o.on_pass = nullptr;
  o.on_progress = nullptr;
  o.should_stop = [&] { return ++polls > 2; };
  const ninety::Report stopped = ninety::remesh(in.V, in.F, V, F, o);
  CHECK(stopped.stop_reason == "interrupted");
  CHECK(!stopped.done());
  CHECK(stopped.out.obtuse > 0);
  CHECK(stopped.out.obtuse <= stopped.in.obtuse);
  const ninety::Contract c = ninety::check(in.V, in.F, V, F);
  CHECK(c.below_min == 0);
  CHECK(c.max_distance <= 1e-6);
  CHECK(ninety::stats(V, F).min_angle >= stopped.min_angle_bound - 1e-9);
}

TEST_CASE("api: read_mesh and write_mesh round-trip exactly", "[api]") {
  const Arrays in = femur();
  const auto dir = ninety::test::fresh_temp_dir("api");
  for (const char* name : {"m.obj", "m.ply", "m.off"}) {
    const std::string path = (dir / name).string();
    ninety::write_mesh(path, in.V, in.F);
    Arrays back;
    ninety::read_mesh(path, back.V, back.F);
    CHECK(back.V == in.V);
    CHECK(back.F == in.F);
  }
  CHECK_THAT(error_of([&] { ninety::write_mesh((dir / "m.3mf").string(), in.V, in.F); }), Catch::Contains("m.3mf"));
  std::filesystem::remove_all(dir);
  CHECK(ninety::version() == "0.1.0");
}

TEST_CASE("api: render_svg draws every triangle back to front with the obtuse ones red", "[api]") {
  // Two parallel triangles, the obtuse one nearer to a camera looking down -z
  // (azimuth 0, elevation 0, up y): it must be drawn last.
  ninety::SvgPanel panel;
  panel.V = {0, 0, 0, 1, 0, 0, 0, 1, 0,          // right-angled, far (z = 0)
             0, 0, 1, 2, 0, 1, 1, 0.2, 1};       // obtuse, near (z = 1)
  panel.F = {0, 1, 2, 3, 4, 5};
  panel.caption = "two <triangles>";
  ninety::SvgOptions o;
  o.azimuth = 0;
  o.elevation = 0;
  o.title = "test & title";
  const std::string svg = ninety::render_svg({panel}, o);
  CHECK(svg.rfind("<?xml", 0) == 0);
  CHECK_THAT(svg, Catch::Contains("<svg xmlns=\"http://www.w3.org/2000/svg\""));
  CHECK_THAT(svg, Catch::EndsWith("</svg>\n"));
  CHECK_THAT(svg, Catch::Contains("two &lt;triangles&gt;"));
  CHECK_THAT(svg, Catch::Contains("test &amp; title"));
  CHECK_THAT(svg, Catch::Contains("2 triangles, 1 obtuse"));
  const std::regex polygon("<polygon points=\"[^\"]+\" fill=\"#([0-9a-f]{6})\"");
  std::vector<std::string> fills;
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), polygon); it != std::sregex_iterator(); ++it)
    fills.push_back((*it)[1]);
  REQUIRE(fills.size() == 2);
  auto red = [](const std::string& hex) { return std::stoi(hex.substr(0, 2), nullptr, 16) > 2 * std::stoi(hex.substr(4, 2), nullptr, 16); };
  CHECK(!red(fills[0]));
  CHECK(red(fills[1]));

  // Before and after side by side on one scale.
  const Arrays in = femur();
  std::vector<double> V;
  std::vector<std::int32_t> F;
  ninety::remesh(in.V, in.F, V, F, one_thread());
  const std::string pair = ninety::render_svg({{in.V, in.F, "before"}, {V, F, "after"}});
  const auto count = [&](const std::string& s) {
    return std::distance(std::sregex_iterator(s.begin(), s.end(), polygon), std::sregex_iterator());
  };
  CHECK(count(pair) == static_cast<long>(in.F.size() / 3 + F.size() / 3));
  CHECK_THAT(pair, Catch::Contains("width=\"840\""));
  CHECK_THAT(pair, Catch::Contains(std::to_string(F.size() / 3) + " triangles, 0 obtuse"));
  CHECK_THAT(pair, Catch::Contains(std::to_string(in.F.size() / 3) + " triangles, 1035 obtuse"));

  o.up = 'w';
  CHECK_THROWS_AS(ninety::render_svg({panel}, o), ninety::Error);
  panel.F[5] = 6;
  CHECK_THAT(error_of([&] { ninety::render_svg({panel}); }), Catch::Contains("vertex 6"));
  CHECK_THROWS_AS(ninety::render_svg(std::vector<ninety::SvgPanel>{}), ninety::Error);
}
