#!/usr/bin/env bash
# CI: a bounded fuzz smoke run. Installs clang from Debian's packages when
# missing, builds every fuzz target and runs each for SECONDS (default 20),
# one per core at a time; fails when any target finds a crash (fuzz/build.sh;
# docs/reliability.md).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install_missing.sh clang-14 libclang-rt-14-dev
bash fuzz/build.sh "${1:-20}"
