#!/usr/bin/env bash
# Runs a whole TCF mission on this machine: the sim, one robot_agent per robot of the
# scenario and the coordinator, each its own process on Cyclone DDS (loopback only).
# Shows the coordinator's progress, waits for DIR/report.json and stops every process it
# started (by pid) on exit, error or Ctrl-C. Exit 0 only when every task is done.
#
#   scripts/launch.sh [SCENARIO] [--algorithm A] [--out DIR] [--domain N] [options]
#
# SCENARIO  scenario YAML (default configs/scenarios/16T-3R.yaml), or the thesis's CSV
#           task list together with --robots-csv FILE
# --algorithm A        allocation algorithm (grdta, hcta, genta, grdhcta, grdgenta, ...)
# --out DIR            report.json, trajectory.jsonl, mission.mcap, logs/ (default
#                      out/<scenario name>/)
# --domain N           DDS domain id (default 0)
# --seed S             allocation seed (default 1)
# --ignore LIST        constraints the allocation switches off: prerequisites,suitability,
#                      capacity (the thesis ran 6T-2R and 11T-2R without suitability)
# --iterations N       metaheuristic iterations (coordinator default if omitted)
# --dt S               sim step in seconds (default 0.1)
# --step-timeout-s S   wall-clock seconds a robot has to answer a step (default 5); also
#                      how long a restarted agent process has to come back (a long
#                      mission of many robots per process replays longer: raise it)
# --timeout S          give up (and stop everything) after S seconds (default 900)
# --pois FILE          POIs for the UAV cameras to see and the report to be scored
#                      against (YAML with a pois: list; default: the scenario's)
# --image-noise-gray S Gaussian image noise of the camera frames (gray levels)
# --camera MODE        UAV camera frames: auto (when there are POIs), on, off
# --pose-noise-m S     UAVs localise tags from a pose with this Gaussian error per axis (m)
# --pose-noise-rad S   ... and this error of roll, pitch and yaw (rad); default 0: exact
# --fail ROBOT@STEP    the sim treats that robot as lost at that step and stops its agent;
#                      the coordinator re-plans (repeatable; deterministic fault injection)
# --rate-hz R          at most R sim steps per second (default: as fast as possible)
# --max-steps N        the sim stops after N steps (benchmarks; the mission then ends
#                      incomplete, exit 1)
# --compact-trajectory DIR/trajectory.tcft instead of trajectory.jsonl: the same lines
#                      (`tcf trajectory cat`) in about 7 % of the size at 100-1000 robots
# --no-respawn         do not restart a process that dies of a signal (default: the sim,
#                      the coordinator and each agent process up to 3 times each; the new
#                      one resumes from DDS and its own checkpoint or journal, an agent's
#                      robots where they stood; the report's `restarts` counts them). Then
#                      a dead agent's robots are lost
# --no-checkpoint      neither the sim nor the agents write a checkpoint or journal (to
#                      measure their cost); then only the coordinator is restarted
# --coordinator-first  start the coordinator before the agents (default: after)
# --agents-per-process K  run the robots' agents K to a process (robot_agent --ids), for
#                      fleets of hundreds; same trajectories as one process per robot
#                      (default 1); such a process gets its robots' truth of a step as
#                      one sample and answers with one (batched lockstep)
# --per-robot-lockstep with --agents-per-process: each robot keeps its own r<i>/truth and
#                      r<i>/cmd_vel (one sample per robot and step each way; benchmarks)
# --bin DIR            folder with the sim, robot_agent, coordinator executables
#                      (default $TCF_BIN_DIR, else build/bin; built with scripts/build.sh
#                      when missing)
# --hosts              every process on an emulated host: its own network namespace on a
#                      bridge, the configs/dds/lan.xml profile (scripts/lib/netns.sh; root)
# --loss PERCENT       with --hosts: each host loses PERCENT % of the UDP datagrams it gets
# --netem "ARGS"       with --hosts: tc netem ARGS on each host ("delay 20ms 5ms"), where
#                      the kernel has netem
# --dds-loss PERCENT   Cyclone itself drops PERCENT % of what it sends (also on loopback)
# --secure DIR         DDS Security with the identities of scripts/make-certs.sh DIR
# --no-record          no DIR/mission.mcap (default: a dashboard records the mission as MCAP
#                      for Foxglove / Lichtblick; it only reads, the lockstep never waits on
#                      it; not with --hosts or --secure)
# --record-compression C  MCAP chunks: zstd (default) or none
# --record-camera-hz HZ  UAV camera frames kept per second of sim time (default 2; 0: none)
# --foxglove ADDR      the recording dashboard also serves the mission live to Foxglove /
#                      Lichtblick (Foxglove WebSocket, ADDR = 127.0.0.1:PORT; also with
#                      --no-record)
set -euo pipefail

repo="$(cd "$(dirname "$0")/.." && pwd)"
scenario="$repo/configs/scenarios/16T-3R.yaml"
robots_csv=""
algorithm=""
out=""
domain=0
seed=1
iterations=""
ignore=""
dt=0.1
step_timeout=5
overall_timeout=900
coordinator_first=0
pois=""
image_noise=""
camera=""
pose_noise_m=""
pose_noise_rad=""
failures=()
sim_extra=()
respawn=1
checkpoint=1
max_restarts=3
agents_per_process=1
per_robot_lockstep=0
bin="${TCF_BIN_DIR:-$repo/build/bin}"
record=1
record_compression=zstd
record_camera_hz=2
foxglove=""

usage() { awk 'NR > 1 && /^#/ { sub(/^# ?/, ""); print; next } NR > 1 { exit }' "$0"; }
die() { echo "launch: $*" >&2; exit 2; }
source "$repo/scripts/lib/launch_hosts.sh"

while [ $# -gt 0 ]; do
  case "$1" in
    -h|--help) usage; exit 0 ;;
    --algorithm) algorithm="${2:?--algorithm needs a value}"; shift 2 ;;
    --out) out="${2:?--out needs a value}"; shift 2 ;;
    --domain) domain="${2:?--domain needs a value}"; shift 2 ;;
    --seed) seed="${2:?--seed needs a value}"; shift 2 ;;
    --iterations) iterations="${2:?--iterations needs a value}"; shift 2 ;;
    --ignore) ignore="${2:?--ignore needs a value}"; shift 2 ;;
    --dt) dt="${2:?--dt needs a value}"; shift 2 ;;
    --step-timeout-s) step_timeout="${2:?--step-timeout-s needs a value}"; shift 2 ;;
    --timeout) overall_timeout="${2:?--timeout needs a value}"; shift 2 ;;
    --robots-csv) robots_csv="${2:?--robots-csv needs a value}"; shift 2 ;;
    --pois) pois="${2:?--pois needs a value}"; shift 2 ;;
    --image-noise-gray) image_noise="${2:?--image-noise-gray needs a value}"; shift 2 ;;
    --camera) camera="${2:?--camera needs a value}"; shift 2 ;;
    --pose-noise-m) pose_noise_m="${2:?--pose-noise-m needs a value}"; shift 2 ;;
    --pose-noise-rad) pose_noise_rad="${2:?--pose-noise-rad needs a value}"; shift 2 ;;
    --fail) failures+=(--fail "${2:?--fail needs ROBOT@STEP}"); shift 2 ;;
    --no-respawn) respawn=0; shift ;;
    --no-checkpoint) checkpoint=0; shift ;;
    --rate-hz) sim_extra+=(--rate-hz "${2:?--rate-hz needs a value}"); shift 2 ;;
    --max-steps) sim_extra+=(--max-steps "${2:?--max-steps needs a value}"); shift 2 ;;
    --compact-trajectory) sim_extra+=(--trajectory-format compact); shift ;;
    --coordinator-first) coordinator_first=1; shift ;;
    --agents-per-process) agents_per_process="${2:?--agents-per-process needs a value}"; shift 2 ;;
    --per-robot-lockstep) per_robot_lockstep=1; shift ;;
    --bin) bin="${2:?--bin needs a value}"; shift 2 ;;
    --no-record) record=0; shift ;;
    --record-compression) record_compression="${2:?--record-compression needs a value}"; shift 2 ;;
    --record-camera-hz) record_camera_hz="${2:?--record-camera-hz needs a value}"; shift 2 ;;
    --foxglove) foxglove="${2:?--foxglove needs 127.0.0.1:PORT}"; shift 2 ;;
    --hosts|--loss|--netem|--dds-loss|--secure) hosts_parse_option "$@"; shift "$HOSTS_SHIFT" ;;
    -*) die "unknown option $1 (see --help)" ;;
    *) scenario="$1"; shift ;;
  esac
done

[ -f "$scenario" ] || die "$scenario: scenario file not found"
[[ "$domain" =~ ^[0-9]+$ ]] && [ "$domain" -le 230 ] || die "--domain: $domain is not in 0..230"
[[ "$overall_timeout" =~ ^[0-9]+$ ]] || die "--timeout: $overall_timeout is not a whole number"
[[ "$agents_per_process" =~ ^[0-9]+$ ]] && [ "$agents_per_process" -ge 1 ] ||
  die "--agents-per-process: $agents_per_process is not a whole number >= 1"
if [ "$agents_per_process" -gt 1 ] && { [ "$hosts" -eq 1 ] || [ -n "$hosts_secure" ] || [ -n "$hosts_dds_loss" ]; }; then
  die "--agents-per-process: runs many robots in one process, so it cannot be combined with --hosts, --secure or --dds-loss (each robot is its own host or identity there)"
fi

# Every DDS process of ours runs with the loopback configuration unless told otherwise.
export CYCLONEDDS_URI="${CYCLONEDDS_URI:-file://$repo/configs/dds/loopback.xml}"

if [ ! -x "$bin/sim" ] || [ ! -x "$bin/robot_agent" ] || [ ! -x "$bin/coordinator" ]; then
  echo "launch: executables missing in $bin: installing packages (scripts/setup.sh), then building"
  echo "launch: the mission's processes and tcf only (tests and benchmarks: scripts/test.sh)"
  bash "$repo/scripts/setup.sh" --main
  bash "$repo/scripts/build.sh" sim robot_agent coordinator dashboard tcf
  bin="$repo/build/bin"
fi

scenario_args=(--scenario "$scenario")
[ -n "$robots_csv" ] && scenario_args+=(--robots-csv "$robots_csv")
robots="$("$bin/coordinator" "${scenario_args[@]}" --print-robots)" || exit 2
name="$(basename "$scenario")"
name="${name%.*}"
[ -n "$out" ] || out="$repo/out/$name"
mkdir -p "$out/logs"
rm -f "$out/report.json" "$out/trajectory.jsonl" "$out/trajectory.tcft" "$out/mission.mcap" "$out/pids" "$out/dds/agents.xml" \
  "$out/logs/restarts.json" "$out"/sim_checkpoint.? "$out"/sim_cameras.?
rm -rf "$out/journals"
# The agents' journals only have to outlive a killed agent process, not the machine: in
# memory (a tmpfs) where there is one, so that an agent's write() per step never waits on
# the disk's writeback throttling (docs/benchmarks/restart.md); else in the out folder.
journals="$out/journals"
if [ "$checkpoint" -eq 1 ]; then
  if [ -d /dev/shm ] && [ -w /dev/shm ]; then
    journals="$(mktemp -d /dev/shm/tcf-journals.XXXXXX)"
  else
    mkdir -p "$journals"
  fi
fi

pids=()
wait_for_exit() {  # tenths of a second at most: returns once none of pids is alive
  local _ pid alive
  for _ in $(seq "$1"); do
    alive=0
    for pid in "${pids[@]}"; do kill -0 "$pid" 2>/dev/null && alive=1; done
    [ "$alive" -eq 0 ] && return 0
    sleep 0.1
  done
}
cleanup() {
  local status=$?
  trap - EXIT INT TERM
  for pid in "${pids[@]}"; do kill -TERM "$pid" 2>/dev/null || true; done
  wait_for_exit 20
  for pid in "${pids[@]}"; do kill -KILL "$pid" 2>/dev/null || true; done
  wait 2>/dev/null || true
  hosts_cleanup
  [ -z "${journals:-}" ] || rm -rf "$journals"
  exit "$status"
}
trap cleanup EXIT
trap 'echo "launch: interrupted, stopping every process" >&2; exit 130' INT TERM

dds_args=(--domain "$domain")
# Each process gets SIGTERM from the kernel when this script dies, even by SIGKILL (a test
# timeout), so no fleet process outlives its launcher.
pdeathsig=()
command -v setpriv >/dev/null && pdeathsig=(setpriv --pdeathsig TERM)
labels=()
declare -A command_of  # label -> its command line, quoted (to start it again)
start_process() {  # [--append] name, command... (--append: add to the log, do not replace it)
  local append=0
  [ "$1" = --append ] && append=1 && shift
  local label="$1"
  shift
  process_prefix "$label"  # the process's emulated host and DDS configuration, if any
  [ "$append" -eq 1 ] || : >"$out/logs/$label.log"
  "${pdeathsig[@]}" "${PROCESS_PREFIX[@]}" "$@" >>"$out/logs/$label.log" 2>&1 &
  pids+=("$!")
  labels+=("$label")
  [ "$append" -eq 1 ] || command_of[$label]="$(printf '%q ' "$@")"
  echo "$label $!" >>"$out/pids"
}

# Agents talk only to the sim, the coordinator, the dashboard and tools, never to each other,
# yet with the shared loopback profile every participant discovers every other one: O(N^2)
# discovery traffic that keeps 100 agent processes from starting on 2 cores. So the agents
# get the same profile with, as discovery peers, only participant indices 0-4 (the sim,
# started first, has index 0). The coordinator, the dashboard and tools keep every index up
# to 120 as peers: they find each agent, and the agent answers them (configs/dds/README.md).
agent_config() {  # -> AGENT_ENV (after hosts_setup: emulated hosts have profiles of their own)
  AGENT_ENV=()
  [ -z "$hosts_config_dir" ] && [ "$CYCLONEDDS_URI" = "file://$repo/configs/dds/loopback.xml" ] ||
    return 0
  if [ ! -f "$out/dds/agents.xml" ]; then
    mkdir -p "$out/dds"
    bash "$repo/scripts/lib/agent_dds_config.sh" "$repo/configs/dds/loopback.xml" "$domain" \
      >"$out/dds/agents.xml" || exit 2
  fi
  AGENT_ENV=(env "CYCLONEDDS_URI=file://$out/dds/agents.xml")
}

declare -A robots_of  # agent process label -> its robot ids, comma-separated
# The agent process labelled $1 journals its steps there (to be restarted with --resume).
journal_of() {
  [ "$checkpoint" -eq 1 ] && printf '%s\n' --journal "$journals/$1.journal"
  return 0
}
start_agents() {
  if [ "$agents_per_process" -eq 1 ]; then
    for id in $robots; do
      agent_config
      mapfile -t journal < <(journal_of "r$id")
      start_process "r$id" "${AGENT_ENV[@]}" "$bin/robot_agent" --id "$id" "${scenario_args[@]}" \
        "${dds_args[@]}" "${agent_args[@]}" "${journal[@]}"
      robots_of[r$id]="$id"
    done
    return
  fi
  # K robots (ascending ids) to a process, labelled r<first>-<last>.
  local group=() id
  for id in $(printf '%s\n' $robots | sort -n) ""; do
    [ -n "$id" ] && group+=("$id")
    if [ "${#group[@]}" -eq "$agents_per_process" ] || { [ -z "$id" ] && [ "${#group[@]}" -gt 0 ]; }; then
      local ids
      ids="$(IFS=,; echo "${group[*]}")"
      agent_config
      mapfile -t journal < <(journal_of "r${group[0]}-${group[-1]}")
      start_process "r${group[0]}-${group[-1]}" "${AGENT_ENV[@]}" "$bin/robot_agent" --ids "$ids" \
        "${scenario_args[@]}" "${dds_args[@]}" "${agent_args[@]}" "${journal[@]}"
      robots_of[r${group[0]}-${group[-1]}]="$ids"
      group=()
    fi
  done
}

coordinator_args=("${scenario_args[@]}" "${dds_args[@]}" --out "$out" --seed "$seed")
[ -n "$algorithm" ] && coordinator_args+=(--algorithm "$algorithm")
[ -n "$iterations" ] && coordinator_args+=(--iterations "$iterations")
[ -n "$ignore" ] && coordinator_args+=(--ignore "$ignore")
# A dead agent is restarted: its robot's silence is not a loss until the sim's step timeout
# (by then the sim has it lost, or its agent is back).
[ "$respawn" -eq 1 ] && [ "$checkpoint" -eq 1 ] && coordinator_args+=(--liveliness-grace-s "$step_timeout")
sim_args=("${scenario_args[@]}" "${dds_args[@]}" --out "$out" --dt "$dt" --step-timeout-s "$step_timeout"
  "${failures[@]}" "${sim_extra[@]}")
[ "$checkpoint" -eq 1 ] || sim_args+=(--no-checkpoint)
if [ -n "$pois" ]; then
  [ -f "$pois" ] || die "--pois: $pois: file not found"
  coordinator_args+=(--pois "$pois")
  sim_args+=(--pois "$pois")
fi
[ -n "$image_noise" ] && sim_args+=(--image-noise-gray "$image_noise")
[ -n "$camera" ] && sim_args+=(--camera "$camera")
agent_args=()
[ "$per_robot_lockstep" -eq 1 ] && agent_args+=(--per-robot-lockstep)
[ -n "$pose_noise_m" ] && agent_args+=(--pose-noise-m "$pose_noise_m")
[ -n "$pose_noise_rad" ] && agent_args+=(--pose-noise-rad "$pose_noise_rad")

echo "launch: $name, robots [$robots], domain $domain, output $out"
hosts_setup "$out" $robots
# The recording dashboard first, so that it has joined before the sim's first snapshot.
dashboard_pid=""
if [ -n "$foxglove" ] && { [ "$hosts" -eq 1 ] || [ -n "$hosts_secure" ] || [ -n "$hosts_dds_loss" ]; }; then
  die "--foxglove: not with --hosts, --secure or --dds-loss (no dashboard runs there)"
fi
if [ "$record" -eq 1 ] && { [ "$hosts" -eq 1 ] || [ -n "$hosts_secure" ] || [ -n "$hosts_dds_loss" ]; }; then
  echo "launch: not recording: --hosts, --secure and --dds-loss have no host, identity or DDS configuration for a dashboard"
  record=0
elif [ "$record" -eq 1 ] && [ ! -x "$bin/dashboard" ]; then
  echo "launch: not recording: no $bin/dashboard (scripts/build.sh dashboard, or --no-record)"
  record=0
fi
if [ "$record" -eq 1 ] || [ -n "$foxglove" ]; then
  rm -f "$out/logs/dashboard.ready"
  dashboard_args=(--quiet --exit-when-done --linger-s 1 --ready-file "$out/logs/dashboard.ready"
    --record-camera-hz "$record_camera_hz" "${dds_args[@]}")
  [ "$record" -eq 1 ] && dashboard_args+=(--record "$out/mission.mcap"
    --record-compression "$record_compression")
  [ -n "$foxglove" ] && dashboard_args+=(--foxglove "$foxglove")
  [ -z "$robots_csv" ] && dashboard_args+=(--scenario "$scenario")
  # The sim's first step waits (at most 30 s) until the dashboard has matched the writers of
  # every agent process and the coordinator, so a recording loses none of their first
  # samples (a volatile robot state, a task status filed late): identical missions give
  # identical files. It only delays the start; no step changes.
  rm -f "$out/logs/dashboard.fleet_ready"
  robot_count="$(wc -w <<<"$robots")"
  agent_processes=$(((robot_count + agents_per_process - 1) / agents_per_process))
  dashboard_args+=(--fleet-ready-file "$out/logs/dashboard.fleet_ready"
    --fleet-agents "$agent_processes" --fleet-robots "$robot_count")
  sim_args+=(--start-gate "$out/logs/dashboard.fleet_ready")
  # The agents' profile (peers: indices 0-4): started first, the dashboard has index 0, where
  # every agent announces itself, and the sim and coordinator reach every index; its own
  # announcements to 121 ports a second were a tenth of its CPU.
  agent_config
  start_process dashboard "${AGENT_ENV[@]}" "$bin/dashboard" "${dashboard_args[@]}"
  dashboard_pid="${pids[-1]}"
fi
start_process sim "$bin/sim" "${sim_args[@]}"
# sim/truth keeps only its newest snapshot for late readers: the fleet (whose plan lets the
# sim step) starts once the recording dashboard has matched the sim, bounded by 30 s.
if [ -n "$dashboard_pid" ]; then
  sim_pid="${pids[-1]}"
  for _ in $(seq 300); do
    [ -f "$out/logs/dashboard.ready" ] && break
    kill -0 "$dashboard_pid" 2>/dev/null && kill -0 "$sim_pid" 2>/dev/null || break
    sleep 0.1
  done
  [ -f "$out/logs/dashboard.ready" ] ||
    echo "launch: the recording dashboard has not matched the sim; it may miss the first steps" >&2
fi
[ "$coordinator_first" -eq 0 ] && start_agents
# Shows the coordinator's progress (and errors) while it runs, from line $1 of its log.
follow_coordinator() {
  coordinator_pid="${pids[-1]}"
  tail -n "$1" -s 0.2 -f --pid="$coordinator_pid" "$out/logs/coordinator.log" &
  tail_pid=$!
  pids+=("$tail_pid")
  labels+=(tail)
}
start_process coordinator "$bin/coordinator" "${coordinator_args[@]}"
follow_coordinator +1
[ "$coordinator_first" -eq 1 ] && start_agents

# Wait for the coordinator (it ends when the sim sends its last snapshot), bounded, and
# watch every other process meanwhile (scripts/lib/launch_watch.sh): one that dies of a
# signal is started again with --resume; one that exits 2 was given bad input and ends the
# mission with exit 2.
source "$repo/scripts/lib/launch_watch.sh"
deadline=$((SECONDS + overall_timeout))
while :; do
  while kill -0 "$coordinator_pid" 2>/dev/null; do
    watch_processes
    if [ "$SECONDS" -ge "$deadline" ]; then
      echo "launch: no report after $overall_timeout s, stopping" >&2
      exit 1
    fi
    sleep 0.2
  done
  coordinator_status=0
  wait "$coordinator_pid" || coordinator_status=$?
  wait "$tail_pid" 2>/dev/null || true
  if [ "$coordinator_status" -le 2 ] || ! may_restart coordinator; then
    break
  fi
  restart_count[coordinator]=$((${restart_count[coordinator]:-0} + 1))
  write_restarts
  echo "launch: the coordinator died (exit $coordinator_status); restart ${restart_count[coordinator]} of $max_restarts" >&2
  start_process --append coordinator "$bin/coordinator" "${coordinator_args[@]}" --resume
  follow_coordinator 0
done
# The sim and the agents stop by themselves after the last snapshot; give them a moment.
wait_for_exit 30
# The agents' journals serve only a restart during the mission, and grow with it (some
# 11 bytes per robot and step in an agent host of 100: 110 MB for 1000 robots over 10 000
# steps): gone now.
rm -rf "$journals"

# The recording dashboard exits by itself a second after the mission's end, once its file
# is flushed; stop it (by pid, SIGTERM also flushes) if it has not after 30 s.
if [ -n "$dashboard_pid" ]; then
  for _ in $(seq 300); do kill -0 "$dashboard_pid" 2>/dev/null || break; sleep 0.1; done
  kill -TERM "$dashboard_pid" 2>/dev/null || true
  wait "$dashboard_pid" 2>/dev/null || echo "launch: the recording dashboard failed (logs/dashboard.log)" >&2
  [ -f "$out/mission.mcap" ] && echo "launch: recording $out/mission.mcap"
fi

report="$out/report.json"
if [ ! -f "$report" ]; then
  echo "launch: the coordinator ended (exit $coordinator_status) without $report" >&2
  [ "$coordinator_status" -eq 2 ] && exit 2
  exit 1
fi
read -r steps wall completed < <(python3 -c 'import json, sys
r = json.load(open(sys.argv[1]))
print(r["steps"], r["wall_time_s"], "yes" if r["completed"] is True else "no")' "$report") ||
  true  # unreadable: reported as not completed below
rate="$(awk -v s="$steps" -v w="$wall" 'BEGIN { if (w > 0) printf "%.0f", s / w; else print 0 }')"
echo "launch: step rate $rate steps/s ($steps steps in $wall s); report $report"
if [ "$completed" = yes ]; then
  echo "launch: mission completed"
  exit 0
fi
echo "launch: mission NOT completed (see $report)" >&2
exit 1
