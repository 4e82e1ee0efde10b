// Checks a TCF mission.mcap with the official readers only (none of ours):
//   node check_mission.cjs MISSION.mcap REPORT.json TRAJECTORY.jsonl
// - @mcap/core's McapIndexedReader opens it (footer, summary, summary CRC), reads every
//   message through the chunk indexes (chunk CRCs, zstd through @mcap/support); the stream
//   reader walks it in file order; the data section CRC is recomputed (@foxglove/crc);
// - per-channel counts: the summary's statistics = what was read; sim/truth holds one
//   snapshot per step 0..steps of report.json, /tf one transform per robot and step;
// - log times never decrease in file order, and equal step x dt;
// - every jsonschema compiles (ajv) and every json message validates against it;
// - every cdr message decodes with @foxglove/ros2idl-parser + rosmsg2-serialization without
//   trailing bytes, and each robot's pose in sim/truth and /tf equals trajectory.jsonl's;
// - the last poi/estimates samples of each tag add up to report.json's observations;
// - every fleet/path sample (scenarios with obstacles) is stamped with the step it was
//   planned from and starts at that step's pose of its robot in trajectory.jsonl;
// - r<id>/camera/compressed holds, as JPEG, exactly the frames sim/truth says the sim
//   published for that UAV, thinned to 2 per second of sim time (the default rate).
// Exits 1 with one line per failed check.
"use strict";
const fs = require("fs");
const { McapIndexedReader, McapStreamReader } = require("@mcap/core");
const { loadDecompressHandlers } = require("@mcap/support");
const { parseRos2idl } = require("@foxglove/ros2idl-parser");
const { MessageReader } = require("@foxglove/rosmsg2-serialization");
const { crc32 } = require("@foxglove/crc");
const Ajv = require("ajv");

const [mcapPath, reportPath, trajectoryPath] = process.argv.slice(2);
const failures = [];
function check(ok, what) {
  if (!ok) failures.push(what);
}

function bufferReadable(buffer) {
  return {
    size: async () => BigInt(buffer.length),
    read: async (offset, length) =>
      buffer.subarray(Number(offset), Number(offset) + Number(length)),
  };
}

function trajectoryPoses(path) {
  const byStep = new Map();
  for (const line of fs.readFileSync(path, "utf8").split("\n")) {
    if (line.trim() === "") continue;
    const s = JSON.parse(line);
    byStep.set(s.step, new Map(s.robots.map((r) => [r.id, r])));
  }
  return byStep;
}

const near = (a, b) => Math.abs(a - b) <= 1e-9 * Math.max(1, Math.abs(b));

async function main() {
  const bytes = fs.readFileSync(mcapPath);
  const report = JSON.parse(fs.readFileSync(reportPath, "utf8"));
  const poses = trajectoryPoses(trajectoryPath);
  const decompressHandlers = await loadDecompressHandlers();
  const reader = await McapIndexedReader.Initialize({
    readable: bufferReadable(bytes),
    decompressHandlers,
  });

  // Data section CRC: from the file's start to the Data End record before the summary.
  const summaryStart = Number(reader.footer.summaryStart);
  const dataEndAt = summaryStart - 13;
  check(bytes[dataEndAt] === 0x0f, "Data End record right before the summary");
  const dataCrc = bytes.readUInt32LE(dataEndAt + 9);
  check(dataCrc !== 0 && crc32(bytes.subarray(0, dataEndAt)) === dataCrc, "data section CRC");
  check(reader.footer.summaryCrc !== 0, "summary CRC present (checked by Initialize)");
  check(reader.chunkIndexes.length > 0, "chunk indexes in the summary");

  const channels = new Map();
  const ajv = new Ajv({ allErrors: true, strict: false });
  for (const [id, channel] of reader.channelsById) {
    const schema = reader.schemasById.get(channel.schemaId);
    check(schema !== undefined, `${channel.topic}: schema`);
    const text = new TextDecoder().decode(schema.data);
    const entry = { channel, schema, count: 0, last: undefined };
    if (channel.messageEncoding === "json") {
      check(schema.encoding === "jsonschema", `${channel.topic}: jsonschema`);
      entry.validate = ajv.compile(JSON.parse(text));
    } else {
      check(channel.messageEncoding === "cdr", `${channel.topic}: cdr`);
      check(schema.encoding === "ros2idl", `${channel.topic}: ros2idl`);
      entry.reader = new MessageReader(parseRos2idl(text));
      check(
        parseRos2idl(text)[0].name === schema.name,
        `${channel.topic}: schema ${schema.name} decodes its first struct`,
      );
    }
    channels.set(id, entry);
  }
  const byTopic = new Map([...channels.values()].map((e) => [e.channel.topic, e]));

  const dtNs = BigInt(Math.round(report.dt_s * 1e9));
  let checkedPoses = 0;
  let checkedPaths = 0;
  const truthSteps = new Set();
  const published = new Map();  // robot -> steps with a frame, from sim/truth
  const recorded = new Map();  // robot -> steps of its recorded frames
  let lastTime = -1n;
  for await (const m of reader.readMessages()) {
    const e = channels.get(m.channelId);
    const topic = e.channel.topic;
    e.count++;
    check(m.logTime >= lastTime, `${topic}: log times in order`);
    lastTime = m.logTime;
    check(m.publishTime === m.logTime, `${topic}: publish time = log time`);
    check(m.logTime % dtNs === 0n, `${topic}: log time is a whole step`);
    let decoded;
    if (e.validate) {
      decoded = JSON.parse(new TextDecoder().decode(m.data));
      if (!e.validate(decoded)) {
        failures.push(`${topic}: ${ajv.errorsText(e.validate.errors)}`);
      }
    } else {
      decoded = e.reader.readMessage(m.data);
      check(!e.reader.lastReadHadTrailingBytes(), `${topic}: no trailing bytes`);
    }
    if (topic === "sim/truth") {
      const step = Number(decoded.step);
      check(BigInt(step) * dtNs === m.logTime, "sim/truth: log time = step x dt");
      const truth = poses.get(step);
      check(truth !== undefined, `sim/truth: step ${step} in trajectory.jsonl`);
      for (const r of decoded.robots) {
        const t = truth?.get(r.robot_id);
        check(
          t && near(r.pose.x, t.x) && near(r.pose.y, t.y) && near(r.pose.z, t.z) && near(r.pose.yaw, t.yaw),
          `sim/truth: robot ${r.robot_id} pose at step ${step} = trajectory.jsonl`,
        );
        checkedPoses++;
      }
    }
    if (topic === "/tf") {
      const step = Number(m.logTime / dtNs);
      const t = poses.get(step)?.get(Number(decoded.child_frame_id.slice(1)));
      check(
        t && near(decoded.translation.x, t.x) && near(decoded.translation.y, t.y),
        `/tf: ${decoded.child_frame_id} at step ${step} = trajectory.jsonl`,
      );
    }
    if (topic === "sim/truth") {
      truthSteps.add(Number(decoded.step));
      for (const r of decoded.robots) {
        if (!r.camera_frame) continue;
        if (!published.has(r.robot_id)) published.set(r.robot_id, new Set());
        published.get(r.robot_id).add(Number(decoded.step));
      }
    }
    if (topic === "fleet/path") {
      const step = Number(decoded.step);
      check(BigInt(step) * dtNs === m.logTime, "fleet/path: log time = step x dt");
      const w = decoded.waypoints;
      check(w.length !== 1, `fleet/path: r${decoded.robot_id} at step ${step}: a path of one point`);
      if (w.length > 0) {
        const t = poses.get(step)?.get(decoded.robot_id);
        check(t && near(w[0].x, t.x) && near(w[0].y, t.y),
          `fleet/path: r${decoded.robot_id}'s path of step ${step} starts at its pose in trajectory.jsonl`);
        checkedPaths++;
      }
    }
    const camera = /^r(\d+)\/camera\/compressed$/.exec(topic);
    if (camera) {
      const robot = Number(camera[1]);
      if (!recorded.has(robot)) recorded.set(robot, []);
      recorded.get(robot).push(Number(m.logTime / dtNs));
      const { sec, nanosec, nsec } = decoded.header.stamp;  // rosmsg2-serialization names it nsec
      const stampNs = BigInt(sec) * 1000000000n + BigInt(nanosec ?? nsec);
      check(stampNs === m.logTime, `${topic}: stamp = log time`);
      check(decoded.header.frame_id === `r${robot}` && decoded.format === "jpeg", `${topic}: frame id, jpeg`);
      const d = decoded.data;
      check(d.length > 100 && d[0] === 0xff && d[1] === 0xd8 && d[d.length - 2] === 0xff && d[d.length - 1] === 0xd9,
        `${topic}: a whole JPEG (SOI ... EOI)`);
    }
    if (topic === "poi/estimates") {
      e.last ??= new Map();
      e.last.set(`${decoded.tag_id}/${decoded.robot_id}`, decoded);
    }
  }

  // File order (stream reader, chunk CRCs): log times never decrease.
  const stream = new McapStreamReader({ decompressHandlers, validateCrcs: true });
  stream.append(bytes);
  let fileOrderTime = -1n;
  let streamed = 0;
  for (let r; (r = stream.nextRecord()); ) {
    if (r.type !== "Message") continue;
    check(r.logTime >= fileOrderTime, "log times never decrease in file order");
    fileOrderTime = r.logTime;
    streamed++;
  }
  check(stream.done(), "stream reader reached the footer");

  const stats = reader.statistics;
  check(Number(stats.messageCount) === streamed, "statistics: message count = messages in file");
  for (const [id, e] of channels) {
    check(
      Number(stats.channelMessageCounts.get(id)) === e.count,
      `${e.channel.topic}: statistics count ${stats.channelMessageCounts.get(id)} = ${e.count} read`,
    );
  }
  const robots = report.robots.length;
  const count = (topic) => byTopic.get(topic)?.count ?? 0;
  // Steps 0..steps, the last one twice when the sim's closing snapshot repeats it.
  const truths = count("sim/truth");
  check(truthSteps.size === report.steps + 1, `sim/truth: ${truthSteps.size} steps = steps + 1`);
  check(Math.max(...truthSteps) === report.steps, "sim/truth: the last step is report.json's");
  check(truths === report.steps + 1 || truths === report.steps + 2, `sim/truth: ${truths} snapshots`);
  check(count("/tf") === (report.steps + 1) * robots, `/tf: ${count("/tf")} = (steps + 1) x robots`);
  check(count("fleet/announce") >= robots, "fleet/announce: every robot");
  check(count("/scene") > 0 && count("/log") > 0, "/scene and /log have messages");
  check(checkedPoses === truths * robots, "every robot pose of every snapshot checked");
  check(count("fleet/path") === 0 || checkedPaths > 0, "fleet/path: some path has waypoints");
  // report.json fuses each tag's estimates: its observations are the robots' last ones summed.
  const last = [...(byTopic.get("poi/estimates")?.last?.values() ?? [])];
  check((report.pois ?? []).length > 0 && last.length > 0, "POIs in report.json and recording");
  for (const poi of report.pois ?? []) {
    const sum = last.filter((d) => d.tag_id === poi.id).reduce((n, d) => n + d.observations, 0);
    check(sum === poi.observations, `poi/estimates: tag ${poi.id}: ${sum} = ${poi.observations} observations`);
  }

  const periodSteps = Math.max(1, Math.round(1 / (2 * report.dt_s)));
  check(published.size > 0, "sim/truth: the UAVs published camera frames");
  for (const [robot, steps] of published) {
    const expected = [];
    for (const step of [...steps].sort((a, b) => a - b)) {
      if (expected.length === 0 || step >= expected[expected.length - 1] + periodSteps) expected.push(step);
    }
    const got = recorded.get(robot) ?? [];
    check(got.length === expected.length && got.every((s, i) => s === expected[i]),
      `r${robot}/camera/compressed: ${got.length} frames = the ${expected.length} published at 2 Hz`);
  }
  check([...recorded.keys()].every((r) => published.has(r)), "camera channels only for UAVs that published");

  const summary = [...channels.values()].map((e) => `${e.channel.topic}=${e.count}`).join(" ");
  console.log(`check_mission: ${streamed} messages, ${channels.size} channels: ${summary}`);
  if (failures.length > 0) {
    const unique = [...new Set(failures)];
    for (const f of unique.slice(0, 40)) console.error(`check_mission: FAILED ${f}`);
    console.error(`check_mission: ${failures.length} failed checks (${unique.length} distinct)`);
    process.exit(1);
  }
  console.log("check_mission: all checks passed");
}

main().catch((e) => {
  console.error(`check_mission: ${e.stack ?? e}`);
  process.exit(1);
});
