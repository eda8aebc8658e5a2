// libFuzzer target: the PLY reader on arbitrary bytes, header included, then
// statistics and validation of whatever parses. The seeds
// (fuzz/corpus/fuzz_read_ply_ascii/) are ascii files; the binary body has its
// own target, fuzz_read_ply_binary.
#include "fuzz/fuzz_target.h"

NINETY_READER_FUZZ_TARGET("fuzz.ply")
