// `ninety gen KIND --size N -o OUT`: generated test meshes (see tools/generate).
#include "arguments.h"
#include "commands.h"
#include "mesh/input_error.h"

namespace ninety::cli {

int gen_command(int, char**) { throw InputError("gen: not built yet"); }

}  // namespace ninety::cli
