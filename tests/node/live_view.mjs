// A live client of trustfly-viewer built only on Foxglove's own libraries: FoxgloveClient
// from @foxglove/ws-protocol over `ws`, and @foxglove/omgidl-parser +
// @foxglove/omgidl-serialization decoding every message with the schema the server
// advertised for its channel. Nothing here knows trustfly's types.
//
// Usage: node live_view.mjs URL [options]
//   --seconds S        how long to listen (default 3)
//   --topics a,b       subscribe to these topics only (default: every advertised channel)
//   --stuck            stop reading after the first message (of --stall-topic, if given) for
//                      --seconds, then read again until the server's status reports the
//                      drops (a client that stalls)
//   --publish TOPIC=JSON   advertise TOPIC (encoding json) and send JSON once subscribed
//                      (repeatable; sent in order)
//   --publish-after T  publish only once topic T is advertised (default: at once)
//   --quiet            no MSG lines (counts and latency only)
// Prints "MSG <topic> 0 <receive_ns> <frame_timestamp_ns> <fields>" per message (the
// format of read_mcap.mjs), "STATUS <level> <message>" per status, "LATENCY <topic> n=N
// p50_us=X p99_us=Y" (receipt wall time minus the sample's source timestamp), then
// "SUMMARY messages=N channels=M". Exits 1 with a message on any problem.
import WebSocket from "ws";
import wsProtocol from "@foxglove/ws-protocol";
import { parseIDL } from "@foxglove/omgidl-parser";
import { MessageReader } from "@foxglove/omgidl-serialization";
import { flatten } from "./flatten.mjs";

const { FoxgloveClient } = wsProtocol;

function parseArgs(argv) {
  const o = { url: argv[0], seconds: 3, topics: null, stuck: false, publish: [], quiet: false, publishAfter: null, stallTopic: null };
  if (!o.url) throw new Error("usage: node live_view.mjs URL [--seconds S] [--topics a,b] [--stuck] [--publish T=JSON]");
  for (let i = 1; i < argv.length; i++) {
    const a = argv[i];
    if (a === "--seconds") o.seconds = Number(argv[++i]);
    else if (a === "--topics") o.topics = new Set(argv[++i].split(","));
    else if (a === "--stuck") o.stuck = true;
    else if (a === "--quiet") o.quiet = true;
    else if (a === "--publish-after") o.publishAfter = argv[++i];
    else if (a === "--stall-topic") o.stallTopic = argv[++i];
    else if (a === "--publish") {
      const spec = argv[++i];
      const eq = spec.indexOf("=");
      o.publish.push({ topic: spec.slice(0, eq), json: spec.slice(eq + 1) });
    } else throw new Error(`unknown option ${a}`);
  }
  if (!(o.seconds > 0)) throw new Error("--seconds: expected a positive number");
  return o;
}

// Wall-clock now in ns with sub-millisecond resolution (Date.now() is whole ms).
const wallNs = () => BigInt(Math.round((performance.timeOrigin + performance.now()) * 1e3)) * 1000n;

function percentile(sorted, p) {
  if (!sorted.length) return NaN;
  return sorted[Math.min(sorted.length - 1, Math.floor(p * sorted.length))];
}

async function main() {
  const o = parseArgs(process.argv.slice(2));
  const ws = new WebSocket(o.url, [FoxgloveClient.SUPPORTED_SUBPROTOCOL]);
  const client = new FoxgloveClient({ ws });
  const channels = new Map();  // channel id -> {topic, reader}
  const bySubscription = new Map();
  const latencies = new Map();  // topic -> [us]
  const out = [];
  let messages = 0;
  let stalled = false, resumed = false, sawDropStatus = false;
  let finish;
  const done = new Promise((resolve) => (finish = resolve));
  const flush = () => { if (out.length) { process.stdout.write(out.join("\n") + "\n"); out.length = 0; } };

  client.on("error", (e) => { process.stderr.write(`live_view: ${e.message ?? e}\n`); process.exit(1); });
  client.on("close", () => finish());
  client.on("serverInfo", (info) => {
    out.push(`SERVERINFO name=${info.name} capabilities=${info.capabilities.join(",")}`);
    for (const p of o.publish) {
      if (!info.capabilities.includes("clientPublish")) continue;
      p.channel = client.advertise({ topic: p.topic, encoding: "json", schemaName: "" });
    }
  });
  client.on("status", (s) => {
    out.push(`STATUS ${s.level} ${s.message}`);
    if (o.stuck && resumed && s.message.includes("dropped")) { sawDropStatus = true; finish(); }
  });
  let publishNow = o.publishAfter === null;
  client.on("advertise", (list) => {
    for (const ch of list) {
      if (ch.topic === o.publishAfter) publishNow = true;
      if (ch.encoding !== "cdr") throw new Error(`channel ${ch.topic}: encoding ${ch.encoding}`);
      if (ch.schemaEncoding !== "omgidl") throw new Error(`channel ${ch.topic}: schemaEncoding ${ch.schemaEncoding}`);
      if (o.topics && !o.topics.has(ch.topic)) continue;
      const reader = new MessageReader(ch.schemaName, parseIDL(ch.schema));
      channels.set(ch.id, { topic: ch.topic, reader });
      bySubscription.set(client.subscribe(ch.id), ch.id);
    }
    // Publishing once the flight is visible: its channels are advertised by then.
    for (const p of o.publish) {
      if (publishNow && p.channel !== undefined && !p.sent) {
        p.sent = true;
        client.sendMessage(p.channel, new TextEncoder().encode(p.json));
        out.push(`PUBLISHED ${p.topic} ${p.json}`);
      }
    }
  });
  client.on("unadvertise", (ids) => { for (const id of ids) out.push(`UNADVERTISE ${channels.get(id)?.topic ?? id}`); });
  client.on("message", ({ subscriptionId, timestamp, data }) => {
    const received = wallNs();
    const ch = channels.get(bySubscription.get(subscriptionId));
    if (!ch) throw new Error(`message for unknown subscription ${subscriptionId}`);
    const bytes = new Uint8Array(data.buffer, data.byteOffset, data.byteLength);
    const decoded = ch.reader.readMessage(bytes);
    messages++;
    let l = latencies.get(ch.topic);
    if (!l) latencies.set(ch.topic, (l = []));
    l.push(Number(received - BigInt(timestamp)) / 1e3);
    if (!o.quiet) {
      const fields = [];
      flatten(decoded, "", fields);
      out.push(`MSG ${ch.topic} 0 ${received} ${timestamp} ${fields.join(";")}`);
      if (out.length >= 1000) flush();
    }
    if (o.stuck && !stalled && (o.stallTopic === null || ch.topic === o.stallTopic)) {
      // Stop reading: the socket's buffers fill and the server must drop, not wait.
      stalled = true;
      ws.pause();
      setTimeout(() => { resumed = true; ws.resume(); }, o.seconds * 1000);
    }
  });

  const timer = setTimeout(() => finish(), (o.stuck ? 3 * o.seconds + 10 : o.seconds) * 1000);
  await done;
  clearTimeout(timer);
  for (const [topic, l] of latencies) {
    l.sort((a, b) => a - b);
    out.push(`LATENCY ${topic} n=${l.length} p50_us=${percentile(l, 0.5).toFixed(1)} p99_us=${percentile(l, 0.99).toFixed(1)}`);
  }
  out.push(`SUMMARY messages=${messages} channels=${channels.size}${o.stuck ? ` drop_status=${sawDropStatus}` : ""}`);
  flush();
  client.close();
  if (o.stuck && !sawDropStatus) throw new Error("stalled, but no status reported dropped messages");
}

main().catch((error) => {
  process.stderr.write(`live_view: ${error.stack ?? error}\n`);
  process.exit(1);
});
