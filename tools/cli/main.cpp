// ninety: the command-line program. `ninety remesh`, `ninety stats`,
// `ninety gen`; exit 0 on success, 2 on bad input, 1 on an internal error.
#include <cstdio>
#include <cstring>
#include <exception>
#include <string>
#include <system_error>

#include "commands.h"
#include "mesh/input_error.h"

namespace {

void usage(std::FILE* to) {
  std::fputs(
      "usage: ninety COMMAND ...\n"
      "  remesh IN -o OUT [--max-angle DEG] [--min-angle DEG|auto] [--seed S] [--max-passes N]\n"
      "         [--time-limit SEC] [--report FILE.json] [--threads N] [--darts N] [--schedule S]\n"
      "         [--relax-after N] [--failures-per-effort N] [--smoothing-sweeps N]\n"
      "         [--sliver-degrees DEG] [--check] [--quiet]\n"
      "  stats IN [--json] [--max-angle DEG]\n"
      "  check IN OUT [--max-angle DEG] [--min-angle DEG|auto] [--json]\n"
      "  gen KIND --size N -o OUT [--seed S] [--jitter A] [--input MESH]\n"
      "      KIND: sphere, torus, blobs, gyroid, subdivide, planar-holes, hemisphere, cylinder\n"
      "  train --algo NAME[,NAME...]|all --meshes DIR|FILES -o POLICY.json [--steps N] [--runs R] [--seed S]\n"
      "        [--batch B] [--lr A] [--lambda L] [--epsilon E] [--curves CSV] [--plot SVG]\n"
      "  eval --schedules fixed,random,POLICY.json... --meshes DIR|FILES [--seeds K] [--json FILE]\n"
      "  average POLICY.json POLICY.json... -o OUT.json   (one policy: the mean of the nets' outputs)\n"
      "  (remesh --schedule hybrid|fixed|random|learned|POLICY.json picks the operator order; hybrid is the default)\n",
      to);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || !std::strcmp(argv[1], "--help") || !std::strcmp(argv[1], "-h")) {
    usage(argc < 2 ? stderr : stdout);
    return argc < 2 ? 2 : 0;
  }
  const std::string command = argv[1];
  try {
    if (command == "remesh") return ninety::cli::remesh_command(argc, argv);
    if (command == "stats") return ninety::cli::stats_command(argc, argv);
    if (command == "gen") return ninety::cli::gen_command(argc, argv);
    if (command == "check") return ninety::cli::check_command(argc, argv);
    if (command == "train") return ninety::cli::train_command(argc, argv);
    if (command == "eval") return ninety::cli::eval_command(argc, argv);
    if (command == "average") return ninety::cli::average_command(argc, argv);
    std::fprintf(stderr, "ninety: unknown command '%s'\n", command.c_str());
    usage(stderr);
    return 2;
  } catch (const ninety::InputError& e) {
    std::fprintf(stderr, "ninety %s: error: %s\n", command.c_str(), e.what());
    return 2;
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "ninety %s: error: out of memory (the mesh is too big for this machine)\n", command.c_str());
    return 2;
  } catch (const std::system_error& e) {
    // No memory left for a thread or its stack is the same condition.
    if (e.code() == std::errc::not_enough_memory || e.code() == std::errc::resource_unavailable_try_again) {
      std::fprintf(stderr, "ninety %s: error: out of memory (the mesh is too big for this machine): %s\n",
                   command.c_str(), e.what());
      return 2;
    }
    std::fprintf(stderr, "ninety %s: internal error: %s\n", command.c_str(), e.what());
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "ninety %s: internal error: %s\n", command.c_str(), e.what());
    return 1;
  }
}
