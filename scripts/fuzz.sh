#!/usr/bin/env bash
# Builds the libFuzzer targets of tests/fuzz with clang into build-fuzz/ and runs each for
# SECONDS (default 60), after replaying its committed regression inputs
# (tests/fuzz/regressions/<target>/). Seed corpora come from the repo's own files.
# Exits 1 if any target crashes, leaks, times out or breaks a property; the input that
# did is left in build-fuzz/crashes/. Writes build-fuzz/fuzz-summary.json.
#   scripts/fuzz.sh [SECONDS] [TARGET...]
set -euo pipefail
if [ "${1:-}" = "--help" ] || [ "${1:-}" = "-h" ]; then
  sed -n '2,7p' "$0" | sed 's/^# \{0,1\}//'
  exit 0
fi
repo="$(cd "$(dirname "$0")/.." && pwd)"
seconds="${1:-60}"
[ $# -gt 0 ] && shift
if ! [[ "$seconds" =~ ^[0-9]+$ ]] || [ "$seconds" -lt 1 ]; then
  echo "fuzz.sh: SECONDS must be a positive integer, got '$seconds'" >&2
  exit 2
fi
cxx="$(command -v clang++-14 || command -v clang++ || true)"
cc="$(command -v clang-14 || command -v clang || true)"
if [ -z "$cxx" ] || [ -z "$cc" ]; then
  echo "fuzz.sh: clang++ not found (scripts/setup.sh installs clang-14)" >&2
  exit 2
fi
build="$repo/build-fuzz"
jobs="${TCF_BUILD_JOBS:-2}"
cmake -S "$repo/tests/fuzz" -B "$build" -DCMAKE_CXX_COMPILER="$cxx" -DCMAKE_C_COMPILER="$cc" >/dev/null
cmake --build "$build" -j "$jobs" >"$build/build.log" 2>&1 || {
  tail -40 "$build/build.log" >&2
  exit 1
}

# Seeds: every file of the repo the reader reads in normal use.
seed() {  # seed TARGET FILE...: copies the existing files into the target's corpus
  local dir="$build/corpus/$1"
  shift
  mkdir -p "$dir"
  for f in "$@"; do [ -f "$f" ] && cp -n "$f" "$dir/" || true; done
}
seed_all() {
  seed fuzz_scenario_yaml "$repo"/configs/scenarios/*.yaml "$repo"/tests/data/bad/*.yaml \
    "$repo"/tests/fuzz/seeds/scenario/*
  local dir="$build/corpus/fuzz_task_text" i=0
  mkdir -p "$dir"
  grep -h '^  - {id:' "$repo"/configs/scenarios/*.yaml | sed 's/^  - //' | sort -u |
    while IFS= read -r line; do
      i=$((i + 1))
      printf '%s' "$line" >"$dir/task_$i.yaml"
    done
  seed fuzz_task_text "$repo"/tests/fuzz/seeds/task_text/*
  dir="$build/corpus/fuzz_thesis_csv"
  mkdir -p "$dir"
  for tasks in "$repo"/tests/data/csv/*_tasks.csv; do
    robots="${tasks%_tasks.csv}_robots.csv"
    [ -f "$robots" ] || robots="$repo/tests/data/csv/6T-2R_robots.csv"
    { cat "$tasks"; printf '\0'; cat "$robots"; } >"$dir/$(basename "$tasks")"
  done
  seed fuzz_tsplib "$repo"/bench/tsplib/*.tsp "$repo"/tests/allocation/data/*.tsp
  seed fuzz_reports "$repo"/tests/fuzz/seeds/reports/*
  seed fuzz_ground_truth "$repo"/configs/scenarios/*.yaml "$repo"/configs/pois/*.yaml
  seed fuzz_jsonl "$repo"/docs/benchmarks/*/*.jsonl "$repo"/tests/fuzz/seeds/jsonl/*
  seed fuzz_mcap_recording "$repo"/tests/fuzz/seeds/mcap/*
  seed fuzz_occupancy_map "$repo"/tests/fuzz/seeds/occupancy_map/*
  seed fuzz_trajectory "$repo"/tests/fuzz/seeds/trajectory/*
  seed fuzz_agent_journal "$repo"/tests/fuzz/seeds/agent_journal/*
  # Each shipped map YAML, a NUL, its image.
  dir="$build/corpus/fuzz_occupancy_map"
  for map in "$repo"/configs/maps/*.yaml; do
    [ -f "$map" ] || continue
    image="$(dirname "$map")/$(sed -n 's/^image: *//p' "$map")"
    [ -f "$image" ] && { cat "$map"; printf '\0'; cat "$image"; } >"$dir/$(basename "$map")"
  done
  seed fuzz_config_tables "$repo"/configs/*.yaml "$repo"/tests/data/bad/tables/*.yaml
  # One valid sample of each DDS type, serialized by Cyclone from the generated C structs.
  TCF_FUZZ_WRITE_SEEDS="$build/corpus/fuzz_dds_samples" "$build/fuzz_dds_samples"
}
seed_all

targets=("$@")
if [ ${#targets[@]} -eq 0 ]; then
  for exe in "$build"/fuzz_*; do [ -x "$exe" ] && targets+=("$(basename "$exe")"); done
fi
mkdir -p "$build/crashes" "$build/logs"
export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=0}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
status=0
summary="["
for t in "${targets[@]}"; do
  exe="$build/$t"
  [ -x "$exe" ] || { echo "fuzz.sh: no target $t" >&2; exit 2; }
  log="$build/logs/$t.log"
  result=ok
  regressions="$repo/tests/fuzz/regressions/$t"
  if [ -d "$regressions" ] && [ -n "$(ls -A "$regressions")" ]; then
    if ! "$exe" -runs=1 "$regressions"/* >"$log.regressions" 2>&1; then
      result=regression
      tail -30 "$log.regressions" >&2
    fi
  fi
  if [ "$result" = ok ]; then
    # -timeout: an input taking > 10 s is a hang; -rss_limit_mb also caps single mallocs.
    if ! "$exe" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
      -artifact_prefix="$build/crashes/$t-" "$build/corpus/$t" >"$log" 2>&1; then
      result=crash
      grep -E "ERROR|SUMMARY|runtime error|violated|Test unit written" "$log" | head -20 >&2 || true
    fi
  fi
  runs="$(grep -oE 'stat::number_of_executed_units: *[0-9]+' "$log" 2>/dev/null | grep -oE '[0-9]+$' || echo 0)"
  corpus="$(ls "$build/corpus/$t" | wc -l)"
  echo "fuzz.sh: $t: $result, $runs runs in ${seconds} s, corpus $corpus files"
  [ "$result" = ok ] || status=1
  summary+="$([ "$summary" = "[" ] || echo ,){\"target\":\"$t\",\"result\":\"$result\",\"runs\":${runs:-0},\"seconds\":$seconds,\"corpus_files\":$corpus}"
done
echo "$summary]" >"$build/fuzz-summary.json"
exit $status
