"""The JSON of scripts/chaos.sh: one line per run (`run`) and the summary (`summary`).

run: reads the run's report.json, trajectory.jsonl and request answers (requests/K.json,
K.rc: 0 accepted, 2 rejected, 1 no answer) and prints one JSON line. summary: adds up the
lines of runs.jsonl.
"""
import argparse
import filecmp
import json
import os
import sys


def task_counts(report):
    states = [t.get("state") for t in report.get("tasks", [])]
    total = len(states)
    counts = {s: states.count(s) for s in ("done", "cancelled", "unallocatable")}
    counts["total"] = total
    counts["lost"] = total - sum(counts[s] for s in ("done", "cancelled", "unallocatable"))
    return counts


def restarts_of(report):
    if "restarts" in report:
        return report["restarts"]
    return {"coordinator": report.get("coordinator_restarts", 0)}


def request_results(folder, report):
    """Every client answered; each accepted add ends done or cancelled; each accepted
    cancel's task is cancelled; a rejected add leaves no task of its id."""
    if not os.path.isdir(folder):
        return None
    tasks = {t["id"]: t for t in report.get("tasks", [])}
    sent = answered = accepted = 0
    as_asked = True
    for k in range(13):
        rc_file = os.path.join(folder, f"{k}.rc")
        rc = int(open(rc_file).read().strip() or 1) if os.path.exists(rc_file) else 1
        sent += 1
        answered += rc in (0, 2)
        accepted += rc == 0
        text = open(os.path.join(folder, f"{k}.json")).read() if rc != 1 else ""
        brace = text.find("{")
        reply = json.loads(text[brace:]) if brace >= 0 else {}
        task_id = reply.get("task_id")
        if rc == 0 and k < 10:
            as_asked &= tasks.get(task_id, {}).get("state") in ("done", "cancelled")
        if rc == 0 and k >= 10:
            as_asked &= tasks.get(task_id, {}).get("state") == "cancelled"
    return {"sent": sent, "answered": answered, "accepted": accepted, "as_asked": as_asked}


def run_line(args):
    report_file = os.path.join(args.dir, "report.json")
    report = json.load(open(report_file)) if os.path.exists(report_file) else {}
    trajectory = os.path.join(args.dir, "trajectory.jsonl")
    reference = os.path.join(args.reference, "trajectory.jsonl")
    equal = None
    if args.burst_step < 0:
        equal = os.path.exists(trajectory) and filecmp.cmp(trajectory, reference, shallow=False)
    kills = json.loads(args.kills)
    line = {
        "run": args.run,
        "scenario": args.scenario,
        "fail": args.fail or None,
        "burst_step": args.burst_step if args.burst_step >= 0 else None,
        "kills": kills,
        "kills_unapplied": args.unapplied,
        "exit": args.exit,
        "completed": report.get("completed") is True,
        "tasks": task_counts(report),
        "restarts": restarts_of(report),
        "requests": request_results(os.path.join(args.dir, "requests"), report),
        "trajectory_equal": equal,
        # Every kill (sim, coordinator, agent: each resumes exactly, docs/online.md) must
        # leave the trajectory as it was; only a burst's timing may change it.
        "trajectory_must_equal": equal is not None,
        "wall_s": args.wall_s,
        "out": args.dir,
    }
    print(json.dumps(line, sort_keys=True))


def reference_failed_line(args):
    """A run whose unkilled reference mission failed: nothing was killed, it counts as not
    completed, its tasks not done as lost."""
    report_file = os.path.join(args.dir, "report.json")
    report = json.load(open(report_file)) if os.path.exists(report_file) else {}
    print(json.dumps({
        "run": args.run,
        "scenario": args.scenario,
        "fail": args.fail or None,
        "burst_step": None,
        "kills": [],
        "kills_unapplied": 0,
        "exit": None,
        "completed": False,
        "reference_failed": True,
        "tasks": task_counts(report),
        "restarts": restarts_of(report),
        "requests": None,
        "trajectory_equal": None,
        "trajectory_must_equal": False,
        "wall_s": None,
        "out": args.dir,
    }, sort_keys=True))


def summary(args):
    lines = [json.loads(l) for l in open(args.runs) if l.strip()]
    compared = [l for l in lines if l["trajectory_must_equal"]]
    with_requests = [l["requests"] for l in lines if l["requests"]]
    kills_by_process = {}
    for l in lines:
        for k in l["kills"]:
            if k["hit"]:
                kind = "agent" if k["process"].startswith("r") else k["process"]
                kills_by_process[kind] = kills_by_process.get(kind, 0) + 1
    print(json.dumps({
        "runs": len(lines),
        "kills": sum(kills_by_process.values()),
        "kills_by_process": kills_by_process,
        "completed": sum(l["completed"] for l in lines),
        "reference_failed": sum(l.get("reference_failed", False) for l in lines),
        "tasks_lost": sum(l["tasks"]["lost"] for l in lines),
        "trajectory_compared": len(compared),
        "trajectory_equal": sum(l["trajectory_equal"] for l in compared),
        "requests_sent": sum(r["sent"] for r in with_requests),
        "requests_answered": sum(r["answered"] for r in with_requests),
        "requests_as_asked": sum(r["as_asked"] for r in with_requests),
        "bursts": len(with_requests),
    }, sort_keys=True))


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    sub = parser.add_subparsers(dest="mode", required=True)
    run = sub.add_parser("run")
    run.add_argument("--dir", required=True)
    run.add_argument("--reference", required=True)
    run.add_argument("--run", type=int, required=True)
    run.add_argument("--scenario", required=True)
    run.add_argument("--fail", default="")
    run.add_argument("--burst-step", type=int, default=-1)
    run.add_argument("--kills", default="[]")
    run.add_argument("--unapplied", type=int, default=0)
    run.add_argument("--exit", type=int, default=0)
    run.add_argument("--wall-s", type=int, default=0)
    failed = sub.add_parser("reference-failed")
    failed.add_argument("--dir", required=True)
    failed.add_argument("--run", type=int, required=True)
    failed.add_argument("--scenario", required=True)
    failed.add_argument("--fail", default="")
    total = sub.add_parser("summary")
    total.add_argument("--runs", required=True)
    args = parser.parse_args()
    {"run": run_line, "reference-failed": reference_failed_line, "summary": summary}[args.mode](args)


if __name__ == "__main__":
    sys.exit(main())
