#!/usr/bin/env bash
# Cost of the sim's checkpoint and the agents' journals (docs/benchmarks/restart.md): whole
# missions through scripts/launch.sh, in pairs, with them (default) and with --no-checkpoint,
# A B A B ..., so that a drift of the shared machine's speed hits both. One JSON line per run
# (scenario, checkpoint on/off, steps, step rate from the report, the sim's CPU time per
# step, and with the checkpoint its count, mean wall and CPU time per write and their shares
# of the sim's wall and CPU time, from the sim's log; the agent processes' journal writes,
# time per write and the largest share of an agent process's wall and CPU time, bytes per
# robot and step, from their logs), then a summary line per scenario (medians, the step-rate
# ratio). A benchmark, not a ctest.
#
#   bench/fleet/checkpoint_cost.sh [--pairs N] [--domain N] [--out DIR] [SCENARIO ...]
#
# SCENARIO: a YAML file, or gen:T:R:SEED for `tcf generate --tasks T --robots R --seed SEED`
# run with --agents-per-process 100 (default: configs/scenarios/16T-3R.yaml gen:400:100:1).
# Defaults: 3 pairs, domain 100, DIR a fresh /tmp/tcf-checkpoint.XXXXXX.
set -euo pipefail
repo="$(cd "$(dirname "$0")/../.." && pwd)"
pairs=3 domain=100 out="" scenarios=()
while [[ $# -gt 0 ]]; do
  case "$1" in
    --pairs) pairs="$2"; shift 2 ;;
    --domain) domain="$2"; shift 2 ;;
    --out) out="$2"; shift 2 ;;
    -h|--help) awk 'NR > 1 && /^#/ { sub(/^# ?/, ""); print; next } NR > 1 { exit }' "$0"; exit 0 ;;
    -*) echo "checkpoint_cost.sh: unknown option $1" >&2; exit 2 ;;
    *) scenarios+=("$1"); shift ;;
  esac
done
[[ "$pairs" =~ ^[0-9]+$ ]] && [ "$pairs" -ge 1 ] || { echo "checkpoint_cost.sh: --pairs: $pairs is not a whole number >= 1" >&2; exit 2; }
[ "${#scenarios[@]}" -gt 0 ] || scenarios=("$repo/configs/scenarios/16T-3R.yaml" gen:400:100:1)
bin="${TCF_BIN_DIR:-$repo/build/bin}"
out="${out:-$(mktemp -d /tmp/tcf-checkpoint.XXXXXX)}"
mkdir -p "$out"
export CYCLONEDDS_URI="${CYCLONEDDS_URI:-file://$repo/configs/dds/loopback.xml}"

run_one() {  # scenario-file name extra... -> one JSON line; its rate in RATE
  local file="$1" name="$2" mode="$3"
  shift 3
  local dir="$out/$name-$mode-$run"
  bash "$repo/scripts/launch.sh" "$file" --out "$dir" --domain "$domain" --no-record "$@" \
    >"$dir.log" 2>&1 || { echo "checkpoint_cost.sh: $name $mode failed: $dir.log" >&2; exit 1; }
  python3 - "$dir" "$name" "$mode" <<'PY'
import json, re, sys
d, name, mode = sys.argv[1:4]
r = json.load(open(d + "/report.json"))
line = {"scenario": name, "checkpoint": mode == "on", "steps": r["steps"],
        "step_rate_hz": round(r["step_rate_hz"], 1)}
log = open(d + "/logs/sim.log").read()
m = re.search(r"([\d.]+) us CPU per step", log)
if m:
    line.update(sim_cpu_us_per_step=float(m[1]))
m = re.search(r"(\d+) checkpoints, ([\d.]+) us each \(([\d.]+) us CPU\), ([\d.]+) % of the run's wall "
              r"time, ([\d.]+) % of the sim's CPU", log)
if m:
    line.update(checkpoints=int(m[1]), checkpoint_us=float(m[2]), checkpoint_cpu_us=float(m[3]),
                checkpoint_share_pct=float(m[4]), checkpoint_cpu_share_pct=float(m[5]))
# Each agent process's journal (robot_agent logs it at its end).
import glob
journals = []
for path in glob.glob(d + "/logs/r*.log"):
    m = re.search(r"journal: (\d+) writes, (\d+) bytes, ([\d.]+) us each \(encode ([\d.]+) us, "
                  r"write ([\d.]+) us, ([\d.]+) us CPU\), ([\d.]+) % of the process's wall time, "
                  r"([\d.]+) % of its CPU time", open(path).read())
    if m:
        journals.append([float(x) for x in m.groups()])
if journals:
    robots = len(r["robots"])
    line.update(journal_processes=len(journals),
                journal_us=round(max(j[2] for j in journals), 1),
                journal_share_pct=max(j[6] for j in journals),
                journal_cpu_share_pct=max(j[7] for j in journals),
                journal_bytes_per_robot_step=round(sum(j[1] for j in journals) /
                                                   max(1, robots * r["steps"]), 1))
print(json.dumps(line))
PY
}

for scenario in "${scenarios[@]}"; do
  extra=()
  if [[ "$scenario" == gen:* ]]; then
    IFS=: read -r _ tasks robots seed <<<"$scenario"
    name="gen-${tasks}T-${robots}R-s$seed"
    file="$out/$name.yaml"
    "$bin/tcf" generate --tasks "$tasks" --robots "$robots" --seed "$seed" --out "$file"
    extra=(--agents-per-process 100)
  else
    file="$scenario"
    name="$(basename "$scenario" .yaml)"
  fi
  lines="$out/$name.jsonl"
  : >"$lines"
  for run in $(seq "$pairs"); do
    run_one "$file" "$name" on "${extra[@]}" | tee -a "$lines"
    run_one "$file" "$name" off "${extra[@]}" --no-checkpoint | tee -a "$lines"
  done
  python3 - "$lines" "$name" "$(uptime | sed 's/.*load average: //')" <<'PY'
import json, statistics, sys
rows = [json.loads(l) for l in open(sys.argv[1])]
on = [r["step_rate_hz"] for r in rows if r["checkpoint"]]
off = [r["step_rate_hz"] for r in rows if not r["checkpoint"]]
share = [r["checkpoint_share_pct"] for r in rows if "checkpoint_share_pct" in r]
cpu_share = [r["checkpoint_cpu_share_pct"] for r in rows if "checkpoint_cpu_share_pct" in r]
us = [r["checkpoint_us"] for r in rows if "checkpoint_us" in r]
cpu_on = [r["sim_cpu_us_per_step"] for r in rows if r["checkpoint"]]
cpu_off = [r["sim_cpu_us_per_step"] for r in rows if not r["checkpoint"]]
journal_share = [r["journal_share_pct"] for r in rows if "journal_share_pct" in r]
journal_cpu_share = [r["journal_cpu_share_pct"] for r in rows if "journal_cpu_share_pct" in r]
journal_us = [r["journal_us"] for r in rows if "journal_us" in r]
print(json.dumps({"summary": sys.argv[2], "pairs": len(on),
                  "median_rate_on_hz": statistics.median(on),
                  "median_rate_off_hz": statistics.median(off),
                  "rate_ratio_on_off": round(statistics.median(on) / statistics.median(off), 3),
                  "median_checkpoint_us": statistics.median(us) if us else None,
                  "median_checkpoint_share_pct": statistics.median(share) if share else None,
                  "median_checkpoint_cpu_share_pct": statistics.median(cpu_share) if cpu_share else None,
                  "median_sim_cpu_us_per_step_on": statistics.median(cpu_on),
                  "median_sim_cpu_us_per_step_off": statistics.median(cpu_off),
                  "median_journal_us": statistics.median(journal_us) if journal_us else None,
                  "median_journal_share_pct":
                      statistics.median(journal_share) if journal_share else None,
                  "median_journal_cpu_share_pct":
                      statistics.median(journal_cpu_share) if journal_cpu_share else None,
                  "load_average": sys.argv[3]}))
PY
done
