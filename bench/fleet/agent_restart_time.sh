#!/usr/bin/env bash
# How long a killed agent process takes to come back (docs/benchmarks/restart.md): runs a
# mission through scripts/launch.sh, SIGKILLs one agent process when the sim's trajectory log
# reaches STEP, and times the kill to the restarted process's "replayed ..." line (launcher
# poll, process start, scenario, journal read, replay) and to its first step answered after
# it (DDS discovery included: the next line of the sim's log). The sim waits for the robot up
# to --step-timeout-s (default 5 s), which this must stay below. Prints one JSON line
# ("back": false and the robots lost when it did not come back in time).
# A benchmark, not a ctest.
#
#   bench/fleet/agent_restart_time.sh SCENARIO LABEL STEP [--domain N] [--out DIR] [launch args...]
#
# SCENARIO: a YAML file, or gen:T:R:SEED for `tcf generate` run with --agents-per-process 100.
# LABEL: the agent process to kill (r1, r0-99, ...).
set -euo pipefail
repo="$(cd "$(dirname "$0")/../.." && pwd)"
[ "${1:-}" = -h ] || [ "${1:-}" = --help ] &&
  { awk 'NR > 1 && /^#/ { sub(/^# ?/, ""); print; next } NR > 1 { exit }' "$0"; exit 0; }
[ $# -ge 3 ] || { echo "agent_restart_time.sh: SCENARIO LABEL STEP needed (see --help)" >&2; exit 2; }
scenario="$1" label="$2" step="$3"
shift 3
domain=101 out=""
extra=()
while [ $# -gt 0 ]; do
  case "$1" in
    --domain) domain="$2"; shift 2 ;;
    --out) out="$2"; shift 2 ;;
    *) extra+=("$1"); shift ;;
  esac
done
[[ "$step" =~ ^[0-9]+$ ]] || { echo "agent_restart_time.sh: STEP: $step is not a whole number" >&2; exit 2; }
bin="${TCF_BIN_DIR:-$repo/build/bin}"
out="${out:-$(mktemp -d /tmp/tcf-agent-restart.XXXXXX)}"
mkdir -p "$out"
export CYCLONEDDS_URI="${CYCLONEDDS_URI:-file://$repo/configs/dds/loopback.xml}"
if [[ "$scenario" == gen:* ]]; then
  IFS=: read -r _ tasks robots seed <<<"$scenario"
  file="$out/gen-${tasks}T-${robots}R-s$seed.yaml"
  "$bin/tcf" generate --tasks "$tasks" --robots "$robots" --seed "$seed" --out "$file"
  extra+=(--agents-per-process 100)
else
  file="$scenario"
fi
run="$out/run"
bash "$repo/scripts/launch.sh" "$file" --out "$run" --domain "$domain" --no-record "${extra[@]}" \
  >"$run.log" 2>&1 &
launcher=$!
trap 'kill -TERM "$launcher" 2>/dev/null || true' EXIT
lines() { { wc -l <"$run/trajectory.jsonl"; } 2>/dev/null || echo 0; }
until [ "$(lines)" -ge "$step" ]; do
  kill -0 "$launcher" 2>/dev/null || { echo "agent_restart_time.sh: mission ended first: $run.log" >&2; exit 1; }
  sleep 0.02
done
pid="$(awk -v l="$label" '$1 == l { p = $2 } END { print p }' "$run/pids")"
[ -n "$pid" ] || { echo "agent_restart_time.sh: no process $label" >&2; exit 2; }
killed_at_lines="$(lines)"
kill -KILL "$pid"
t0=$(date +%s.%N)
# Bounded: a process not back before the mission ends (its robots lost at the step
# timeout) never logs the replay; then "back" is false.
back=true
until grep -q "replayed" "$run/logs/$label.log" 2>/dev/null; do
  kill -0 "$launcher" 2>/dev/null || { back=false; break; }
  sleep 0.005
done
t1=$(date +%s.%N)
until [ "$(lines)" -gt "$((killed_at_lines + 1))" ] || ! kill -0 "$launcher" 2>/dev/null; do
  sleep 0.005
done
t2=$(date +%s.%N)
replay="$(sed -n 's/.*replayed \([0-9]*\) journaled robot steps .* in \([0-9.]*\) s (read.*/\1 \2/p' "$run/logs/$label.log" | tail -1)"
wait "$launcher" || [ "$back" = false ] || { echo "agent_restart_time.sh: mission failed: $run.log" >&2; exit 1; }
trap - EXIT
python3 - "$t0" "$t1" "$t2" "$killed_at_lines" "$replay" "$label" "$(uptime | sed 's/.*load average: //')" "$back" "$run/report.json" <<'PY'
import json, sys
t0, t1, t2 = map(float, sys.argv[1:4])
steps, replay_s = (sys.argv[5].split() + ["0", "0"])[:2]
report = json.load(open(sys.argv[9]))
print(json.dumps({"process": sys.argv[6], "killed_at_step": int(sys.argv[4]),
                  "back": sys.argv[8] == "true", "lost_robots": len(report["lost_robots"]),
                  "replayed_robot_steps": int(steps), "replay_s": float(replay_s),
                  "kill_to_replayed_s": round(t1 - t0, 3), "kill_to_next_step_s": round(t2 - t0, 3),
                  "load_average": sys.argv[7]}))
PY
