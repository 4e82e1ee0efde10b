#!/usr/bin/env bash
# Runs every command of the README's ```sh blocks exactly as printed, in order, from the top
# of a checkout, and checks what they promise: the main job completes, the mission picture
# is SVG, evaluate-pois finds every tag of 16T-3R, the replay of its mission.mcap ends at the
# report's step and tasks done, the dashboard shows the run after it as that run's report
# does and answers a Foxglove WebSocket handshake.
#   readme_commands_test.sh BIN_DIR SOURCE_DIR WORK_DIR
# The checkout is WORK_DIR/checkout: scripts/, configs/ and README.md of SOURCE_DIR, and
# build/bin -> BIN_DIR, so out/ and mission.svg land in WORK_DIR. The commands use DDS domain
# 0 and port 8080 as printed: they run in a network namespace of their own (unshare, no root
# needed) with only its loopback up, so they reach nothing outside it and nothing reaches
# them; the namespace ends with its last process. `bash scripts/test.sh` is the one command
# not run here: it is what runs this test (.ci/run is exactly that command).
set -euo pipefail
bin="$(cd "$1" && pwd)"
src="$(cd "$2" && pwd)"
work="$3"
fail() { echo "FAIL: $*" >&2; exit 1; }

if [ "${READMETEST_INSIDE:-}" != 1 ]; then
  rm -rf "$work"
  mkdir -p "$work/checkout/build"
  for entry in scripts configs README.md; do ln -s "$src/$entry" "$work/checkout/$entry"; done
  ln -s "$bin" "$work/checkout/build/bin"
  # The commands, comments and trailing blanks stripped.
  awk '/^```sh$/ { on = 1; next } /^```/ { on = 0 } on' "$src/README.md" |
    sed -e 's/[[:space:]]*#.*$//' -e 's/[[:space:]]*$//' | grep -v '^$' >"$work/commands.txt"
  [ "$(wc -l <"$work/commands.txt")" -ge 6 ] || fail "README.md: fewer than 6 commands found"
  command -v unshare >/dev/null || fail "unshare (util-linux) is needed for a private network"
  # --kill-child: the namespace's processes get SIGTERM when this test is stopped.
  READMETEST_INSIDE=1 exec unshare --net --map-root-user --kill-child=TERM \
    bash "$0" "$bin" "$src" "$work"
fi

# Inside the namespace: only loopback, ours alone.
ip link set lo up
cd "$work/checkout"
export CYCLONEDDS_URI="file://$src/configs/dds/loopback.xml"
pids=()
cleanup() {
  local pid
  for pid in "${pids[@]}"; do kill -TERM "$pid" 2>/dev/null || true; done
  for pid in "${pids[@]}"; do wait "$pid" 2>/dev/null || true; done
}
trap cleanup EXIT
trap 'exit 143' TERM INT

foxglove_handshake() {  # PORT: the status line of a foxglove.websocket.v1 upgrade on 127.0.0.1
  exec 4<>"/dev/tcp/127.0.0.1/$1" || return 1
  printf 'GET / HTTP/1.1\r\nHost: 127.0.0.1:%s\r\nUpgrade: websocket\r\nConnection: Upgrade\r\nSec-WebSocket-Key: dGhlIHNhbXBsZSBub25jZQ==\r\nSec-WebSocket-Version: 13\r\nSec-WebSocket-Protocol: foxglove.websocket.v1\r\n\r\n' "$1" >&4
  local line=""
  read -r -t 5 line <&4 || true
  exec 4<&-
  printf '%s\n' "$line"
}

http_get() {  # PATH: the body of GET http://127.0.0.1:8080PATH
  exec 3<>/dev/tcp/127.0.0.1/8080 || return 1
  printf 'GET %s HTTP/1.0\r\nHost: 127.0.0.1\r\n\r\n' "$1" >&3
  sed '1,/^\r$/d' <&3
  exec 3<&-
}

n=0
dashboard=0
replay_log=""
eval_log=""
svg=""
watched=""
while IFS= read -r cmd; do
  n=$((n + 1))
  log="$work/command_$n.log"
  case "$cmd" in
    "bash scripts/test.sh") echo "[$n] not run here (it runs this test): $cmd"; continue ;;
    build/bin/dashboard\ *--replay\ *) replay_log="$log" ;;  # bounded: runs as any command
    build/bin/dashboard\ *)
      # A server until stopped: started as printed; it watches the next command's run.
      echo "[$n] in the background: $cmd"
      setpriv --pdeathsig TERM bash -c "exec $cmd" >"$log" 2>&1 &
      pids+=("$!")
      dashboard=1
      for _ in $(seq 100); do http_get / >/dev/null 2>&1 && break; sleep 0.1; done
      http_get / | grep -qi '<html' || fail "[$n] $cmd: no page on 127.0.0.1:8080: $(cat "$log")"
      if [[ "$cmd" == *"--foxglove 127.0.0.1:8765"* ]]; then
        foxglove_handshake 8765 | grep -q '^HTTP/1.1 101' ||
          fail "[$n] $cmd: no Foxglove WebSocket on 127.0.0.1:8765: $(cat "$log")"
      fi
      continue
      ;;
  esac
  echo "[$n] $cmd"
  eval "$cmd" >"$log" 2>&1 </dev/null &
  pids+=("$!")
  status=0
  wait "${pids[-1]}" || status=$?
  [ "$status" -eq 0 ] || { tail -n 20 "$log" >&2; fail "[$n] $cmd: exit $status"; }
  # The first mission after the dashboard started is the one it watches.
  if [ "$dashboard" -eq 1 ] && [ -z "$watched" ] && [[ "$cmd" == *launch.sh* ]]; then
    watched="$(ls -t out/*/report.json | head -n 1)"
  fi
  case "$cmd" in
    *" evaluate-pois "*) eval_log="$log" ;;
    *" plot mission "*) svg="$(echo "$cmd" | sed -n 's/.*--out \([^ ]*\).*/\1/p')" ;;
  esac
done <"$work/commands.txt"

# What the commands promise.
report=out/16T-3R/report.json
grep -q '^  "completed": true' "$report" || fail "$report: the main job did not complete"
[ -n "$svg" ] || fail "README.md: no tcf plot mission ... --out FILE.svg"
xmllint --noout "$svg" || fail "tcf plot mission: $svg is not well-formed XML"
grep -q '<svg' "$svg" || fail "$svg: no <svg> element"
[ -n "$eval_log" ] || fail "README.md: no tcf evaluate-pois command"
pois=$(sed -n '/^pois:/,$p' configs/scenarios/16T-3R.yaml | grep -c 'tag_id:')
grep -Eq "\"found\": ?$pois[,}]" "$eval_log" || fail "evaluate-pois: not $pois found: $(cat "$eval_log")"
grep -Eq '"missed": ?0[,}]' "$eval_log" || fail "evaluate-pois: tags missed: $(cat "$eval_log")"
[ -n "$replay_log" ] || fail "README.md: no dashboard --replay command"
steps=$(sed -n 's/^  "steps": \([0-9]*\),*$/\1/p' "$report")
done_16=$(sed -n 's/^  "tasks_done": \([0-9]*\),*$/\1/p' "$report")
tail -n 1 "$replay_log" | grep -q "^step $steps .* tasks $done_16/" ||
  fail "dashboard --replay: the last line is not step $steps with $done_16 tasks done: $(tail -n 2 "$replay_log")"
if [ "$dashboard" -eq 1 ]; then
  # The dashboard watched the run after it: its mission row counts that report's tasks done.
  last_report="$watched"
  [ -n "$last_report" ] || fail "README.md: no run after the dashboard"
  [ "$last_report" != "$report" ] || fail "README.md: no run after the dashboard"
  tasks_done=$(sed -n 's/^  "tasks_done": \([0-9]*\),*$/\1/p' "$last_report")
  http_get /api/state | grep -Eq "\"tasks_done\": ?$tasks_done[,}]" ||
    fail "dashboard /api/state does not show the $tasks_done tasks done of $last_report"
fi
echo "ran every README command as printed but scripts/test.sh; 16T-3R: $pois of $pois POIs found"
