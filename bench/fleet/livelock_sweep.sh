#!/usr/bin/env bash
# Livelock sweep: generated fleets `tcf generate --tasks T --robots R --seed S`,
# each run as a whole mission through scripts/launch.sh (K agents per process), one JSON
# line per run (completed, tasks done, steps, wall and step rate, the agents' no-progress
# events: the report's no_progress_events total, end reason) and a summary line at the end. A benchmark,
# not a ctest: a 100 x 400 fleet takes 10-60 s on 2 cores.
#
#   bench/fleet/livelock_sweep.sh [--tasks T] [--robots R] [--seeds "1 2 3"] [--domain N]
#                                 [--agents-per-process K] [--out DIR]
#
# Defaults: 400 tasks, 100 robots, seeds 1-30, domain 100, 100 agents per process, DIR a
# fresh /tmp/tcf-livelock.XXXXXX (each run's report and logs kept in DIR/seed-S). Exit 0 only
# when every run completed.
set -euo pipefail
repo="$(cd "$(dirname "$0")/../.." && pwd)"
tasks=400 robots=100 seeds="$(seq -s ' ' 1 30)" domain=100 per_process=100 out=""
while [[ $# -gt 0 ]]; do
  case "$1" in
    --tasks) tasks="$2"; shift 2 ;;
    --robots) robots="$2"; shift 2 ;;
    --seeds) seeds="$2"; shift 2 ;;
    --domain) domain="$2"; shift 2 ;;
    --agents-per-process) per_process="$2"; shift 2 ;;
    --out) out="$2"; shift 2 ;;
    -h|--help) sed -n '2,13p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "livelock_sweep.sh: unknown option $1" >&2; exit 2 ;;
  esac
done
bin="${TCF_BIN_DIR:-$repo/build/bin}"
out="${out:-$(mktemp -d /tmp/tcf-livelock.XXXXXX)}"
mkdir -p "$out"
export CYCLONEDDS_URI="${CYCLONEDDS_URI:-file://$repo/configs/dds/loopback.xml}"
runs=0 completed=0
for seed in $seeds; do
  dir="$out/seed-$seed"
  mkdir -p "$dir"
  "$bin/tcf" generate --tasks "$tasks" --robots "$robots" --seed "$seed" --out "$dir/fleet.yaml"
  start=$(date +%s.%N)
  bash "$repo/scripts/launch.sh" "$dir/fleet.yaml" --out "$dir/run" --domain "$domain" \
    --no-record --agents-per-process "$per_process" >"$dir/launch.log" 2>&1 || true
  end=$(date +%s.%N)
  line=$(python3 - "$dir/run/report.json" "$seed" "$tasks" "$robots" "$start" "$end" <<'EOF'
import json, sys
path, seed, tasks, robots, start, end = sys.argv[1:]
row = {"seed": int(seed), "tasks": int(tasks), "robots": int(robots),
       "launcher_wall_s": round(float(end) - float(start), 2)}
try:
    r = json.load(open(path))
    row.update(no_progress_events=r["no_progress_events"]["total"])
    row.update(completed=bool(r["completed"]), tasks_done=r["tasks_done"], steps=r["steps"],
               mission_wall_s=round(r["wall_time_s"], 2), step_rate_hz=round(r["step_rate_hz"]),
               end_reason=r["end_reason"])
except (OSError, ValueError, KeyError) as e:
    row.update(completed=False, error=f"no report: {e}")
print(json.dumps(row))
EOF
)
  echo "$line"
  runs=$((runs + 1))
  if [[ "$line" == *'"completed": true'* ]]; then completed=$((completed + 1)); fi
done
echo "{\"summary\": true, \"runs\": $runs, \"completed\": $completed, \"stalled\": $((runs - completed)), \"out\": \"$out\"}"
[[ $completed -eq $runs ]]
