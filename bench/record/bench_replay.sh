#!/usr/bin/env bash
# How long `dashboard --replay` takes on a recording (target: the 16T-3R mission.mcap in
# under 1 s): RUNS replays as fast as possible into the state model (no views), each timed by
# /usr/bin/time; prints one JSON object with every run's wall and CPU seconds and peak
# memory, their medians, the file's size and the final step the replay reached.
#   bench/record/bench_replay.sh FILE.mcap [--runs N] [--bin DIR]
set -euo pipefail
repo="$(cd "$(dirname "$0")/../.." && pwd)"
file="${1:?usage: bench_replay.sh FILE.mcap [--runs N] [--bin DIR]}"
shift
runs=5 bin="$repo/build/bin"
while [ $# -gt 0 ]; do
  case "$1" in
    --runs) runs="$2"; shift 2 ;;
    --bin) bin="$2"; shift 2 ;;
    *) echo "bench_replay: unknown option $1" >&2; exit 2 ;;
  esac
done
[ -f "$file" ] || { echo "bench_replay: $file: no such file" >&2; exit 2; }
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
rows=()
for i in $(seq "$runs"); do
  /usr/bin/time -f '%e %U %S %M' -o "$work/time" "$bin/dashboard" --replay "$file" \
    --replay-speed 0 --exit-when-done --quiet --state-out "$work/state.json"
  read -r wall user sys rss <"$work/time"
  rows+=("{\"wall_s\": $wall, \"cpu_s\": $(awk -v u="$user" -v s="$sys" 'BEGIN { print u + s }'), \"max_rss_kb\": $rss}")
done
median() { sort -g | awk '{ v[NR] = $1 } END { print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }'; }
field() { printf '%s\n' "${rows[@]}" | sed -n "s/.*\"$1\": \([0-9.]*\).*/\1/p"; }
steps="$(sed -n 's/^  "steps": \([0-9]*\),*$/\1/p' "$work/state.json")"
printf '{"file": "%s", "bytes": %s, "steps": %s, "runs": [%s],\n "median_wall_s": %s, "median_cpu_s": %s, "load": "%s"}\n' \
  "$file" "$(stat -c %s "$file")" "${steps:-null}" "$(IFS=,; echo "${rows[*]}")" \
  "$(field wall_s | median)" "$(field cpu_s | median)" "$(cut -d' ' -f1-3 /proc/loadavg)"
