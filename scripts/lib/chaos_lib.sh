# Functions of scripts/chaos.sh: the seeded draws, the missions and their reference runs,
# one chaos run and the summary. Sourced; expects $repo, $bin, $domain, $timeout.

# The draws: Park and Miller's minimal standard generator (48271), state in CHAOS_STATE.
# chaos_draw N sets DRAW to a number in 0..N-1 (0 when N < 1) from the state's high bits
# (its low bits are poor); no subshell, so the state advances in the caller.
chaos_seed() {
  CHAOS_STATE=$(($1 * 2654435761 % 2147483646 + 1))  # spreads small seeds over the range
  local i
  for i in 1 2 3 4 5 6 7 8; do chaos_draw 1; done
}
chaos_draw() {
  CHAOS_STATE=$((CHAOS_STATE * 48271 % 2147483647))
  if [ "$1" -lt 1 ]; then DRAW=0; else DRAW=$((CHAOS_STATE * $1 / 2147483647)); fi
}

# The scenario file of a mission name (gen30 is generated once into DIR).
chaos_scenario_file() {  # name dir
  case "$1" in
    gen30)
      [ -f "$2/gen30.yaml" ] ||
        "$bin/tcf" generate --tasks 90 --robots 30 --seed 5 --name gen30 --out "$2/gen30.yaml"
      echo "$2/gen30.yaml" ;;
    *) echo "$repo/configs/scenarios/$1.yaml" ;;
  esac
}

chaos_robot_ids() {  # scenario file: the robot ids, space-separated (robots: lines)
  grep -o '{id: [0-9]*, type: [a-z]*, start' "$1" | grep -o '[0-9]\+' | tr '\n' ' '
}

# The run of a scenario and loss without kills and requests, once per pair: its folder.
chaos_reference() {  # name scenario-file fail dir [launch options...]
  local name="$1" file="$2" fail="$3" dir="$4/ref/$1-${3:-none}"
  shift 4
  mkdir -p "$(dirname "$dir")"
  echo "$dir"
  # Run once per mission and loss; "$dir.rc" keeps how it ended for the runs that reuse it.
  if [ ! -f "$dir.rc" ]; then
    local args=("$file" --out "$dir" --domain "$domain" --bin "$bin" --no-record --timeout "$timeout" "$@")
    [ -n "$fail" ] && args+=(--fail "$fail")
    local rc=0
    bash "$repo/scripts/launch.sh" "${args[@]}" >"$dir.log" 2>&1 || rc=$?
    echo "$rc" >"$dir.rc"
  fi
  [ "$(cat "$dir.rc")" = 0 ] && return 0
  # A mission that fails without any kill is a defect of its own: the run counts as not
  # completed (its tasks not done as lost) and the benchmark goes on.
  echo "chaos: the reference run of $name (loss ${fail:-none}) failed: $dir.log" >&2
  return 1
}

chaos_step() {  # run folder: the last step the sim has logged (0 before the first)
  [ -f "$1/trajectory.jsonl" ] && wc -l <"$1/trajectory.jsonl" || echo 0
}

# SIGKILL of a mission process by its pid (the newest of its label in DIR/pids); prints
# the JSON of the kill.
chaos_kill() {  # dir step target pick
  local dir="$1" step="$2" target="$3" pick="$4" label pid labels
  case "$target" in
    agent)
      read -r -a labels <<<"$(awk '$1 ~ /^r[0-9]/ { print $1 }' "$dir/pids" | sort -u | tr '\n' ' ')"
      label="${labels[$((pick % ${#labels[@]}))]}" ;;
    *) label="$target" ;;
  esac
  pid="$(awk -v l="$label" '$1 == l { p = $2 } END { print p }' "$dir/pids")"
  local hit=false
  [ -n "$pid" ] && kill -KILL "$pid" 2>/dev/null && hit=true
  printf '{"process":"%s","pid":%s,"step":%s,"at_step":%s,"hit":%s}' \
    "$label" "${pid:-0}" "$step" "$(chaos_step "$dir")" "$hit"
}

# A burst: 10 concurrent adds of B tasks near the robots' starts and 3 cancels of them.
chaos_burst() {  # dir run scenario-file
  local dir="$1" run="$2" k id x y
  mkdir -p "$dir/requests"
  read -r x y <<<"$(grep -o 'start: \[[-0-9.e]*, [-0-9.e]*' "$3" | head -1 | tr -d 'start:[,')"
  for ((k = 0; k < 13; k++)); do
    id=$((7000 + run * 20 + k % 10))
    local request=(cancel --task "$id")
    [ "$k" -lt 10 ] && request=(add --task
      "{id: $id, type: B, location: [$(awk -v a="$x" -v k="$k" 'BEGIN { print a + 2 * k }'), $y], width_m: 2}")
    # Each client's answer in k.json, its exit code (0 accepted, 2 rejected, 1 none) in k.rc.
    (
      status=0
      "$bin/tcf" request "${request[@]}" --domain "$domain" --json --timeout-s 60 \
        >"$dir/requests/$k.json" 2>&1 || status=$?
      echo "$status" >"$dir/requests/$k.rc"
    ) &
    echo $! >>"$dir/requests/pids"
  done
}

# One run: the launcher in the background, each kill and the burst when the sim's step
# reaches theirs, then its JSON line (scripts/lib/chaos_report.py).
chaos_run() {  # run name scenario-file fail burst-step reference "step:target:pick ..." [launch options...]
  local run="$1" name="$2" file="$3" fail="$4" burst_step="$5" reference="$6" kills_str="$7"
  shift 7
  local dir="$out/run-$run"
  rm -rf "$dir" "$dir.launch.log"
  mkdir -p "$dir"
  local args=("$file" --out "$dir" --domain "$domain" --bin "$bin" --no-record --timeout "$timeout" "$@")
  [ -n "$fail" ] && args+=(--fail "$fail")
  local started=$SECONDS
  bash "$repo/scripts/launch.sh" "${args[@]}" >"$dir.launch.log" 2>&1 &
  local launcher=$!
  trap 'kill -TERM "$launcher" 2>/dev/null || true' EXIT
  local pending kills_json="" burst_done=0 step s t p
  mapfile -t pending < <(tr ' ' '\n' <<<"$kills_str" | grep . | sort -t: -k1,1n)
  while kill -0 "$launcher" 2>/dev/null; do
    step="$(chaos_step "$dir")"
    if [ ${#pending[@]} -gt 0 ] && [ -f "$dir/pids" ] && [ "$step" -ge "${pending[0]%%:*}" ]; then
      IFS=: read -r s t p <<<"${pending[0]}"
      kills_json+="${kills_json:+,}$(chaos_kill "$dir" "$s" "$t" "$p")"
      pending=("${pending[@]:1}")
    fi
    if [ "$burst_step" -ge 0 ] && [ "$burst_done" -eq 0 ] && [ "$step" -ge "$burst_step" ]; then
      chaos_burst "$dir" "$run" "$file"
      burst_done=1
    fi
    sleep 0.05
  done
  local status=0
  wait "$launcher" || status=$?
  trap - EXIT
  local pid
  if [ -f "$dir/requests/pids" ]; then
    while read -r pid; do wait "$pid" 2>/dev/null || true; done <"$dir/requests/pids"
  fi
  python3 "$repo/scripts/lib/chaos_report.py" run --dir "$dir" --reference "$reference" \
    --run "$run" --scenario "$name" --fail "$fail" --burst-step "$burst_step" \
    --kills "[$kills_json]" --unapplied "${#pending[@]}" --exit "$status" \
    --wall-s "$((SECONDS - started))"
}

chaos_summary() {  # runs.jsonl
  python3 "$repo/scripts/lib/chaos_report.py" summary --runs "$1"
}
