// The subcommands of the ninety program; each parses its own options.
#pragma once

namespace ninety::cli {

int remesh_command(int argc, char** argv);
int stats_command(int argc, char** argv);
int gen_command(int argc, char** argv);
int check_command(int argc, char** argv);
int train_command(int argc, char** argv);
int eval_command(int argc, char** argv);
int average_command(int argc, char** argv);

}  // namespace ninety::cli
