#!/usr/bin/env bash
# Step rate of whole missions through scripts/launch.sh on loopback, on emulated hosts
# (--hosts), with packet loss, and with DDS Security: one JSON object per line and mode,
# {"mission","mode","steps","steps_per_s":[each round],"median_steps_per_s","launcher_s":[...]}.
# Steps/s = the report's steps / wall_time_s (plan published to the last snapshot).
#
#   scripts/lib/bench_hosts.sh [--scenario NAME] [--rounds N] [--domain D] [--modes LIST]
#
# --scenario NAME  configs/scenarios/NAME.yaml (default 31T-6R50)
# --rounds N       runs per mode (default 3)
# --domain D       DDS domain of the loopback runs (default 210)
# --modes LIST     comma-separated of: loopback, hosts, loss10, loss30, secure, secure_hosts
#                  (default loopback,hosts,loss10,loss30,secure)
set -euo pipefail
repo="$(cd "$(dirname "$0")/../.." && pwd)"
scenario=31T-6R50
rounds=3
domain=210
modes=loopback,hosts,loss10,loss30,secure
while [ $# -gt 0 ]; do
  case "$1" in
    -h|--help) awk 'NR > 1 && !/^#/ { exit } NR > 1' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    --scenario) scenario="${2:?}"; shift 2 ;;
    --rounds) rounds="${2:?}"; shift 2 ;;
    --domain) domain="${2:?}"; shift 2 ;;
    --modes) modes="${2:?}"; shift 2 ;;
    *) echo "bench_hosts: unknown option $1 (see --help)" >&2; exit 2 ;;
  esac
done
file="$repo/configs/scenarios/$scenario.yaml"
[ -f "$file" ] || { echo "bench_hosts: $file: scenario not found" >&2; exit 2; }
export CYCLONEDDS_URI="file://$repo/configs/dds/loopback.xml"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
if [[ ",$modes," == *,secure* ]]; then
  bash "$repo/scripts/make-certs.sh" "$work/certs" --scenario "$file" >/dev/null
fi

for mode in ${modes//,/ }; do
  case "$mode" in
    loopback) args=() ;;
    hosts) args=(--hosts) ;;
    loss10) args=(--hosts --loss 10) ;;
    loss30) args=(--hosts --loss 30) ;;
    secure) args=(--secure "$work/certs") ;;
    secure_hosts) args=(--hosts --secure "$work/certs") ;;
    *) echo "bench_hosts: unknown mode $mode" >&2; exit 2 ;;
  esac
  rates=()
  walls=()
  steps=0
  for _ in $(seq "$rounds"); do
    start=$(date +%s.%N)
    bash "$repo/scripts/launch.sh" "$file" --out "$work/out" --domain "$domain" "${args[@]}" \
      --timeout 300 >"$work/launch.log" 2>&1 || { cat "$work/launch.log" >&2; exit 1; }
    end=$(date +%s.%N)
    report="$work/out/report.json"
    steps="$(sed -n 's/^  "steps": \([0-9]*\),*$/\1/p' "$report")"
    wall="$(sed -n 's/^  "wall_time_s": \([0-9.eE+-]*\),*$/\1/p' "$report")"
    rates+=("$(awk -v s="$steps" -v w="$wall" 'BEGIN { printf "%.0f", s / w }')")
    walls+=("$(awk -v a="$start" -v b="$end" 'BEGIN { printf "%.2f", b - a }')")
  done
  median="$(printf '%s\n' "${rates[@]}" | sort -n | awk '{ v[NR] = $1 } END { print v[int((NR + 1) / 2)] }')"
  printf '{"mission": "%s", "mode": "%s", "steps": %s, "steps_per_s": [%s], "median_steps_per_s": %s, "launcher_s": [%s]}\n' \
    "$scenario" "$mode" "$steps" "$(IFS=,; echo "${rates[*]}")" "$median" "$(IFS=,; echo "${walls[*]}")"
done
