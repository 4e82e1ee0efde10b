#!/usr/bin/env bash
# Time and quality against size: runs scale_bench once per size (one process each, so the
# peak memory is that size's own) and writes a markdown table and the JSON objects.
#   bench/allocation_advanced/run_scale.sh BUILD_DIR OUT_DIR [TIME_LIMIT_S]
set -euo pipefail
build=${1:?build dir}
out=${2:?output dir}
limit=${3:-10}
mkdir -p "$out"
table="$out/scale.md"
json="$out/scale.jsonl"
: > "$json"
{
  echo "| tasks x robots | set-up (s) | GrdTA (ms) | GrdTA F (allocated) | memetic first feasible (s) | memetic F at 1 s (allocated) | memetic F at ${limit} s (allocated) | gain over GrdTA | generations | peak RSS (MB) | admissible |"
  echo "|---|---|---|---|---|---|---|---|---|---|---|"
} > "$table"
for size in 50:3 100:5 200:10 500:25 1000:50 2000:100; do
  tasks=${size%:*}
  robots=${size#*:}
  "$build/bin/scale_bench" --tasks "$tasks" --robots "$robots" --time-limit "$limit" \
    --markdown-row "$table" | tr -d '\n' >> "$json"
  echo >> "$json"
done
# GrdTA alone at 1000 x 50 without capacities and prerequisites (the 100 ms target).
"$build/bin/scale_bench" --tasks 1000 --robots 50 --capacity-factor 0 --chained-share 0 \
  --time-limit 1 | tr -d '\n' >> "$json"
echo >> "$json"
cat "$table"
