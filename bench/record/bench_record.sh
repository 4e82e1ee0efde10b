#!/usr/bin/env bash
# What recording a mission costs: ROUNDS pairs of the same mission through scripts/launch.sh,
# without (--no-record) and with the recording dashboard (mission.mcap), alternating so that
# load from other work hits both alike. Prints one JSON object: per run the steps/s from
# report.json, the CPU seconds of every process of the mission (bash `times` of the
# launcher's children), the recording's size; medians; whether the recordings' channels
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

children_cpu() {  # user + sys seconds of this shell's waited-for children so far
  times >"$work/times.txt"  # a builtin in this shell: a pipe would run it in a subshell
  tail -n 1 "$work/times.txt" |
    awk '{ split($1, u, /[ms]/); split($2, s, /[ms]/); print u[1] * 60 + u[2] + s[1] * 60 + s[2] }'
}

run() {  # label, extra launch options...
  local label="$1" out="$work/$1"
  shift
  rm -rf "$out"
  local before after
  before="$(children_cpu)"
  bash "$repo/scripts/launch.sh" "$scenario" --out "$out" --domain "$domain" --bin "$bin" \
    --timeout 600 "$@" >"$work/$label.log" 2>&1 || { echo "bench_record: $label failed" >&2; exit 1; }
  after="$(children_cpu)"
  local rate size=0
  rate="$(sed -n 's/^  "step_rate_hz": \([0-9.eE+-]*\),*$/\1/p' "$out/report.json")"
  [ -f "$out/mission.mcap" ] && size="$(stat -c %s "$out/mission.mcap")"
  echo "{\"run\": \"$label\", \"steps_per_s\": $rate, \"cpu_s\": $(awk -v a="$after" -v b="$before" 'BEGIN { printf "%.2f", a - b }'), \"mcap_bytes\": $size}"
}

results=()
for i in $(seq "$rounds"); do
  results+=("$(run "plain$i" --no-record)")
  results+=("$(run "record$i" --record-compression "$compression")")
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
printf '  "median_steps_per_s": {"plain": %s, "record": %s},\n' \
  "$(field plain steps_per_s | median)" "$(field record steps_per_s | median)"
printf '  "median_cpu_s": {"plain": %s, "record": %s},\n' \
  "$(field plain cpu_s | median)" "$(field record cpu_s | median)"
printf '  "median_mcap_bytes": %s,\n  "recordings_identical": %s\n}\n' \
  "$(field record mcap_bytes | median)" "$same"
