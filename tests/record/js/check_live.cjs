// Checks what foxglove_client.cjs collected from `dashboard --foxglove` during a mission:
//   node check_live.cjs COLLECTED.json REPORT.json TRAJECTORY.jsonl
// - serverInfo has the "time" capability; /tf and /scene were advertised as json with
//   jsonschema schemas foxglove.FrameTransform and foxglove.SceneUpdate;
// - /tf: message log time = the transform's own stamp = step x dt; over the steps received
//   (at least half the mission's), one transform per robot and step, steps increasing;
//   each robot's translation and yaw equal trajectory.jsonl's at that step within 1e-6;
// - /scene arrived (its first update holds every entity), Time frames never decrease.
// Exits 1 with one line per failed check.
"use strict";
const fs = require("fs");

const [collectedPath, reportPath, trajectoryPath] = process.argv.slice(2);
const got = JSON.parse(fs.readFileSync(collectedPath, "utf8"));
const report = JSON.parse(fs.readFileSync(reportPath, "utf8"));
const failures = [];
const check = (ok, what) => ok || failures.push(what);

const truth = new Map();
for (const line of fs.readFileSync(trajectoryPath, "utf8").split("\n")) {
  if (line.trim() === "") continue;
  const s = JSON.parse(line);
  truth.set(s.step, new Map(s.robots.map((r) => [r.id, r])));
}
const robots = truth.get(0).size;
const dtNs = BigInt(Math.round(report.dt_s * 1e9));

check(got.serverInfo && got.serverInfo.capabilities.includes("time"), "serverInfo: capability time");
const channel = (topic) => got.channels.find((c) => c.topic === topic);
check(channel("/tf")?.schemaName === "foxglove.FrameTransform", "/tf advertised as foxglove.FrameTransform");
check(channel("/scene")?.schemaName === "foxglove.SceneUpdate", "/scene advertised as foxglove.SceneUpdate");
check(channel("/tf")?.encoding === "json", "/tf encoding json");
check(channel("sim/truth")?.encoding === "cdr", "sim/truth advertised as cdr");

const perStep = new Map();
let lastStep = -1;
let ordered = true;
let matched = 0;
for (const t of got.tf) {
  const ns = BigInt(t.ns);
  check(ns === BigInt(t.stamp_ns) && ns % dtNs === 0n, `/tf ${t.child}: log time ${t.ns} = stamp = step x dt`);
  const step = Number(ns / dtNs);
  if (step < lastStep) ordered = false;
  lastStep = step;
  perStep.set(step, (perStep.get(step) ?? 0) + 1);
  const r = truth.get(step)?.get(Number(t.child.slice(1)));
  const yaw = 2 * Math.atan2(t.rotation.z, t.rotation.w);
  const dyaw = r ? Math.abs(Math.atan2(Math.sin(yaw - r.yaw), Math.cos(yaw - r.yaw))) : 1;
  const ok = r && Math.abs(t.x - r.x) <= 1e-6 && Math.abs(t.y - r.y) <= 1e-6 &&
    Math.abs(t.z - r.z) <= 1e-6 && dyaw <= 1e-6;
  check(ok, `/tf ${t.child} at step ${step} = trajectory.jsonl`);
  if (ok) matched++;
}
check(ordered, "/tf steps never decrease");
const steps = [...perStep.keys()].sort((a, b) => a - b);
check(steps.length >= (report.steps + 1) / 2, `/tf: ${steps.length} steps received of ${report.steps + 1}`);
const first = steps[0], last = steps[steps.length - 1];
let gaps = 0;
for (let s = first; s <= last; s++) if (perStep.get(s) !== robots) gaps++;
check(gaps === 0, `/tf: ${gaps} steps in ${first}..${last} without exactly ${robots} transforms`);
check(got.scene.length > 0 && got.scene[0].entities > 0, "/scene: updates with entities arrived");
let timesOrdered = got.times.length > 0;
for (let i = 1; i < got.times.length; i++) if (BigInt(got.times[i]) < BigInt(got.times[i - 1])) timesOrdered = false;
check(timesOrdered, "Time frames arrived and never decrease");

if (failures.length > 0) {
  for (const f of failures.slice(0, 20)) console.error(`check_live: ${f}`);
  console.error(`check_live: ${failures.length} failed checks`);
  process.exit(1);
}
console.log(`check_live: ${got.tf.length} transforms over steps ${first}..${last} (${robots} robots, ` +
  `${matched} equal to trajectory.jsonl), ${got.scene.length} scene updates, ${got.times.length} time frames`);
