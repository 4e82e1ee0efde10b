#!/usr/bin/env bash
# Where a lockstep step goes: runs one mission through scripts/launch.sh and samples every
# fleet process's threads (/proc/PID/task/TID: CPU time, context switches) until they end,
# then prints one JSON object: per process kind (sim, coordinator, agents summed) and per
# thread name (Cyclone's recv, tev, dq.builtins, ... and the process's main thread), the
# CPU seconds, CPU microseconds per step and context switches per step (all, and the
# voluntary ones: the thread's own waits, which other load on the machine does not add).
#
#   bench/fleet/profile_fleet.sh SCENARIO [launch.sh options...]
#   (TCF_LAUNCHER=path/to/launch.sh profiles another checkout's launcher, e.g. the one before)
#
# CPU time counts what each thread ran, so the breakdown holds on a loaded machine too; the
# wall time and steps/s in the output do not. Sampling every 0.2 s misses at most the last
# 0.2 s of a thread's life.
set -euo pipefail
repo="$(cd "$(dirname "$0")/../.." && pwd)"
case "${1:-}" in -h|--help|"") sed -n '2,14p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;; esac
scenario="$1"
shift
out="$(mktemp -d /tmp/tcf-profile.XXXXXX)"
export CYCLONEDDS_URI="${CYCLONEDDS_URI:-file://$repo/configs/dds/loopback.xml}"
start=$(date +%s.%N)
bash "${TCF_LAUNCHER:-$repo/scripts/launch.sh}" "$scenario" --out "$out" "$@" >"$out/launch.log" 2>&1 &
launcher=$!
samples="$out/samples.txt"
: >"$samples"
hz=$(getconf CLK_TCK)
# One line per thread and sample: label tid comm utime stime voluntary nonvoluntary. One awk
# reads every thread's stat and status, so sampling a 100-process fleet stays cheap.
sample() {
  [ -f "$out/pids" ] || return 0
  local files=()
  while read -r label pid; do files+=(/proc/"$pid"/task/*/stat /proc/"$pid"/task/*/status); done <"$out/pids"
  awk 'FNR == 1 && FILENAME == ARGV[1] { }
    FILENAME == ARGV[1] { lab[$2] = $1; next }
    { split(FILENAME, p, "/"); pid = p[3]; tid = p[5] }
    FILENAME ~ /stat$/ { c = $0; sub(/^[^(]*\(/, "", c); name = c; sub(/\).*/, "", name);
      sub(/^.*\) /, "", c); split(c, f, " "); ut[tid] = f[12]; st[tid] = f[13];
      nm[tid] = name; owner[tid] = lab[pid]; next }
    /^voluntary_ctxt_switches/ { vol[tid] = $2 }
    /^nonvoluntary_ctxt_switches/ { nv[tid] = $2 }
    END { for (t in nm) print owner[t], t, nm[t], ut[t], st[t], vol[t] + 0, nv[t] + 0 }' \
    "$out/pids" "${files[@]}" 2>/dev/null >>"$samples" || true
}
while kill -0 "$launcher" 2>/dev/null; do
  sample
  sleep 0.2
done
status=0
wait "$launcher" || status=$?
wall=$(echo "$(date +%s.%N) - $start" | bc)
steps=$(jq -r '.steps // 0' "$out/report.json" 2>/dev/null || echo 0)
mission_s=$(jq -r '.wall_time_s // 0' "$out/report.json" 2>/dev/null || echo 0)
# Keep each thread's last sample, then sum by process kind and thread name.
awk -v hz="$hz" -v steps="${steps:-0}" -v wall="$wall" -v status="$status" -v out="$out" \
  -v mission_s="${mission_s:-0}" '
  { key = $1 " " $2; label[key] = $1; comm[key] = $3; cpu[key] = ($4 + $5) / hz;
    cs[key] = $6 + $7; vcs[key] = $6 }
  END {
    for (k in label) {
      kind = label[k] ~ /^r[0-9]+/ ? "agents" : label[k]
      if (kind == "tail") continue
      name = comm[k]; if (name ~ /^r[0-9]+$|^(sim|coordinator|robot_agent)$/) name = "main"
      tk = kind "/" name
      tcpu[tk] += cpu[k]; tcs[tk] += cs[k]; tvcs[tk] += vcs[k]
      pcpu[kind] += cpu[k]; pcs[kind] += cs[k]; pvcs[kind] += vcs[k]; total += cpu[k]
    }
    s = steps > 0 ? steps : 1
    printf "{\n  \"steps\": %d, \"launcher_wall_s\": %.2f, \"mission_wall_s\": %s, \"launcher_exit\": %d,\n", steps, wall, mission_s, status
    printf "  \"steps_per_s\": %.1f, \"cpu_s_total\": %.2f, \"cpu_us_per_step\": %.0f,\n", (mission_s > 0 ? steps / mission_s : 0), total, total * 1e6 / s
    printf "  \"processes\": {"; sep = ""
    for (p in pcpu) { printf "%s\n    \"%s\": {\"cpu_s\": %.2f, \"cpu_us_per_step\": %.0f, \"context_switches_per_step\": %.1f, \"voluntary_switches_per_step\": %.1f}", sep, p, pcpu[p], pcpu[p] * 1e6 / s, pcs[p] / s, pvcs[p] / s; sep = "," }
    printf "\n  },\n  \"threads\": {"; sep = ""
    for (t in tcpu) if (tcpu[t] > 0.005) { printf "%s\n    \"%s\": {\"cpu_s\": %.2f, \"cpu_us_per_step\": %.0f, \"context_switches_per_step\": %.1f, \"voluntary_switches_per_step\": %.1f}", sep, t, tcpu[t], tcpu[t] * 1e6 / s, tcs[t] / s, tvcs[t] / s; sep = "," }
    printf "\n  },\n  \"output\": \"%s\"\n}\n", out
  }' "$samples"
exit "$status"
