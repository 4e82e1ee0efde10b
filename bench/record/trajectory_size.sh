#!/usr/bin/env bash
# Trajectory log size: a generated fleet (`tcf generate --tasks T --robots R --seed S`) run
# twice through scripts/launch.sh for N steps, once writing trajectory.jsonl and once the
# compact trajectory.tcft; prints one JSON line with both sizes, bytes per step, their ratio
# and whether `tcf trajectory cat` of the compact file is the JSON-lines file byte for byte
# (the lockstep makes the two runs equal). A benchmark, not a ctest (the issue's target: at
# 1000 robots the compact log is at most 10 % of trajectory.jsonl).
#
#   bench/record/trajectory_size.sh [--tasks T] [--robots R] [--seed S] [--max-steps N]
#                                   [--agents-per-process K] [--domain D] [--out DIR]
#
# Defaults: 4000 tasks, 1000 robots, seed 1, 1000 steps, 100 agents per process, domain 101,
# DIR a fresh /tmp/tcf-trajectory-size.XXXXXX. Executables from $TCF_BIN_DIR or build/bin.
set -euo pipefail
repo="$(cd "$(dirname "$0")/../.." && pwd)"
tasks=4000 robots=1000 seed=1 steps=1000 per_process=100 domain=101 out=""
while [[ $# -gt 0 ]]; do
  case "$1" in
    --tasks) tasks="$2"; shift 2 ;;
    --robots) robots="$2"; shift 2 ;;
    --seed) seed="$2"; shift 2 ;;
    --max-steps) steps="$2"; shift 2 ;;
    --agents-per-process) per_process="$2"; shift 2 ;;
    --domain) domain="$2"; shift 2 ;;
    --out) out="$2"; shift 2 ;;
    -h|--help) sed -n '2,15p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "trajectory_size.sh: unknown option $1" >&2; exit 2 ;;
  esac
done
bin="${TCF_BIN_DIR:-$repo/build/bin}"
out="${out:-$(mktemp -d /tmp/tcf-trajectory-size.XXXXXX)}"
mkdir -p "$out"
export CYCLONEDDS_URI="${CYCLONEDDS_URI:-file://$repo/configs/dds/loopback.xml}"
"$bin/tcf" generate --tasks "$tasks" --robots "$robots" --seed "$seed" --out "$out/fleet.yaml"
for form in jsonl compact; do
  extra=()
  [ "$form" = compact ] && extra=(--compact-trajectory)
  # --max-steps ends the mission incomplete (exit 1): the log is what is measured.
  bash "$repo/scripts/launch.sh" "$out/fleet.yaml" --out "$out/$form" --domain "$domain" \
    --bin "$bin" --no-record --max-steps "$steps" --agents-per-process "$per_process" \
    "${extra[@]}" >"$out/$form.log" 2>&1 || true
done
jsonl="$out/jsonl/trajectory.jsonl"
compact="$out/compact/trajectory.tcft"
[ -s "$jsonl" ] && [ -s "$compact" ] || { echo "trajectory_size.sh: a run wrote no log ($out)" >&2; exit 1; }
identical=false
cmp -s <("$bin/tcf" trajectory cat "$compact") "$jsonl" && identical=true
lines="$(wc -l <"$jsonl")"
jsonl_bytes="$(stat -c %s "$jsonl")"
compact_bytes="$(stat -c %s "$compact")"
awk -v r="$robots" -v t="$tasks" -v n="$lines" -v j="$jsonl_bytes" -v c="$compact_bytes" \
  -v same="$identical" 'BEGIN {
  printf "{\"robots\":%d,\"tasks\":%d,\"steps\":%d,\"jsonl_bytes\":%d,\"compact_bytes\":%d,", r, t, n, j, c
  printf "\"jsonl_bytes_per_step\":%.0f,\"compact_bytes_per_step\":%.0f,\"ratio\":%.4f,\"identical\":%s}\n",
    j / n, c / n, c / j, same }'
[ "$identical" = true ]
