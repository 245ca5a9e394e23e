// Reads MCAP files with Foxglove's own TypeScript readers, as the Foxglove app does: @mcap/core's indexed reader
// (summary, chunk indexes, statistics) and @foxglove/rosmsg2-serialization (each message decoded from its CDR
// with the schema text parsed by @foxglove/rosmsg). Prints, for each file, the profile, each channel's schema
// and message encodings, whether it has offered_qos_profiles, and how many messages decoded; exits 1 on any error.
//
//   npm install @mcap/core @foxglove/rosmsg @foxglove/rosmsg2-serialization fzstd lz4js   (in a scratch folder)
//   NODE_PATH=<that folder>/node_modules node benchmarks/read_with_foxglove.mjs FILE.mcap [...]
import { createRequire } from "node:module";
import { open } from "node:fs/promises";

const require = createRequire(import.meta.url);
const { McapIndexedReader } = require("@mcap/core");
const { parse } = require("@foxglove/rosmsg");
const { MessageReader } = require("@foxglove/rosmsg2-serialization");
const fzstd = require("fzstd");
const lz4 = require("lz4js");

const decompressHandlers = {
  zstd: (data) => fzstd.decompress(data),
  lz4: (data) => new Uint8Array(lz4.decompress(data)), // MCAP's lz4 chunks are LZ4 frames
};

async function check(path) {
  const handle = await open(path, "r");
  const size = BigInt((await handle.stat()).size);
  const readable = {
    size: async () => size,
    read: async (offset, length) => {
      const buffer = new Uint8Array(Number(length));
      await handle.read(buffer, 0, Number(length), Number(offset));
      return buffer;
    },
  };
  const errors = [];
  const reader = await McapIndexedReader.Initialize({ readable, decompressHandlers });
  const readers = new Map();
  const lines = [`${path}: profile ${reader.header.profile}, library ${reader.header.library}`];
  for (const [id, channel] of reader.channelsById) {
    const schema = reader.schemasById.get(channel.schemaId);
    try {
      const definitions = parse(new TextDecoder().decode(schema.data), { ros2: true });
      readers.set(id, new MessageReader(definitions));
    } catch (error) {
      errors.push(`${channel.topic}: schema ${schema.name} does not parse: ${error.message}`);
    }
  }
  const decoded = new Map();
  for await (const message of reader.readMessages()) {
    const channel = reader.channelsById.get(message.channelId);
    try {
      readers.get(message.channelId).readMessage(message.data);
      decoded.set(channel.topic, (decoded.get(channel.topic) ?? 0) + 1);
    } catch (error) {
      errors.push(`${channel.topic}: message at log time ${message.logTime} does not decode: ${error.message}`);
    }
  }
  let total = 0;
  for (const [id, channel] of reader.channelsById) {
    const schema = reader.schemasById.get(channel.schemaId);
    const count = decoded.get(channel.topic) ?? 0;
    const stated = reader.statistics?.channelMessageCounts.get(id);
    total += count;
    if (stated !== undefined && BigInt(count) !== stated) {
      errors.push(`${channel.topic}: ${count} messages decoded, the statistics say ${stated}`);
    }
    lines.push(`  ${channel.topic}  ${schema.name} (${schema.encoding}), ${channel.messageEncoding}, ` +
      `qos ${channel.metadata.has("offered_qos_profiles") ? "yes" : "NO"}: ${count} decoded`);
  }
  lines.push(`  ${total} messages decoded in ${reader.chunkIndexes.length} indexed chunks; statistics: ` +
    `${reader.statistics ? reader.statistics.messageCount : "none"} messages`);
  await handle.close();
  return { lines, errors };
}

let failed = false;
for (const path of process.argv.slice(2)) {
  try {
    const { lines, errors } = await check(path);
    console.log(lines.join("\n"));
    for (const error of errors) console.log(`  ERROR ${error}`);
    failed ||= errors.length > 0;
  } catch (error) {
    console.log(`${path}: ERROR ${error.message}`);
    failed = true;
  }
}
process.exit(failed ? 1 : 0);
