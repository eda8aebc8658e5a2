#!/usr/bin/env bash
# CI: the test suite under AddressSanitizer + UndefinedBehaviorSanitizer
# (build-asan/) and the tests that run passes on several threads under
# ThreadSanitizer (build-tsan/); gcc, -O1 with line tables (-g1) and
# assertions on, only the targets the tests need.
# Every sanitizer stops at its first report and writes it to
# <dir>/sanitizer-reports/, which must stay empty: a report fails the run
# even where it came from a CLI subprocess whose exit code a test ignores.
# usage: scripts/ci_sanitizers.sh [asan] [tsan]   (default: both)
set -euo pipefail
cd "$(dirname "$0")/.."

# Left out under ASan: the out-of-memory test (it limits the address space
# with ulimit -v, and ASan reserves terabytes of it up front) and the CMake
# consumer test (it builds an unsanitized program against the library).
asan_exclude='too big for the memory allowed|cmake consumer'
# Under TSan: every test that runs passes on more than one thread
# (determinism with 1, 2 and 8 threads, the end-to-end runs, the CLI remesh
# runs with SIGINT/SIGTERM and --check, the default hybrid schedule and the
# per-patch scheduler with 2 and 3 threads), and the boundary index whose
# BVH Embree builds on several threads -- the rest is serial code.
tsan_include='^determinism:|^predicates: the boundary index built on several threads|^e2e:|^cli: SIG|--check|^rl: the hybrid|^rl: the per-patch scheduler gives the same result'

build() {  # DIR SANITIZER-FLAGS [MORE-COMPILE-FLAGS]
  cmake -S . -B "$1" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-Og -g1" \
    -DCMAKE_CXX_FLAGS="$2 -fno-omit-frame-pointer ${3:-}" -DCMAKE_EXE_LINKER_FLAGS="$2" \
    -DNINETY_BUILD_PYTHON=OFF -DNINETY_BUILD_BENCH=OFF > /dev/null
  local t=$SECONDS
  cmake --build "$1" -j"$(nproc)" --target ninety ninety_tests
  echo "$1: built in $((SECONDS - t)) s"
}

run_tests() {  # DIR CTEST-ARGS...
  local dir=$1 reports=$PWD/$1/sanitizer-reports status=0
  shift
  local t=$SECONDS
  rm -rf "$reports" && mkdir -p "$reports"
  ASAN_OPTIONS="halt_on_error=1:detect_leaks=1:log_path=$reports/asan" \
  UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1:log_path=$reports/ubsan" \
  TSAN_OPTIONS="halt_on_error=1:second_deadlock_stack=1:suppressions=$PWD/scripts/tsan.supp:log_path=$reports/tsan" \
    ctest --test-dir "$dir" --output-on-failure -j2 "$@" || status=1
  echo "$dir: tests ran in $((SECONDS - t)) s"
  if compgen -G "$reports/*" > /dev/null; then
    cat "$reports"/*
    echo "sanitizer reports in $reports"
    status=1
  fi
  return $status
}

# The TSan set-up must report a race between loop bodies and nothing else
# (scripts/tsan/selftest.cpp).
tsan_selftest() {
  local exe=build-tsan/tsan_selftest options="halt_on_error=1:suppressions=$PWD/scripts/tsan.supp"
  c++ -std=c++17 -Og -g1 -fsanitize=thread -I"$PWD/scripts/tsan" "$PWD/scripts/tsan/selftest.cpp" -o "$exe" -ltbb
  TSAN_OPTIONS="$options" "$exe" clean || { echo "TSan self-test: a report without a race"; return 1; }
  if TSAN_OPTIONS="$options" "$exe" race 2> /dev/null; then echo "TSan self-test: the race went unreported"; return 1; fi
  # Without suppressions (TBB's own bookkeeping is reported then), nothing
  # may race with the caller's locals where a finished loop's frames were.
  # (Read whole first: grep -q leaving early would end the run by SIGPIPE,
  # and pipefail would then hide the match.)
  local reports
  reports=$(TSAN_OPTIONS="exitcode=0" "$exe" stack 2>&1 || true)
  if grep -q "#0 write_where_the_loop_was" <<< "$reports"; then
    echo "TSan self-test: the frames a loop left race with its caller"; return 1
  fi
  echo "TSan self-test: the race is reported, the rest is not"
}

sanitizers=("$@")
[ $# -gt 0 ] || sanitizers=(asan tsan)
status=0
for s in "${sanitizers[@]}"; do
  case $s in
    asan) # gcc 12 at -O1 with ASan warns "may be used uninitialized" inside
          # std::function (included by Catch2), a known false alarm of that mix.
          build build-asan "-fsanitize=address,undefined -fno-sanitize-recover=all" -Wno-maybe-uninitialized
          run_tests build-asan -E "$asan_exclude" || status=1 ;;
    tsan) # gcc 12's TSan cannot place its shadow memory under the address
          # randomization of newer kernels (vm.mmap_rnd_bits above 28): there
          # the TSan part (its build runs the tests to list them) runs without ASLR.
          if [ "$(cat /proc/sys/vm/mmap_rnd_bits 2>/dev/null || echo 28)" -gt 28 ] && [ -z "${NINETY_NO_ASLR:-}" ]; then
            NINETY_NO_ASLR=1 setarch "$(uname -m)" -R bash scripts/ci_sanitizers.sh tsan || status=1
            continue
          fi
          # scripts/tsan/tbb/ tells TSan what TBB synchronises (see there).
          build build-tsan "-fsanitize=thread" "-I$PWD/scripts/tsan"
          tsan_selftest || status=1
          run_tests build-tsan -R "$tsan_include" || status=1 ;;
    *) echo "unknown sanitizer '$s' (asan, tsan)"; exit 2 ;;
  esac
done
exit $status
