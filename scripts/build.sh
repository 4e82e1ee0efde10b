#!/usr/bin/env bash
# Release build into build/, executables in build/bin/.
#   scripts/build.sh [TARGET...]   only these targets (default: everything, tests and benchmarks)
set -euo pipefail
repo="$(cd "$(dirname "$0")/.." && pwd)"
jobs="${TCF_BUILD_JOBS:-$(nproc)}"
cmake -S "$repo" -B "$repo/build" -DCMAKE_BUILD_TYPE=Release >/dev/null
targets=()
for t in "$@"; do targets+=(--target "$t"); done
cmake --build "$repo/build" -j "$jobs" "${targets[@]}"
