#!/usr/bin/env bash
# What recording a mission costs: ROUNDS triples of the same mission through
# scripts/launch.sh, without (--no-record), with the recording dashboard (mission.mcap, camera
# frames at 2 Hz) and with it but no camera frames (--record-camera-hz 0), alternating so that
# load from other work hits all alike. Prints one JSON object: per run the steps/s from
# report.json, the CPU seconds of every process of the mission (bash `times` of the
# launcher's children) and of the recording dashboard (its log), the recording's size; medians; whether the recordings' channels
# are identical (tests/record/js/compare_mcap.cjs, when node_modules are installed).
#   bench/record/bench_record.sh [--rounds N] [--scenario FILE] [--domain D] [--bin DIR]
#                                [--js DIR] [--work DIR] [--compression zstd|none]
set -euo pipefail
repo="$(cd "$(dirname "$0")/../.." && pwd)"
rounds=3 scenario="$repo/configs/scenarios/16T-3R.yaml" domain=226 bin="$repo/build/bin"
js="$repo/build/tests/record/mission_work/js" work="$repo/build/bench_record" compression=zstd
while [ $# -gt 0 ]; do
  case "$1" in
    --rounds) rounds="$2"; shift 2 ;;
    --scenario) scenario="$2"; shift 2 ;;
    --domain) domain="$2"; shift 2 ;;
    --bin) bin="$2"; shift 2 ;;
    --js) js="$2"; shift 2 ;;
    --work) work="$2"; shift 2 ;;
    --compression) compression="$2"; shift 2 ;;
    *) echo "bench_record: unknown option $1" >&2; exit 2 ;;
  esac
done
export CYCLONEDDS_URI="file://$repo/configs/dds/loopback.xml"
mkdir -p "$work"

cpu_seconds() {  # user + sys seconds of the waited-for children in a `times` output FILE
  tail -n 1 "$1" |
    awk '{ split($1, u, /[ms]/); split($2, s, /[ms]/); print u[1] * 60 + u[2] + s[1] * 60 + s[2] }'
}

run() {  # label, extra launch options...
  local label="$1" out="$work/$1"
  shift
  rm -rf "$out"
  local before after
  times >"$work/before.txt"  # in this shell: inside $(...) it would count a subshell's children
  bash "$repo/scripts/launch.sh" "$scenario" --out "$out" --domain "$domain" --bin "$bin" \
    --timeout 600 "$@" >"$work/$label.log" 2>&1 || { echo "bench_record: $label failed" >&2; exit 1; }
  times >"$work/after.txt"
  before="$(cpu_seconds "$work/before.txt")"
  after="$(cpu_seconds "$work/after.txt")"
  local rate size=0
  rate="$(sed -n 's/^  "step_rate_hz": \([0-9.eE+-]*\),*$/\1/p' "$out/report.json")"
  local dashboard_cpu=0
  [ -f "$out/mission.mcap" ] && size="$(stat -c %s "$out/mission.mcap")"
  [ -f "$out/logs/dashboard.log" ] &&
    dashboard_cpu="$(sed -n 's/.*; \([0-9.]*\) s CPU$/\1/p' "$out/logs/dashboard.log" | tail -n 1)"
  echo "{\"run\": \"$label\", \"steps_per_s\": $rate, \"cpu_s\": $(awk -v a="$after" -v b="$before" 'BEGIN { printf "%.2f", a - b }'), \"dashboard_cpu_s\": ${dashboard_cpu:-0}, \"mcap_bytes\": $size}"
}

results=()
for i in $(seq "$rounds"); do
  results+=("$(run "plain$i" --no-record)")
  results+=("$(run "record$i" --record-compression "$compression")")
  results+=("$(run "nocamera$i" --record-compression "$compression" --record-camera-hz 0)")
done
median() { sort -g | awk '{ v[NR] = $1 } END { print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }'; }
field() { printf '%s\n' "${results[@]}" | grep "\"run\": \"$1" | sed -n "s/.*\"$2\": \([0-9.]*\).*/\1/p"; }
same="null"
if [ "$rounds" -ge 2 ] && [ -f "$js/compare_mcap.cjs" ]; then
  node "$js/compare_mcap.cjs" "$work/record1/mission.mcap" "$work/record2/mission.mcap" \
    >"$work/compare.txt" 2>&1 && same=true || same=false
fi
printf '{\n  "scenario": "%s",\n  "compression": "%s",\n  "runs": [\n    %s\n  ],\n' \
  "$(basename "$scenario")" "$compression" "$(IFS=$'\n'; printf '%s' "${results[*]}" | paste -sd, | sed 's/},{/},\n    {/g')"
printf '  "median_steps_per_s": {"plain": %s, "record": %s, "record_no_camera": %s},\n' \
  "$(field plain steps_per_s | median)" "$(field record steps_per_s | median)" \
  "$(field nocamera steps_per_s | median)"
printf '  "median_cpu_s": {"plain": %s, "record": %s, "record_no_camera": %s},\n' \
  "$(field plain cpu_s | median)" "$(field record cpu_s | median)" "$(field nocamera cpu_s | median)"
printf '  "median_mcap_bytes": %s,\n  "recordings_identical": %s\n}\n' \
  "$(field record mcap_bytes | median)" "$same"
