#!/usr/bin/env bash
# tcf allocate --progress FILE for every algorithm, read back by tcf plot convergence.
#   cli_progress_test.sh TCF_BINARY SOURCE_DIR WORK_DIR
# Every line is {"time_s", "objective", "allocated", "algorithm"}; the objective never rises
# (all 16 tasks of 16T-3R / 6 of 6T-2R stay allocated, so each new best has a lower F), the
# times never go back, and the last line is the --json result's F. GrdTA and exact: one line.
set -euo pipefail
tcf="$1"; src="$2"; work="$3"
mkdir -p "$work"
fail() { echo "FAIL: $*"; exit 1; }

# check LOG JSON ALGORITHM TASKS: the log's properties against the --json result.
check() {
  local log="$1" result="$2" algorithm="$3" tasks="$4"
  [ -s "$log" ] || fail "$algorithm: empty progress log"
  grep -v -q '^{"algorithm":"'"$algorithm"'","allocated":'"$tasks"',"objective":[-0-9.e+]*,"time_s":[0-9.e+-]*}$' \
    "$log" && fail "$algorithm: unexpected line: $(grep -v '"algorithm":"'"$algorithm"'"' "$log" | head -1)"
  sed 's/.*"objective":\([^,]*\),"time_s":\([^}]*\)}/\1 \2/' "$log" |
    awk -v a="$algorithm" '
      NR > 1 && $1 + 0 > f + 0 { print "FAIL: " a ": objective rose at line " NR; bad = 1 }
      NR > 1 && $2 + 0 < t + 0 { print "FAIL: " a ": time went back at line " NR; bad = 1 }
      { f = $1; t = $2 } END { exit bad }' || exit 1
  local last expected
  last=$(tail -1 "$log" | sed 's/.*"objective":\([^,]*\),.*/\1/')
  expected=$(grep '"objective_value":' "$result" | sed 's/.*"objective_value": *\([^,]*\),*/\1/')
  [ "$last" = "$expected" ] || fail "$algorithm: last objective $last, --json F $expected"
}

# The issue's case: GrdGenTA on 16T-3R, 300 iterations.
"$tcf" allocate "$src/configs/scenarios/16T-3R.yaml" --algorithm grdgenta --iterations 300 \
  --progress "$work/f.jsonl" --json > "$work/f.json"
check "$work/f.jsonl" "$work/f.json" grdgenta 16
[ "$(wc -l < "$work/f.jsonl")" -ge 2 ] || fail "grdgenta: no improvement over GrdTA reported"
"$tcf" plot convergence "$work/f.jsonl" --out "$work/f.svg"
xmllint --noout "$work/f.svg" || fail "convergence SVG does not parse"
[ "$(grep -c 'class="series"' "$work/f.svg")" -eq 1 ] || fail "expected 1 series"
final=$(printf '%.2f' "$(grep '"objective_value":' "$work/f.json" | sed 's/[^0-9.]//g')")
grep -q ">grdgenta: F = $final m" "$work/f.svg" || fail "legend does not give grdgenta's F $final"

# Every other algorithm on 6T-2R.
for algorithm in genta hcta grdhcta memetic grdta exact; do
  "$tcf" allocate "$src/configs/scenarios/6T-2R.yaml" --algorithm "$algorithm" --iterations 200 \
    --progress "$work/$algorithm.jsonl" --json > "$work/$algorithm.json"
  check "$work/$algorithm.jsonl" "$work/$algorithm.json" "$algorithm" 6
done
for algorithm in grdta exact; do
  [ "$(wc -l < "$work/$algorithm.jsonl")" -eq 1 ] || fail "$algorithm: expected one line"
done
"$tcf" plot convergence "$work"/{genta,hcta,grdhcta,memetic}.jsonl --out "$work/all.svg"
xmllint --noout "$work/all.svg" || fail "convergence SVG does not parse"
[ "$(grep -c 'class="series"' "$work/all.svg")" -eq 4 ] || fail "expected 4 series"

# An unwritable progress file is bad input (exit 2, naming the flag).
set +e
msg=$("$tcf" allocate "$src/configs/scenarios/6T-2R.yaml" -a grdta --progress "$work/no/such/dir/p" 2>&1)
rc=$?
set -e
[ "$rc" -eq 2 ] || fail "unwritable --progress: exit $rc, expected 2"
echo "$msg" | grep -q -- "--progress: .*: cannot write" || fail "message: $msg"
echo "cli_progress_test: ok"
