#!/usr/bin/env bash
# `dashboard --foxglove 127.0.0.1:PORT` during a real 16T-3R mission (scripts/launch.sh
# --no-record; the dashboard started apart), read with Foxglove's own client
# (@foxglove/ws-protocol on `ws`, pinned in js/package-lock.json, installed with `npm ci`):
#   foxglove_live_test.sh BIN_DIR SOURCE_DIR WORK_DIR live DOMAIN
#     a client subscribes to /tf and /scene; js/check_live.cjs checks what arrived against
#     trajectory.jsonl (one transform per robot and step, within 1e-6);
#   foxglove_live_test.sh BIN_DIR SOURCE_DIR WORK_DIR stall DOMAIN
#     the same, with a second client that subscribes to every channel and stops reading:
#     the mission completes, the collecting client still gets every step, the dashboard
#     counted dropped frames for the stuck client and its peak memory (VmHWM) stays below
#     RSS_BOUND_KB. Prints the mission's steps/s (measured, not asserted).
set -euo pipefail
bin="$1" src="$2" work="$3" mode="$4" domain="$5"
# The bound on the dashboard's peak memory with a stuck client: alone it peaks near 20 MB on
# 16T-3R (measured, 19.5 MB), the stuck client's queue is bounded at 4 MB
# (FoxgloveServerOptions, the socket's kernel send buffer fixed at 256 KB) plus websocketpp's
# per-message overhead; 48 MB leaves 24 MB of slack. The stuck client misses some 10 MB of
# messages (camera previews of about 3 KB, transforms, scenes, raw samples): without the
# bounds nothing would be dropped (Linux grows a socket's send buffer to 4 MB).
rss_bound_kb=49152
here="$src/tests/record/js"
js="$work/js"
command -v node >/dev/null && command -v npm >/dev/null ||
  { echo "foxglove_live_test: node and npm are needed (scripts/setup.sh)" >&2; exit 1; }
mkdir -p "$js"
if [ ! -d "$js/node_modules" ] || ! cmp -s "$here/package-lock.json" "$js/package-lock.json"; then
  cp "$here/package.json" "$here/package-lock.json" "$js/"
  (cd "$js" && npm ci --cache "$work/npm-cache" --no-audit --no-fund --loglevel error)
fi
cp "$here/foxglove_client.cjs" "$here/check_live.cjs" "$js/"

out="$work/mission"
rm -rf "$out" "$work/state.json" "$work/port" "$work/stalled" "$work/collected.json" "$work/memory"
mkdir -p "$out"
pids=()
stop() {
  for p in "${pids[@]}"; do kill -TERM "$p" 2>/dev/null || true; done
  wait 2>/dev/null || true
}
trap stop EXIT
fail() { echo "foxglove_live_test: $*" >&2; exit 1; }
export CYCLONEDDS_URI="file://$src/configs/dds/loopback.xml"
scenario="$src/configs/scenarios/16T-3R.yaml"

"$bin/dashboard" --foxglove 127.0.0.1:0 --foxglove-port-file "$work/port" --domain "$domain" \
  --scenario "$scenario" --quiet --exit-when-done --linger-s 1 --timeout-s 500 \
  --state-out "$work/state.json" \
  >"$work/dashboard.log" 2>&1 &
dashboard=$!
pids+=("$dashboard")
for _ in $(seq 300); do [ -s "$work/port" ] && break; sleep 0.1; done
[ -s "$work/port" ] || fail "no port from the dashboard ($(tail -n 3 "$work/dashboard.log"))"
url="ws://127.0.0.1:$(cat "$work/port")"
# The dashboard's memory, sampled while it runs (it exits a second after the mission).
(while kill -0 "$dashboard" 2>/dev/null; do
  awk '/^Vm(RSS|HWM):/ {printf "%s %s ", $1, $2} END {print ""}' "/proc/$dashboard/status" \
    >>"$work/memory" 2>/dev/null || true
  sleep 0.5
done) &
pids+=("$!")

node "$js/foxglove_client.cjs" collect "$url" "$work/collected.json" 2>"$work/collect.log" &
collector=$!
pids+=("$collector")
if [ "$mode" = stall ]; then
  # A stuck client with a fixed 4 KB receive buffer: a paused Node client's kernel buffer
  # grew to megabytes and could take the whole stream, so that nothing was ever dropped.
  python3 "$here/stall_client.py" "$url" "$work/stalled" 2>"$work/stall.log" &
  pids+=("$!")
fi

status=0
bash "$src/scripts/launch.sh" "$scenario" --out "$out" --domain "$domain" --bin "$bin" \
  --no-record --timeout 400 >"$work/launch.log" 2>&1 || status=$?
[ "$status" -eq 0 ] || { tail -n 20 "$work/launch.log" >&2; fail "launch exit $status"; }
dash_status=0
wait "$dashboard" || dash_status=$?
[ "$dash_status" -eq 0 ] || { tail -n 5 "$work/dashboard.log" >&2; fail "dashboard exit $dash_status"; }
for _ in $(seq 100); do kill -0 "$collector" 2>/dev/null || break; sleep 0.1; done
read -r rss_kb hwm_kb < <(awk '/VmHWM/ {h = $2; r = $4} END {print r + 0, h + 0}' "$work/memory")
[ -s "$work/collected.json" ] || fail "the collecting client wrote nothing ($(tail -n 3 "$work/collect.log"))"
node "$js/check_live.cjs" "$work/collected.json" "$out/report.json" "$out/trajectory.jsonl"

steps_per_s=$(python3 -c 'import json,sys; r=json.load(open(sys.argv[1])); print(round(r["steps"]/r["wall_time_s"],1) if r.get("wall_time_s") else "?")' "$out/report.json")
echo "foxglove_live_test: $mode: mission $steps_per_s steps/s; dashboard VmRSS $rss_kb kB, VmHWM $hwm_kb kB"
grep "foxglove client" "$work/dashboard.log" || true
if [ "$mode" = stall ]; then
  [ -s "$work/stalled" ] || fail "the stuck client never got a message"
  dropped=$(python3 -c 'import json, sys
print(max(c["dropped"] for c in json.load(open(sys.argv[1]))["foxglove_clients"]))' "$work/state.json")
  [ "$dropped" -gt 0 ] || fail "no frames dropped for the stuck client"
  [ "$hwm_kb" -gt 0 ] && [ "$hwm_kb" -lt "$rss_bound_kb" ] ||
    fail "dashboard VmHWM $hwm_kb kB, bound $rss_bound_kb kB"
fi
echo "foxglove_live_test: $mode: all checks passed"
