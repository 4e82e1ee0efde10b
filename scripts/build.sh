#!/usr/bin/env bash
# Release build into build/, executables in build/bin/.
set -euo pipefail
repo="$(cd "$(dirname "$0")/.." && pwd)"
jobs="${TCF_BUILD_JOBS:-$(nproc)}"
cmake -S "$repo" -B "$repo/build" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$repo/build" -j "$jobs"
