#!/usr/bin/env bash
# tcf plot on the command line: exit codes and output files.
#   cli_plot_test.sh TCF_BINARY SOURCE_DIR WORK_DIR
set -euo pipefail
tcf="$1"; src="$2"; work="$3"
mkdir -p "$work"
fail() { echo "FAIL: $*"; exit 1; }

# A plan of 16T-3R: one route per robot, 16 task markers, written to --out.
"$tcf" plot plan "$src/configs/scenarios/16T-3R.yaml" --algorithm grdta --out "$work/plan.svg"
routes=$(grep -c 'class="route"' "$work/plan.svg")
[ "$routes" -eq 3 ] || fail "expected 3 routes, got $routes"
tasks=$(grep -o 'class="task" data-task="[0-9]*"' "$work/plan.svg" | sort -u | wc -l)
[ "$tasks" -eq 16 ] || fail "expected 16 task markers, got $tasks"
head -c 5 "$work/plan.svg" | grep -q '<?xml' || fail "no XML declaration"

# Without --out the SVG goes to stdout.
"$tcf" plot plan "$src/configs/scenarios/6T-2R.yaml" --algorithm grdta | grep -q '</svg>' \
  || fail "no SVG on stdout"

# Bad input exits 2 with a message naming the flag.
set +e
msg=$("$tcf" plot plan "$src/configs/scenarios/6T-2R.yaml" --algorithm nope 2>&1 >/dev/null)
rc=$?
set -e
[ "$rc" -eq 2 ] || fail "unknown algorithm: exit $rc, expected 2"
echo "$msg" | grep -q -- "--algorithm: unknown algorithm 'nope'" || fail "message: $msg"
# Mission plot from a report (scenario found by name under configs/scenarios) and a log.
cat > "$work/report.json" <<'JSON'
{"scenario": "6T-2R", "algorithm": "grdta", "completed": true, "steps": 2, "makespan_s": 0.2,
 "min_separation_m": 1.0, "lost_robots": [],
 "robots": [{"id": 0, "type": "beta", "sequence": [1], "planned_usage": 2, "actual_usage": 1,
             "tasks_done": 1},
            {"id": 1, "type": "epsilon", "sequence": [0], "planned_usage": 3, "actual_usage": 3,
             "tasks_done": 1}],
 "tasks": [{"id": 0, "robot": 1, "state": "done", "start_step": 1, "finish_step": 2},
           {"id": 1, "robot": 0, "state": "done", "start_step": 1, "finish_step": 2}],
 "pois": []}
JSON
printf '%s\n' '{"step":0,"t":0,"robots":[{"id":0,"x":0,"y":0},{"id":1,"x":1,"y":1}]}' \
  '{"step":1,"t":0.1,"robots":[{"id":0,"x":0.5,"y":0},{"id":1,"x":1,"y":1.5}]}' \
  > "$work/trajectory.jsonl"
"$tcf" plot mission "$work/report.json" --out "$work/mission.svg"
paths=$(grep -c 'class="trajectory"' "$work/mission.svg")
[ "$paths" -eq 2 ] || fail "expected 2 trajectories, got $paths"
tasks=$(grep -o 'class="task" data-task="[0-9]*"' "$work/mission.svg" | wc -l)
[ "$tasks" -eq 6 ] || fail "expected the 6 task markers of 6T-2R, got $tasks"

# Convergence plot of two progress logs.
printf '%s\n' '{"time_s":0.1,"objective":10}' '{"time_s":0.5,"objective":8}' > "$work/a.jsonl"
printf '%s\n' '{"time_s":0.2,"objective":9}' > "$work/b.jsonl"
"$tcf" plot convergence "$work/a.jsonl" "$work/b.jsonl" --out "$work/conv.svg"
series=$(grep -c 'class="series"' "$work/conv.svg")
[ "$series" -eq 2 ] || fail "expected 2 series, got $series"

# A report without its keys is bad input.
echo '{}' > "$work/empty.json"
set +e
msg=$("$tcf" plot mission "$work/empty.json" 2>&1 >/dev/null)
rc=$?
set -e
[ "$rc" -eq 2 ] || fail "bad report: exit $rc, expected 2"
echo "$msg" | grep -q "empty.json: scenario: missing" || fail "message: $msg"
echo "cli_plot_test: ok"
