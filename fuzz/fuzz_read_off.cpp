// libFuzzer target: the OFF reader on arbitrary bytes, then statistics and
// validation of whatever parses (seeds: fuzz/corpus/fuzz_read_off/).
#include "fuzz/fuzz_target.h"

NINETY_READER_FUZZ_TARGET("fuzz.off")
