#!/usr/bin/env bash
# Request storm benchmark: a mission runs at full speed (scripts/launch.sh) and N
# `tcf request` clients are started at the same moment, each its own process (with
# --one-process: build/bin/bench_requests writes the N requests at once): adds of new
# tasks mixed with cancels (every fifth client cancels an add of the same burst, which is
# accepted or, when it overtakes that add, rejected as unknown). Prints one JSON object:
# how many were answered, accepted and rejected, and the answer time of each client (its
# write of the request to its reply's arrival, the `answer_s` of `tcf request --json`):
# p50, p99, max. Also the wall time from starting the clients to the last exit, and where
# the answer time goes, from the coordinator's report (its `requests` entries): write ->
# taken by the coordinator (delivery, with the client's discovery), taken -> reply written
# (the wait for the hold and its re-plan), and the rest (reply -> client), p50/p99 each;
# how many holds answered the burst; each client's discovery (its start to the write, once
# the coordinator is matched both ways: `discovery_s`) p50/p99; the machine's load average
# when it ended.
#
#   bench/requests/request_burst.sh [--clients N] [--scenario FILE] [--domain D] [--out DIR]
#                                   [--timeout-s S] [--one-process] [--client-nice N]
#                                   [-- launch.sh options]
# --client-nice N starts the clients with `nice -n N`: on a machine that also runs the
# mission, 100 client start-ups (each a DDS participant) otherwise take the mission's CPU,
# which clients on other hosts would not.
set -euo pipefail

repo="$(cd "$(dirname "$0")/../.." && pwd)"
clients=100
scenario="$repo/configs/scenarios/16T-3R.yaml"
domain=211
out=/tmp/tcf_request_burst
timeout_s=60
one_process=0
client_nice=0
while [[ $# -gt 0 ]]; do
  case "$1" in
    --clients) clients="$2"; shift 2 ;;
    --scenario) scenario="$2"; shift 2 ;;
    --domain) domain="$2"; shift 2 ;;
    --out) out="$2"; shift 2 ;;
    --timeout-s) timeout_s="$2"; shift 2 ;;
    --one-process) one_process=1; shift ;;
    --client-nice) client_nice="$2"; shift 2 ;;
    -h|--help) sed -n '2,18p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    --) shift; break ;;
    *) echo "request_burst: unknown option $1" >&2; exit 2 ;;
  esac
done
export CYCLONEDDS_URI="file://$repo/configs/dds/loopback.xml"
tcf="$repo/build/bin/tcf"
rm -rf "$out"
mkdir -p "$out/clients"

pids=()
cleanup() { for p in "${pids[@]}"; do kill "$p" 2>/dev/null || true; done; }
trap cleanup EXIT

"$repo/scripts/launch.sh" "$scenario" --domain "$domain" --out "$out/mission" "$@" \
  >"$out/launch.log" 2>&1 &
launcher=$!
pids+=("$launcher")
# The burst lands while the robots work: after 100 steps.
for _ in $(seq 600); do
  [[ -f "$out/mission/trajectory.jsonl" ]] && (($(wc -l <"$out/mission/trajectory.jsonl") >= 100)) && break
  sleep 0.1
done

if ((one_process)); then
  result=$("$repo/build/bin/bench_requests" --domain "$domain" --requests "$clients" \
    --timeout-s "$timeout_s") || true
  wait "$launcher" || true
  pids=()
  python3 -c 'import json,sys; r=json.loads(sys.argv[1]); m=json.load(open(sys.argv[2]));
r.update(mission_completed=m.get("completed"), tasks=len(m.get("tasks", []))); print(json.dumps(r))' \
    "$result" "$out/mission/report.json"
  exit 0
fi

start=$(date +%s.%N)
client_pids=()
for i in $(seq 0 $((clients - 1))); do
  if ((i % 5 == 4)); then
    args=(cancel --task $((100000 + i - 1)))
  else
    args=(add --task "{id: $((100000 + i)), type: B, location: [$((i % 20 - 10)), $((i / 20 - 2))]}")
  fi
  CYCLONEDDS_URI="${CLIENT_DDS_URI:-$CYCLONEDDS_URI}" nice -n "$client_nice" "$tcf" request "${args[@]}" --domain "$domain" --json --timeout-s "$timeout_s" \
    >"$out/clients/$i.json" 2>"$out/clients/$i.err" &
  client_pids+=($!)
done
answered=0
for p in "${client_pids[@]}"; do
  code=0
  wait "$p" || code=$?
  ((code == 0 || code == 2)) && answered=$((answered + 1))
done
wall_s=$(echo "$(date +%s.%N) - $start" | bc)
wait "$launcher" || true
pids=()

python3 - "$out" "$clients" "$answered" "$wall_s" "$client_nice" <<'PY'
import json, sys, pathlib
out, clients, answered, wall = sys.argv[1], int(sys.argv[2]), int(sys.argv[3]), float(sys.argv[4])
import os
times, discovery, accepted, rejected, answer_of = [], [], 0, 0, {}
for f in sorted(pathlib.Path(out, "clients").glob("*.json")):
    try:
        r = json.loads(f.read_text())
    except ValueError:
        continue
    times.append(r["answer_s"])
    discovery.append(r.get("discovery_s"))
    answer_of[r["request_id"]] = r["answer_s"]
    accepted += r["accepted"]
    rejected += not r["accepted"]
def pick(values, q):
    values = sorted(v for v in values if v is not None)
    return round(values[min(len(values) - 1, int(q * len(values)))], 4) if values else None
report = json.loads(pathlib.Path(out, "mission", "report.json").read_text())
seen = [r for r in report.get("requests", []) if r["request_id"] in answer_of]
take = [r.get("taken_after_write_s") for r in seen]
hold = [r.get("replied_after_take_s") for r in seen]
back = [answer_of[r["request_id"]] - r["taken_after_write_s"] - r["replied_after_take_s"]
        for r in seen if r.get("taken_after_write_s") is not None
        and r.get("replied_after_take_s") is not None]
holds = {r["step"] for r in seen if r.get("accepted")}
print(json.dumps({"clients": clients, "answered": answered, "accepted": accepted,
                  "rejected": rejected, "answer_p50_s": pick(times, 0.5),
                  "answer_p99_s": pick(times, 0.99), "answer_max_s": pick(times, 1.0),
                  "write_to_take_p50_s": pick(take, 0.5), "write_to_take_p99_s": pick(take, 0.99),
                  "take_to_reply_p50_s": pick(hold, 0.5), "take_to_reply_p99_s": pick(hold, 0.99),
                  "reply_to_client_p50_s": pick(back, 0.5),
                  "reply_to_client_p99_s": pick(back, 0.99),
                  "holds_with_accepted_requests": len(holds),
                  "discovery_p50_s": pick(discovery, 0.5), "discovery_p99_s": pick(discovery, 0.99),
                  "burst_wall_s": round(wall, 3), "load_1min": os.getloadavg()[0],
                  "client_nice": int(sys.argv[5]),
                  "mission_completed": report.get("completed"),
                  "tasks": len(report.get("tasks", []))}))
PY
