// A client of `dashboard --foxglove` built on Foxglove's own @foxglove/ws-protocol
// FoxgloveClient (with the `ws` package as its WebSocket on node):
//   node foxglove_client.cjs collect URL OUT.json
//     subscribes to /tf and /scene once advertised and, when the server closes, writes
//     every /tf message (log time, child frame, translation, rotation), the /scene log times,
//     the Time frames and the advertised channels to OUT.json;
//   (the stuck client of the slow-client test is stall_client.py: its receive buffer must be
//   fixed, which Node cannot do for a TCP socket)
"use strict";
const fs = require("fs");
const WebSocket = require("ws");
const { FoxgloveClient } = require("@foxglove/ws-protocol");

const [mode, url, out] = process.argv.slice(2);
const socket = new WebSocket(url, [FoxgloveClient.SUPPORTED_SUBPROTOCOL]);
const client = new FoxgloveClient({ ws: socket });
const decoder = new TextDecoder();
const channels = new Map(); // id -> channel
const subscriptions = new Map(); // subscription id -> topic
const result = { serverInfo: null, channels: [], tf: [], scene: [], times: [] };

client.on("serverInfo", (info) => (result.serverInfo = info));
client.on("advertise", (added) => {
  for (const c of added) {
    channels.set(c.id, c);
    result.channels.push({ id: c.id, topic: c.topic, encoding: c.encoding, schemaName: c.schemaName });
    if (c.topic === "/tf" || c.topic === "/scene") {
      subscriptions.set(client.subscribe(c.id), c.topic);
    }
  }
});
client.on("time", (t) => result.times.push(t.timestamp.toString()));
client.on("message", ({ subscriptionId, timestamp, data }) => {
  const topic = subscriptions.get(subscriptionId);
  const json = JSON.parse(decoder.decode(data));
  if (topic === "/tf") {
    result.tf.push({
      ns: timestamp.toString(),
      stamp_ns: (BigInt(json.timestamp.sec) * 1000000000n + BigInt(json.timestamp.nsec)).toString(),
      child: json.child_frame_id,
      x: json.translation.x,
      y: json.translation.y,
      z: json.translation.z,
      rotation: json.rotation,
    });
  } else if (topic === "/scene") {
    result.scene.push({ ns: timestamp.toString(), entities: json.entities.length });
  }
});
client.on("error", (e) => console.error(`foxglove_client: ${e.message ?? e}`));
client.on("close", () => {
  if (mode === "collect") fs.writeFileSync(out, JSON.stringify(result));
  process.exit(0);
});
