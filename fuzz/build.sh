#!/usr/bin/env bash
# Builds the libFuzzer targets with ASan + UBSan (clang from Debian's
# packages) into build-fuzz/, and runs each for SECONDS (default 60) on the
# seed corpus in fuzz/corpus. Crashes land in build-fuzz/crash-*; each one
# found becomes a regression test in tests/.
# usage: fuzz/build.sh [SECONDS]
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
out=build-fuzz
mkdir -p "$out"
flags=(-std=c++17 -O1 -g -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined
       -Isrc -I. -isystem /usr/include/eigen3)
io_sources=(src/io/*.cpp src/quality/*.cpp src/mesh/*.cpp src/surface/*.cpp)
engine_sources=(src/engine/*.cpp kernels/*.cpp)
clang++ "${flags[@]}" fuzz/fuzz_readers.cpp "${io_sources[@]}" -o "$out/fuzz_readers" -lembree3 -ltbb
clang++ "${flags[@]}" fuzz/fuzz_remesh.cpp "${io_sources[@]}" "${engine_sources[@]}" -o "$out/fuzz_remesh" -lembree3 -ltbb
for target in fuzz_readers fuzz_remesh; do
  mkdir -p "$out/corpus_$target"
  (cd "$out" && ./$target -max_total_time="$seconds" -rss_limit_mb=4096 -artifact_prefix=./ \
      "corpus_$target" ../fuzz/corpus 2>&1 | tail -n 3)
done
