#!/usr/bin/env bash
# Chaos runs: whole missions whose processes are SIGKILLed at random moments, with request
# bursts and robot losses (--fail) drawn from a seed. Prints one JSON line per run and a
# summary line; writes them to DIR/runs.jsonl and DIR/summary.json.
#
#   scripts/chaos.sh RUNS [SEED] [options]
#
# RUNS               number of runs, 1..1000
# SEED               seed of every draw (default 1): same seed, same runs
# --out DIR          one folder per run, the reference runs, runs.jsonl (default out/chaos-SEED)
# --domain N         DDS domain id of the missions, one at a time (default 30)
# --targets LIST     processes a kill may hit: sim,coordinator,agent (default all three)
# --scenarios LIST   missions taken in turn: 16T-3R,16T-3R-2UGV,gen30 (default all three;
#                    gen30: tcf generate --tasks 90 --robots 30, agents 10 to a process)
# --kills N          kills per run, 1..N drawn (default 2)
# --bin DIR          folder of the executables (default build/bin)
# --timeout S        give up on a mission after S seconds (default 600)
#
# A run is the mission of its scenario with its draws: maybe one --fail loss (1 in 3),
# maybe a burst of 10 concurrent `tcf request add` and 3 cancels of them (1 in 3), and
# 1..N SIGKILLs, each of a drawn process at a drawn step (the step is read off the sim's
# trajectory.jsonl). Its line: the draws, completed, tasks (total, done, cancelled,
# unallocatable, lost = the rest), the report's restarts, the requests answered, and
# trajectory_equal: its trajectory.jsonl byte-compared with the run of the same scenario
# and loss without kills and requests (null with a burst: when the requests reach the
# coordinator depends on wall-clock time); trajectory_must_equal for every run without a
# burst (a killed sim, coordinator or agent resumes exactly where it was). A run whose
# reference (the run without kills) fails is not killed: its line says reference_failed,
# not completed, the reference's tasks not done as lost; the next runs go on. Exit 0
# when every run completed with no task lost, every burst was answered as asked and every
# trajectory that must equal does; 1 otherwise, 2 on bad arguments.
set -euo pipefail
repo="$(cd "$(dirname "$0")/.." && pwd)"
source "$repo/scripts/lib/chaos_lib.sh"

die() { echo "chaos: $*" >&2; exit 2; }
[ "${1:-}" = -h ] || [ "${1:-}" = --help ] && { sed -n '2,30s/^# \{0,1\}//p' "$0"; exit 0; }
[ $# -ge 1 ] || die "RUNS is missing (see --help)"
runs="$1"; shift
[[ "$runs" =~ ^[0-9]+$ ]] && [ "$runs" -ge 1 ] && [ "$runs" -le 1000 ] ||
  die "RUNS: '$runs' is not a whole number in 1..1000"
seed=1
if [ $# -ge 1 ] && [[ "$1" != --* ]]; then
  seed="$1"; shift
  [[ "$seed" =~ ^[0-9]+$ ]] || die "SEED: '$seed' is not a whole number"
fi
out="" domain=30 targets="sim,coordinator,agent" scenarios="16T-3R,16T-3R-2UGV,gen30"
max_kills=2 bin="$repo/build/bin" timeout=600
while [ $# -gt 0 ]; do
  [ $# -ge 2 ] || die "$1 needs a value (see --help)"
  case "$1" in
    --out) out="$2" ;;
    --domain) domain="$2" ;;
    --targets) targets="$2" ;;
    --scenarios) scenarios="$2" ;;
    --kills) max_kills="$2" ;;
    --bin) bin="$2" ;;
    --timeout) timeout="$2" ;;
    *) die "unknown option $1 (see --help)" ;;
  esac
  shift 2
done
[[ "$domain" =~ ^[0-9]+$ ]] && [ "$domain" -le 230 ] || die "--domain: '$domain' is not in 0..230"
[[ "$max_kills" =~ ^[0-9]+$ ]] && [ "$max_kills" -ge 1 ] && [ "$max_kills" -le 10 ] ||
  die "--kills: '$max_kills' is not in 1..10"
[[ "$timeout" =~ ^[0-9]+$ ]] && [ "$timeout" -ge 10 ] || die "--timeout: '$timeout' is not >= 10"
IFS=, read -r -a target_list <<<"$targets"
for t in "${target_list[@]}"; do
  case "$t" in sim | coordinator | agent) ;; *) die "--targets: unknown process '$t'" ;; esac
done
IFS=, read -r -a scenario_list <<<"$scenarios"
for s in "${scenario_list[@]}"; do
  case "$s" in 16T-3R | 16T-3R-2UGV | gen30) ;; *) die "--scenarios: unknown mission '$s'" ;; esac
done
for exe in sim coordinator robot_agent tcf; do
  [ -x "$bin/$exe" ] || die "--bin: $bin/$exe is missing (scripts/build.sh)"
done
out="${out:-$repo/out/chaos-$seed}"
mkdir -p "$out"
export CYCLONEDDS_URI="${CYCLONEDDS_URI:-file://$repo/configs/dds/loopback.xml}"
: >"$out/runs.jsonl"
chaos_seed "$seed"

for ((run = 0; run < runs; run++)); do
  name="${scenario_list[$((run % ${#scenario_list[@]}))]}"
  scenario_file="$(chaos_scenario_file "$name" "$out")"
  extra=()
  [ "$name" = gen30 ] && extra=(--agents-per-process 10)
  fail=""
  chaos_draw 3
  if [ "$DRAW" -eq 0 ]; then
    read -r -a ids <<<"$(chaos_robot_ids "$scenario_file")"
    chaos_draw ${#ids[@]}
    fail="${ids[$DRAW]}"
    chaos_draw 500
    fail+="@$((100 + DRAW))"
  fi
  reference_ok=1
  reference="$(chaos_reference "$name" "$scenario_file" "$fail" "$out" "${extra[@]}")" ||
    reference_ok=0
  ref_steps="$(chaos_step "$reference")"
  [ "$ref_steps" -ge 100 ] || ref_steps=100
  burst_step=-1
  chaos_draw 3
  if [ "$DRAW" -eq 0 ]; then
    chaos_draw $((ref_steps / 2))
    burst_step=$((20 + DRAW))
  fi
  kills=()  # step:target:pick, in the order drawn
  chaos_draw "$max_kills"
  kill_count=$((DRAW + 1))
  for ((k = 0; k < kill_count; k++)); do
    chaos_draw $((ref_steps * 8 / 10))
    step=$((20 + DRAW))
    chaos_draw ${#target_list[@]}
    target="${target_list[$DRAW]}"
    chaos_draw 1000
    kills+=("$step:$target:$DRAW")
  done
  # The draws above happen either way, so a failed reference does not shift later runs.
  if [ "$reference_ok" -eq 0 ]; then
    python3 "$repo/scripts/lib/chaos_report.py" reference-failed --dir "$reference" \
      --run "$run" --scenario "$name" --fail "$fail" | tee -a "$out/runs.jsonl"
    continue
  fi
  line="$(chaos_run "$run" "$name" "$scenario_file" "$fail" "$burst_step" "$reference" \
    "${kills[*]}" "${extra[@]}")"
  echo "$line" | tee -a "$out/runs.jsonl"
done
chaos_summary "$out/runs.jsonl" | tee "$out/summary.json"
python3 -c 'import json, sys
s = json.load(open(sys.argv[1]))
sys.exit(0 if s["completed"] == s["runs"] and s["tasks_lost"] == 0 and
         s["requests_as_asked"] == s["bursts"] and
         s["trajectory_equal"] == s["trajectory_compared"] else 1)' "$out/summary.json"
