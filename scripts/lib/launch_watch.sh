# Sourced by scripts/launch.sh: watches the mission's processes while the coordinator runs.
# The sim, the coordinator or an agent process dying of a signal (killed, crashed) is started
# again with --resume, at most max_restarts times each, unless --no-respawn, the report is
# written (the mission is over) or, for the sim and the agents, --no-checkpoint (nothing to
# resume from: then a dead agent's robots are lost, as before). Every restart is counted in DIR/logs/restarts.json, written whole (temporary file
# and rename), which the coordinator puts into the report as `restarts`.
# Uses launch.sh's pids, labels, command_of, robots_of, respawn, checkpoint, max_restarts, out.

declare -A restart_count  # label -> restarts so far
declare -A exit_seen      # pid -> its exit status, once reaped

# Whether the process labelled $1 may be started again now.
may_restart() {
  [ "$respawn" -eq 1 ] || return 1
  [ "${restart_count[$1]:-0}" -lt "$max_restarts" ] || return 1
  [ ! -f "$out/report.json" ] || return 1
  [ "$1" = coordinator ] || [ "$checkpoint" -eq 1 ]
}

# DIR/logs/restarts.json: {"sim": n, "coordinator": n, "agents": {"<robot id>": n, ...}};
# an agent process of several robots counts for each of them.
write_restarts() {
  local label id agents="" sep=""
  for label in "${!restart_count[@]}"; do
    [ -n "${robots_of[$label]:-}" ] || continue
    for id in ${robots_of[$label]//,/ }; do
      agents+="$sep\"$id\": ${restart_count[$label]}"
      sep=", "
    done
  done
  printf '{"sim": %d, "coordinator": %d, "agents": {%s}}\n' "${restart_count[sim]:-0}" \
    "${restart_count[coordinator]:-0}" "$agents" >"$out/logs/restarts.json.tmp"
  mv "$out/logs/restarts.json.tmp" "$out/logs/restarts.json"
}

# Starts process $1 (an index of pids) again with --resume, in its place.
restart_process() {
  local i="$1" status="$2" label="${labels[$1]}"
  restart_count[$label]=$((${restart_count[$label]:-0} + 1))
  write_restarts
  echo "launch: $label died (exit $status); restart ${restart_count[$label]} of $max_restarts" >&2
  eval "start_process --append $(printf '%q' "$label") ${command_of[$label]} --resume"
  pids[$i]="${pids[-1]}"
  unset 'pids[-1]' 'labels[-1]'
}

# One look at every process but the coordinator (the caller waits for it) and the tails.
watch_processes() {
  local i label pid status
  for i in "${!pids[@]}"; do
    label="${labels[$i]}"
    pid="${pids[$i]}"
    [ "$label" = tail ] || [ "$label" = coordinator ] && continue
    [ -n "${exit_seen[$pid]:-}" ] && continue
    kill -0 "$pid" 2>/dev/null && continue
    status=0
    wait "$pid" 2>/dev/null || status=$?
    exit_seen[$pid]=$status
    if [ "$status" -eq 2 ]; then
      echo "launch: $label rejected its input (exit 2):" >&2
      tail -n 5 "$out/logs/$label.log" >&2
      exit 2
    fi
    if [ "$status" -gt 128 ] && [ "$label" != dashboard ] && may_restart "$label"; then
      restart_process "$i" "$status"
    fi
  done
}
