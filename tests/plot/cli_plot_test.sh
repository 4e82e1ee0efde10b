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
echo "cli_plot_test: ok"
