#!/usr/bin/env bash
# What recording a mission costs, in paired runs: ROUNDS rounds of the same mission through
# scripts/launch.sh, each round without a recording (--no-record), then with the recording
# dashboard (mission.mcap, camera frames at 2 Hz), then (--no-camera-runs to skip) with it but
# no frames (--record-camera-hz 0); alternating, so that load from other work hits all alike.
# Prints one JSON object: per run the steps/s from report.json, the CPU seconds of every
# process of the mission (bash `times` of the launcher's children), of the sim (its log) and
# of the recording dashboard (its log), the 1-minute load average before and after, the
# recording's size; per round the ratios record / plain (steps/s, CPU); their medians, min and
# max; the cost in % of steps/s (100 x (1 - median ratio)) against the 5 % target; whether two
# recordings are identical (tests/record/js/compare_mcap.cjs, when node_modules are installed).
#   bench/record/bench_record.sh [--rounds N] [--no-camera-runs] [--scenario FILE] [--domain D]
#                                [--bin DIR] [--js DIR] [--work DIR] [--compression zstd|none]
set -euo pipefail
repo="$(cd "$(dirname "$0")/../.." && pwd)"
rounds=5 nocamera=1 scenario="$repo/configs/scenarios/16T-3R.yaml" domain=226 bin="$repo/build/bin"
js="$repo/build/tests/record/mission_work/js" work="$repo/build/bench_record" compression=zstd
usage() { sed -n '2,13p' "$0" | sed 's/^# \{0,1\}//'; }
while [ $# -gt 0 ]; do
  case "$1" in
    --rounds) rounds="$2"; shift 2 ;;
    --no-camera-runs) nocamera=0; shift ;;
    --scenario) scenario="$2"; shift 2 ;;
    --domain) domain="$2"; shift 2 ;;
    --bin) bin="$2"; shift 2 ;;
    --js) js="$2"; shift 2 ;;
    --work) work="$2"; shift 2 ;;
    --compression) compression="$2"; shift 2 ;;
    -h|--help) usage; exit 0 ;;
    *) echo "bench_record: unknown option $1" >&2; exit 2 ;;
  esac
done
case "$rounds" in ''|*[!0-9]*|0) echo "bench_record: --rounds needs a positive integer" >&2; exit 2 ;; esac
export CYCLONEDDS_URI="file://$repo/configs/dds/loopback.xml"
mkdir -p "$work"

cpu_seconds() {  # user + sys seconds of the waited-for children in a `times` output FILE
  tail -n 1 "$1" |
    awk '{ split($1, u, /[ms]/); split($2, s, /[ms]/); print u[1] * 60 + u[2] + s[1] * 60 + s[2] }'
}
load1() { cut -d' ' -f1 /proc/loadavg; }

run() {  # label, extra launch options...
  local label="$1" out="$work/$1"
  shift
  rm -rf "$out"
  local before after load_before load_after
  load_before="$(load1)"
  times >"$work/before.txt"  # in this shell: inside $(...) it would count a subshell's children
  bash "$repo/scripts/launch.sh" "$scenario" --out "$out" --domain "$domain" --bin "$bin" \
    --timeout 600 "$@" >"$work/$label.log" 2>&1 || { echo "bench_record: $label failed" >&2; exit 1; }
  times >"$work/after.txt"
  load_after="$(load1)"
  before="$(cpu_seconds "$work/before.txt")"
  after="$(cpu_seconds "$work/after.txt")"
  local rate size=0 dashboard_cpu=0 sim_cpu=0
  rate="$(sed -n 's/^  "step_rate_hz": \([0-9.eE+-]*\),*$/\1/p' "$out/report.json")"
  [ -f "$out/mission.mcap" ] && size="$(stat -c %s "$out/mission.mcap")"
  [ -f "$out/logs/dashboard.log" ] &&
    dashboard_cpu="$(sed -n 's/.*; \([0-9.]*\) s CPU$/\1/p' "$out/logs/dashboard.log" | tail -n 1)"
  sim_cpu="$(sed -n 's/.*info: \([0-9.]*\) s CPU, .*/\1/p' "$out/logs/sim.log" | tail -n 1)"
  echo "{\"run\": \"$label\", \"steps_per_s\": $rate, \"cpu_s\": $(awk -v a="$after" -v b="$before" 'BEGIN { printf "%.2f", a - b }'), \"sim_cpu_s\": ${sim_cpu:-0}, \"dashboard_cpu_s\": ${dashboard_cpu:-0}, \"load1_before\": $load_before, \"load1_after\": $load_after, \"mcap_bytes\": $size}"
}

results=()
for i in $(seq "$rounds"); do
  results+=("$(run "plain$i" --no-record)")
  results+=("$(run "record$i" --record-compression "$compression")")
  [ "$nocamera" -eq 1 ] &&
    results+=("$(run "nocamera$i" --record-compression "$compression" --record-camera-hz 0)")
done
median() { sort -g | awk '{ v[NR] = $1 } END { print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }'; }
range() { sort -g | awk 'NR == 1 { lo = $1 } { hi = $1 } END { printf "[%s, %s]", lo, hi }'; }
field() { printf '%s\n' "${results[@]}" | grep "\"run\": \"$1[0-9]" | sed -n "s/.*\"$2\": \([0-9.eE+-]*\).*/\1/p"; }
ratios() {  # per round: field $3 of run $1 over run $2
  paste <(field "$1" "$3") <(field "$2" "$3") | awk '{ printf "%.4f\n", $1 / $2 }'
}
stats() { local v; v="$(cat)"; printf '{"median": %s, "range": %s}' "$(median <<<"$v")" "$(range <<<"$v")"; }
same="null"
if [ "$rounds" -ge 2 ] && [ -f "$js/compare_mcap.cjs" ]; then
  node "$js/compare_mcap.cjs" "$work/record1/mission.mcap" "$work/record2/mission.mcap" \
    >"$work/compare.txt" 2>&1 && same=true || same=false
fi
rate_ratio="$(ratios record plain steps_per_s | median)"
printf '{\n  "scenario": "%s",\n  "compression": "%s",\n  "rounds": %s,\n  "runs": [\n    %s\n  ],\n' \
  "$(basename "$scenario")" "$compression" "$rounds" \
  "$(IFS=$'\n'; printf '%s' "${results[*]}" | paste -sd, | sed 's/},{/},\n    {/g')"
printf '  "load1": %s,\n' "$( (field '[a-z]*' load1_before; field '[a-z]*' load1_after) | range)"
printf '  "median_steps_per_s": {"plain": %s, "record": %s, "record_no_camera": %s},\n' \
  "$(field plain steps_per_s | median)" "$(field record steps_per_s | median)" \
  "$(field nocamera steps_per_s | median)"
printf '  "median_cpu_s": {"plain": %s, "record": %s, "record_no_camera": %s},\n' \
  "$(field plain cpu_s | median)" "$(field record cpu_s | median)" "$(field nocamera cpu_s | median)"
printf '  "median_dashboard_cpu_s": {"record": %s, "record_no_camera": %s},\n' \
  "$(field record dashboard_cpu_s | median)" "$(field nocamera dashboard_cpu_s | median)"
printf '  "paired_record_over_plain": {"steps_per_s": %s, "cpu_s": %s},\n' \
  "$(ratios record plain steps_per_s | stats)" "$(ratios record plain cpu_s | stats)"
[ "$nocamera" -eq 1 ] &&
  printf '  "paired_no_camera_over_plain": {"steps_per_s": %s, "cpu_s": %s},\n' \
    "$(ratios nocamera plain steps_per_s | stats)" "$(ratios nocamera plain cpu_s | stats)"
printf '  "recording_cost_percent": %s,\n  "target_percent": 5,\n  "target_met": %s,\n' \
  "$(awk -v r="$rate_ratio" 'BEGIN { printf "%.1f", 100 * (1 - r) }')" \
  "$(awk -v r="$rate_ratio" 'BEGIN { print (1 - r < 0.05) ? "true" : "false" }')"
printf '  "median_mcap_bytes": %s,\n  "recordings_identical": %s\n}\n' \
  "$(field record mcap_bytes | median)" "$same"
