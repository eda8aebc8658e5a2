// Uses only the installed public headers: reads a mesh, remeshes it with the
// flat-array and the Eigen API, checks the contract, writes an SVG.
#include <cstdio>
#include <fstream>

#include <ninety/eigen.h>
#include <ninety/ninety.h>
#include <ninety/svg.h>

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: consumer MESH OUT.svg\n");
    return 2;
  }
  try {
    std::vector<double> V;
    std::vector<std::int32_t> F;
    ninety::read_mesh(argv[1], V, F);
    const ninety::Stats before = ninety::stats(V, F);

    ninety::Options options;
    options.threads = 1;
    std::vector<double> V2;
    std::vector<std::int32_t> F2;
    const ninety::Report report = ninety::remesh(V, F, V2, F2, options);
    const ninety::Contract contract = ninety::check(V, F, V2, F2);

    Eigen::MatrixXd EV(static_cast<Eigen::Index>(V.size() / 3), 3);
    Eigen::MatrixXi EF(static_cast<Eigen::Index>(F.size() / 3), 3);
    for (Eigen::Index i = 0; i < EV.rows(); ++i)
      for (Eigen::Index j = 0; j < 3; ++j) EV(i, j) = V[static_cast<std::size_t>(3 * i + j)];
    for (Eigen::Index i = 0; i < EF.rows(); ++i)
      for (Eigen::Index j = 0; j < 3; ++j) EF(i, j) = F[static_cast<std::size_t>(3 * i + j)];
    const ninety::Report eigen_report = ninety::remesh(EV, EF, options);

    std::ofstream(argv[2]) << ninety::render_svg({{V, F, "before"}, {V2, F2, "after"}});
    std::printf("ninety %s: %zu obtuse of %zu -> %lld of %lld (%s), contract %s, eigen %lld x %lld\n",
                ninety::version().c_str(), before.obtuse, before.faces, static_cast<long long>(report.out.obtuse),
                static_cast<long long>(report.out.faces), report.stop_reason.c_str(), contract.ok ? "ok" : "violated",
                static_cast<long long>(EV.rows()), static_cast<long long>(EF.rows()));
    const bool same = EF.rows() == static_cast<Eigen::Index>(F2.size() / 3) && eigen_report.out.obtuse == report.out.obtuse;
    return report.done() && contract.ok && same ? 0 : 1;
  } catch (const ninety::Error& e) {
    std::fprintf(stderr, "consumer: %s\n", e.what());
    return 1;
  }
}
