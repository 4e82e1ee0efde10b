#!/usr/bin/env bash
# Installs what is missing, builds, and runs every test (ctest, 2 jobs, per-test timeouts).
set -euo pipefail
repo="$(cd "$(dirname "$0")/.." && pwd)"
bash "$repo/scripts/setup.sh"
bash "$repo/scripts/build.sh"
export CYCLONEDDS_URI="file://$repo/configs/dds/loopback.xml"
cd "$repo/build"
ctest -j2 --output-on-failure --timeout 600 "$@"
