// An independent reader of trustfly MCAP logs, built only on Foxglove's own libraries:
// @mcap/core (the indexed reader Foxglove uses, and the stream reader with CRC checks)
// and @foxglove/omgidl-parser + @foxglove/omgidl-serialization (CDR decoding from the
// OMG IDL schema stored in the file). Nothing here knows trustfly's types.
//
// Usage: node read_mcap.mjs FILE
// Prints one line per message, "MSG <topic> <sequence> <log_time> <publish_time> <fields>",
// with the fields flattened as path=value;path=value (numbers in shortest round-trip
// form), then "SUMMARY messages=N channels=M". Exits 1 with a message on any problem.
import fs from "node:fs/promises";
import { McapIndexedReader, McapStreamReader } from "@mcap/core";
import { parseIDL } from "@foxglove/omgidl-parser";
import { MessageReader } from "@foxglove/omgidl-serialization";
import { flatten } from "./flatten.mjs";

class FileReadable {
  constructor(handle, size) {
    this.handle = handle;
    this.bytes = size;
  }
  async size() {
    return BigInt(this.bytes);
  }
  async read(offset, length) {
    const buffer = new Uint8Array(Number(length));
    const { bytesRead } = await this.handle.read(buffer, 0, Number(length), Number(offset));
    if (bytesRead !== Number(length)) throw new Error(`short read at offset ${offset}`);
    return buffer;
  }
}

async function main() {
  const file = process.argv[2];
  if (!file) throw new Error("usage: node read_mcap.mjs FILE");
  const stat = await fs.stat(file);
  const handle = await fs.open(file, "r");
  const reader = await McapIndexedReader.Initialize({ readable: new FileReadable(handle, stat.size) });

  const decoders = new Map();
  for (const [id, channel] of reader.channelsById) {
    const schema = reader.schemasById.get(channel.schemaId);
    if (!schema) throw new Error(`channel ${channel.topic} has no schema`);
    if (schema.encoding !== "omgidl") throw new Error(`schema ${schema.name}: encoding ${schema.encoding}`);
    if (channel.messageEncoding !== "cdr") throw new Error(`channel ${channel.topic}: encoding ${channel.messageEncoding}`);
    const definitions = parseIDL(new TextDecoder().decode(schema.data));
    decoders.set(id, new MessageReader(schema.name, definitions));
  }

  let count = 0;
  const lines = [];
  for await (const message of reader.readMessages()) {
    const channel = reader.channelsById.get(message.channelId);
    const decoded = decoders.get(message.channelId).readMessage(message.data);
    const fields = [];
    flatten(decoded, "", fields);
    lines.push(`MSG ${channel.topic} ${message.sequence} ${message.logTime} ${message.publishTime} ${fields.join(";")}`);
    count++;
    if (lines.length >= 1000) {
      process.stdout.write(lines.join("\n") + "\n");
      lines.length = 0;
    }
  }
  if (lines.length) process.stdout.write(lines.join("\n") + "\n");
  const expected = reader.statistics ? Number(reader.statistics.messageCount) : count;
  if (count !== expected) throw new Error(`read ${count} messages, statistics say ${expected}`);
  await handle.close();

  // The whole file once more through the stream reader, every CRC checked.
  const stream = new McapStreamReader({ validateCrcs: true });
  stream.append(await fs.readFile(file));
  let streamed = 0;
  let footer = false;
  for (let record; (record = stream.nextRecord()); ) {
    if (record.type === "Message") streamed++;
    if (record.type === "Footer") footer = true;
  }
  if (!stream.done() || !footer) throw new Error("stream reader did not reach the footer");
  if (streamed !== count) throw new Error(`stream reader saw ${streamed} messages, indexed reader ${count}`);
  process.stdout.write(`SUMMARY messages=${count} channels=${reader.channelsById.size}\n`);
}

main().catch((error) => {
  process.stderr.write(`read_mcap: ${error.message ?? error}\n`);
  process.exit(1);
});
