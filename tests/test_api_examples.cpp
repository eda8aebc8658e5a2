// The C++ snippets of docs/api.md, as written there (only the public
// headers), run from the source root: keep the two in step.
#include <catch2/catch.hpp>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include <ninety/eigen.h>
#include <ninety/ninety.h>
#include <ninety/svg.h>

namespace {

struct InSourceRoot {
  std::filesystem::path previous = std::filesystem::current_path();
  InSourceRoot() { std::filesystem::current_path(NINETY_SOURCE_DIR); }
  ~InSourceRoot() { std::filesystem::current_path(previous); }
};

}  // namespace

TEST_CASE("api: the C++ examples of docs/api.md run as documented", "[api]") {
  InSourceRoot here;
  const std::filesystem::path scratch =
      std::filesystem::temp_directory_path() / ("ninety-api-examples-" + std::to_string(::getpid()));
  std::filesystem::create_directories(scratch);

  // "C++ quick start"
  std::vector<double> V;
  std::vector<std::int32_t> F;
  ninety::read_mesh("data/dr_femur.obj", V, F);

  ninety::Options options;
  options.max_angle = 90;
  options.threads = 1;
  std::vector<double> V2;
  std::vector<std::int32_t> F2;
  ninety::Report report = ninety::remesh(V, F, V2, F2, options);
  CHECK(report.done());
  CHECK(report.out.obtuse == 0);
  CHECK(report.in.obtuse == 1035);
  CHECK(report.in.faces == 8282);
  CHECK(report.out.faces == 8170);  // the default schedule (hybrid)

  ninety::Stats s = ninety::stats(V2, F2);
  CHECK(s.obtuse == 0);
  ninety::Contract c = ninety::check(V, F, V2, F2);
  CHECK(c.ok);
  ninety::write_mesh((scratch / "femur_non_obtuse.ply").string(), V2, F2);

  // "With Eigen"
  {
    Eigen::MatrixXd EV(static_cast<Eigen::Index>(V.size() / 3), 3);
    Eigen::MatrixXi EF(static_cast<Eigen::Index>(F.size() / 3), 3);
    for (Eigen::Index i = 0; i < EV.rows(); ++i)
      for (Eigen::Index j = 0; j < 3; ++j) EV(i, j) = V[static_cast<std::size_t>(3 * i + j)];
    for (Eigen::Index i = 0; i < EF.rows(); ++i)
      for (Eigen::Index j = 0; j < 3; ++j) EF(i, j) = F[static_cast<std::size_t>(3 * i + j)];
    Eigen::MatrixXd EV2;
    Eigen::MatrixXi EF2;
    ninety::Report r = ninety::remesh(EV, EF, EV2, EF2, options);
    ninety::Stats es = ninety::stats(EV2, EF2, 90.0);
    CHECK(r.done());
    CHECK(es.obtuse == 0);
    CHECK(EF2.rows() == 8170);
  }

  // "Errors"
  std::vector<std::int32_t> flipped = F;
  std::swap(flipped[0], flipped[1]);
  std::string message;
  ninety::Options strict;
  strict.strict = true;
  try {
    ninety::remesh(V, flipped, strict);
  } catch (const ninety::Error& e) {
    message = e.what();
  }
  CHECK_THAT(message, Catch::StartsWith("input mesh: edge ("));
  CHECK_THAT(message, Catch::Contains("inconsistent orientation"));
  CHECK_THAT(message, Catch::EndsWith("numbered from 1)"));

  // "SVG"
  ninety::SvgOptions o;
  o.up = 'z';
  o.title = "femur";
  std::string svg = ninety::render_svg({{V, F, "before"}, {V2, F2, "after"}}, o);
  std::ofstream((scratch / "femur.svg").string()) << svg;
  CHECK(std::filesystem::file_size(scratch / "femur.svg") == svg.size());

  ninety::Options bad;
  bad.max_angle = 50;
  try {
    ninety::remesh(V, F, V2, F2, bad);
    FAIL("no error");
  } catch (const ninety::Error& e) {
    CHECK(std::string(e.what()) == "option max_angle: 50 is out of range [60, 179]");
  }
  std::filesystem::remove_all(scratch);
}
