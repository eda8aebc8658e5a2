// ninety: the command-line program. `ninety remesh`, `ninety stats`,
// `ninety gen`...; exit 0 on success, 2 on bad input, 1 on an internal error.
// Each command parses its own options (arguments.h); `ninety COMMAND --help`
// lists them.
#include <cstdio>
#include <cstring>
#include <exception>
#include <string>
#include <system_error>

#include "commands.h"
#include "mesh/input_error.h"

#ifndef NINETY_VERSION_STRING
#error "NINETY_VERSION_STRING must be the project's version (CMakeLists.txt)"
#endif

namespace {

void usage(std::FILE* to) {
  std::fputs(
      "usage: ninety COMMAND [OPTIONS]; ninety COMMAND --help lists its options, ninety --version the version\n"
      "  remesh IN -o OUT                  make IN non-obtuse, write OUT\n"
      "  stats IN                          counts, angles, histogram and topology of a mesh\n"
      "  check IN OUT                      verify the quality contract of OUT against IN\n"
      "  gen KIND --size N -o OUT          generated meshes: sphere, torus, blobs, gyroid, subdivide,\n"
      "                                    planar-holes, hemisphere, cylinder\n"
      "  train --algo NAME[,NAME...]|all --meshes DIR|FILES -o POLICY.json\n"
      "                                    learn an operator schedule\n"
      "  eval --schedules S,S... --meshes DIR|FILES\n"
      "                                    compare schedules: fixed, random, hybrid, learned, POLICY.json\n"
      "  average POLICY.json POLICY.json... -o OUT.json\n"
      "                                    one policy: the mean of the nets' outputs\n",
      to);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || !std::strcmp(argv[1], "--help") || !std::strcmp(argv[1], "-h")) {
    usage(argc < 2 ? stderr : stdout);
    return argc < 2 ? 2 : 0;
  }
  if (!std::strcmp(argv[1], "--version")) {
    std::printf("ninety %s\n", NINETY_VERSION_STRING);
    return 0;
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
