// libFuzzer target: the STL reader on arbitrary bytes as a .stl file, then
// statistics and validation of whatever parses (seeds: ascii files in
// fuzz/corpus/fuzz_read_stl_ascii/; a file not starting with "solid" goes
// to the binary reader, which fuzz_read_stl_binary covers in depth).
#include "fuzz/fuzz_target.h"

NINETY_READER_FUZZ_TARGET("fuzz.stl")
