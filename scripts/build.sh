#!/usr/bin/env bash
# Release build into build/, executables in build/bin/.
#   scripts/build.sh [TARGET...]   only these targets (default: everything, tests and benchmarks)
set -euo pipefail
repo="$(cd "$(dirname "$0")/.." && pwd)"
jobs="${TCF_BUILD_JOBS:-$(nproc)}"
launcher=()
if command -v ccache >/dev/null; then  # a rebuild of another checkout reuses the objects
  export CCACHE_BASEDIR="${CCACHE_BASEDIR:-$repo}"
  launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
fi
cmake -S "$repo" -B "$repo/build" -DCMAKE_BUILD_TYPE=Release "${launcher[@]}" >/dev/null
targets=()
for t in "$@"; do targets+=(--target "$t"); done
cmake --build "$repo/build" -j "$jobs" "${targets[@]}"
