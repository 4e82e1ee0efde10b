#!/usr/bin/env bash
# A real 16T-3R mission (or SCENARIO) through scripts/launch.sh (DDS domain 228, or DOMAIN),
# its mission.mcap checked by the official readers from npm (js/check_mission.cjs): @mcap/core + @mcap/support,
# @foxglove/ros2idl-parser + rosmsg2-serialization, ajv. The packages (pinned in
# js/package-lock.json) are installed once into WORK/js with `npm ci` (cache WORK/npm-cache)
# and again only when the lockfile changes.
#   mission_mcap_test.sh BIN_DIR SOURCE_DIR WORK_DIR [SCENARIO DOMAIN]
set -euo pipefail
bin="$1" src="$2" work="$3" scenario="${4:-16T-3R}" domain="${5:-228}"
here="$src/tests/record/js"
js="$work/js"
command -v node >/dev/null && command -v npm >/dev/null ||
  { echo "mission_mcap_test: node and npm are needed (scripts/setup.sh)" >&2; exit 1; }
mkdir -p "$js"
if [ ! -d "$js/node_modules" ] || ! cmp -s "$here/package-lock.json" "$js/package-lock.json"; then
  cp "$here/package.json" "$here/package-lock.json" "$js/"
  (cd "$js" && npm ci --cache "$work/npm-cache" --no-audit --no-fund --loglevel error)
fi
cp "$here/check_mission.cjs" "$js/"

out="$work/mission"
rm -rf "$out"
launcher=""
stop() { [ -n "$launcher" ] && kill -TERM "$launcher" 2>/dev/null; wait 2>/dev/null || true; }
trap stop EXIT
export CYCLONEDDS_URI="file://$src/configs/dds/loopback.xml"
bash "$src/scripts/launch.sh" "$src/configs/scenarios/$scenario.yaml" --out "$out" --domain "$domain" \
  --bin "$bin" --timeout 400 >"$work/launch.log" 2>&1 &
launcher=$!
status=0
wait "$launcher" || status=$?
launcher=""
[ "$status" -eq 0 ] || { tail -n 20 "$work/launch.log" >&2; echo "mission_mcap_test: launch exit $status" >&2; exit 1; }
[ -s "$out/mission.mcap" ] || { echo "mission_mcap_test: no $out/mission.mcap" >&2; exit 1; }
node "$js/check_mission.cjs" "$out/mission.mcap" "$out/report.json" "$out/trajectory.jsonl"
