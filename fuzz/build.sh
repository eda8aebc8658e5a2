#!/usr/bin/env bash
# Builds the libFuzzer targets fuzz/fuzz_*.cpp (ASan + UBSan, clang from
# Debian's packages; fuzz/CMakeLists.txt) into build-fuzz/ and runs each for
# SECONDS (default 60), one per core at a time, from its seed corpus
# fuzz/corpus/<target>/, keeping what it learns in build-fuzz/corpus/<target>/.
# Exits non-zero when any target finds a crash, a sanitizer report, a leak, a
# timeout (a unit over 30 s) or an out-of-memory; the input is left in
# build-fuzz/artifacts/<target>/ and the log in build-fuzz/<target>.log. Each
# crash found becomes a regression test in tests/. fuzz/lsan.supp says why one
# leak report is suppressed.
# usage: [FUZZ_JOBS=N] fuzz/build.sh [SECONDS [TARGET...]]
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
shift || true
out=build-fuzz
cxx=$(command -v clang++-14 || command -v clang++)
cmake -S fuzz -B "$out" -DCMAKE_CXX_COMPILER="$cxx" > /dev/null
cmake --build "$out" -j"$(nproc)"

targets=("$@")
[ ${#targets[@]} -gt 0 ] || for source in fuzz/fuzz_*.cpp; do targets+=("$(basename "$source" .cpp)"); done

fuzz() {  # TARGET: its exit code goes to build-fuzz/TARGET.rc
  local rc=0
  mkdir -p "$out/corpus/$1" "$out/artifacts/$1"
  LSAN_OPTIONS="suppressions=$PWD/fuzz/lsan.supp" "$out/$1" -max_total_time="$seconds" -timeout=30 \
    -rss_limit_mb=2048 -print_final_stats=1 -artifact_prefix="$out/artifacts/$1/" \
    "$out/corpus/$1" "fuzz/corpus/$1" > "$out/$1.log" 2>&1 || rc=$?
  echo "$rc" > "$out/$1.rc"
}
# FUZZ_JOBS targets at a time (default: one per core).
for t in "${targets[@]}"; do
  while [ "$(jobs -rp | wc -l)" -ge "${FUZZ_JOBS:-$(nproc)}" ]; do wait -n; done
  fuzz "$t" &
done
wait

failed=()
for t in "${targets[@]}"; do
  if [ "$(cat "$out/$t.rc")" = 0 ]; then
    runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$out/$t.log")
    echo "$t: $runs runs in $seconds s, no crash ($(find "$out/corpus/$t" -type f | wc -l) corpus inputs)"
  else
    echo "$t: FAILED (log $out/$t.log, input in $out/artifacts/$t/):"
    grep -A 40 -m 1 -E "^==[0-9]+==|runtime error|ERROR: libFuzzer" "$out/$t.log" || tail -n 40 "$out/$t.log"
    failed+=("$t")
  fi
done
[ ${#failed[@]} -eq 0 ] || { echo "fuzzing found a problem in: ${failed[*]}"; exit 1; }
