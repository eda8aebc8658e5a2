// libFuzzer target: the OBJ reader on arbitrary bytes, then statistics and
// validation of whatever parses (seeds: fuzz/corpus/fuzz_read_obj/).
#include "fuzz/fuzz_target.h"

NINETY_READER_FUZZ_TARGET("fuzz.obj")
