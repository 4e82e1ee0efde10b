// Compares two MCAP recordings channel by channel with @mcap/core's indexed reader:
//   node compare_mcap.cjs A.mcap B.mcap
// Prints, per topic, the message counts and whether the (log time, bytes) sequences are
// identical, then whether the files are byte-identical. Exit 0 when every channel matches.
"use strict";
const fs = require("fs");
const { McapIndexedReader } = require("@mcap/core");
const { loadDecompressHandlers } = require("@mcap/support");

async function messagesByTopic(path, decompressHandlers) {
  const bytes = fs.readFileSync(path);
  const reader = await McapIndexedReader.Initialize({
    readable: {
      size: async () => BigInt(bytes.length),
      read: async (o, l) => bytes.subarray(Number(o), Number(o) + Number(l)),
    },
    decompressHandlers,
  });
  const out = new Map();
  for await (const m of reader.readMessages()) {
    const topic = reader.channelsById.get(m.channelId).topic;
    if (!out.has(topic)) out.set(topic, []);
    out.get(topic).push(`${m.logTime}:${Buffer.from(m.data).toString("base64")}`);
  }
  return { bytes, out };
}

(async () => {
  const handlers = await loadDecompressHandlers();
  const [a, b] = await Promise.all(process.argv.slice(2, 4).map((p) => messagesByTopic(p, handlers)));
  let same = true;
  for (const topic of [...new Set([...a.out.keys(), ...b.out.keys()])].sort()) {
    const x = a.out.get(topic) ?? [];
    const y = b.out.get(topic) ?? [];
    const equal = x.length === y.length && x.every((v, i) => v === y[i]);
    same &&= equal;
    console.log(`${equal ? "same" : "DIFFERS"} ${topic}: ${x.length} / ${y.length}`);
  }
  console.log(`files ${Buffer.compare(a.bytes, b.bytes) === 0 ? "byte-identical" : "differ"}`);
  process.exit(same ? 0 : 1);
})();
