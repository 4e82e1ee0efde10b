#!/usr/bin/env bash
# The 6T-2R mission with --compact-trajectory: `tcf trajectory cat` of its trajectory.tcft
# is the shipped 6T-2R trajectory.jsonl byte for byte (its SHA-256 is pinned here: a change
# of it is a change of the shipped trajectory, made on purpose), and the compact file is at
# most a fifth of the 187339 bytes of the JSON lines.
#   compact_mission_test.sh BIN_DIR REPO WORK_DIR DOMAIN
set -euo pipefail
bin="$1" repo="$2" work="$3" domain="$4"
expected=8784c41a03e1b31485b3af11c6e4023be12c547a10d6fd8a787217f895d699d3
rm -rf "$work"
mkdir -p "$work"
export CYCLONEDDS_URI="file://$repo/configs/dds/loopback.xml"
bash "$repo/scripts/launch.sh" "$repo/configs/scenarios/6T-2R.yaml" --bin "$bin" --out "$work/out" \
  --domain "$domain" --no-record --compact-trajectory >"$work/launch.log" 2>&1 ||
  { cat "$work/launch.log"; exit 1; }
[ ! -e "$work/out/trajectory.jsonl" ] || { echo "FAIL: trajectory.jsonl written too"; exit 1; }
actual="$("$bin/tcf" trajectory cat "$work/out/trajectory.tcft" | sha256sum | cut -d' ' -f1)"
[ "$actual" = "$expected" ] || { echo "FAIL: expanded SHA-256 $actual, expected $expected"; exit 1; }
size="$(stat -c %s "$work/out/trajectory.tcft")"
[ "$size" -le $((187339 / 5)) ] || { echo "FAIL: trajectory.tcft has $size bytes"; exit 1; }
# A damaged copy: exit 2, a message naming the file and the record, and nothing printed.
head -c $((size - 7)) "$work/out/trajectory.tcft" >"$work/cut.tcft"
status=0
"$bin/tcf" trajectory cat "$work/cut.tcft" >"$work/cut.out" 2>"$work/cut.err" || status=$?
[ "$status" -eq 2 ] || { echo "FAIL: a cut file gave exit $status"; exit 1; }
grep -q "cut.tcft: step record [0-9]*: cut short" "$work/cut.err" || { cat "$work/cut.err"; exit 1; }
[ ! -s "$work/cut.out" ] || { echo "FAIL: a cut file printed lines"; exit 1; }
echo "PASS: expanded trajectory $actual, $size bytes compact"
