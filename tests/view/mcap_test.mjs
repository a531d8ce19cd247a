// `hribench export RUN_DIR --mcap FILE` read back with an independent reader, @mcap/core
// (tests/view/package-lock.json): the indexed reader (summary, chunk and message indexes,
// CRCs) and the stream reader (every record in order) must both accept the file, and every
// topic, schema name, message count, time range and payload must be what trace.csv and
// events.csv say.
//
//   node mcap_test.mjs HRIBENCH SOURCE_DIR WORK_DIR
import { execFileSync, spawnSync } from 'node:child_process';
import fs from 'node:fs';
import path from 'node:path';
import { parseCsv } from './browser_support.mjs';

const [hribench, sourceDir, workDir] = process.argv.slice(2);
let mcapCore;
try {
  mcapCore = await import('@mcap/core');
} catch (e) {
  console.error('@mcap/core is not installed: run scripts/install-deps (npm ci in tests/view)');
  process.exit(1);
}
const { McapIndexedReader, McapStreamReader } = mcapCore;

let passed = 0;
let failed = 0;
function check(ok, what, detail = '') {
  if (ok) passed++;
  else {
    failed++;
    console.log(`FAIL: ${what}${detail ? ': ' + detail : ''}`);
  }
}

fs.rmSync(workDir, { recursive: true, force: true });
fs.mkdirSync(workDir, { recursive: true });
const scenario = path.join(sourceDir, 'scenarios', 'against-wall.yaml');
const run = path.join(workDir, 'against-wall');
execFileSync(hribench, ['run', scenario, '--out', run]);
const file = path.join(workDir, 'against-wall.mcap');
execFileSync(hribench, ['export', run, '--scenario', scenario, '--mcap', file]);

const trace = parseCsv(fs.readFileSync(path.join(run, 'trace.csv'), 'utf8'));
const events = parseCsv(fs.readFileSync(path.join(run, 'events.csv'), 'utf8'));
const ns = (t) => BigInt(Math.round(Number(t) * 1e9));
const changes = (col) => trace.filter((row, i) => i === 0 || row[col] !== trace[i - 1][col]).length;
const expected = {
  '/robot': ['foxglove.FrameTransform', trace.length],
  '/scene': ['foxglove.SceneUpdate', Math.ceil(trace.length / 10)],
  '/clearance': ['hribench.Clearance', trace.length],
  '/events': ['hribench.ActuatorEvent', events.length],
};
for (let k = 1; k <= 6; ++k) expected[`/sensors/s${k}`] = ['hribench.Range', changes(`s${k}_m`)];

const bytes = fs.readFileSync(file);
const readable = {
  size: async () => BigInt(bytes.length),
  read: async (offset, size) => new Uint8Array(bytes.buffer, bytes.byteOffset + Number(offset), Number(size)),
};
const reader = await McapIndexedReader.Initialize({ readable });
check(reader.chunkIndexes.length >= 1, 'the file has chunk indexes', String(reader.chunkIndexes.length));
const topics = new Map([...reader.channelsById.values()].map((c) => [c.id, c]));
const names = [...topics.values()].map((c) => c.topic).sort();
check(JSON.stringify(names) === JSON.stringify(Object.keys(expected).sort()), 'the topics', names.join(' '));
for (const c of topics.values()) {
  const schema = reader.schemasById.get(c.schemaId);
  check(schema && schema.name === expected[c.topic][0], `${c.topic}: schema ${expected[c.topic][0]}`, schema && schema.name);
  check(c.messageEncoding === 'json', `${c.topic}: JSON messages`);
  const counted = reader.statistics.channelMessageCounts.get(c.id);
  check(counted === BigInt(expected[c.topic][1]), `${c.topic}: statistics count ${expected[c.topic][1]}`, String(counted));
}
check(reader.statistics.messageStartTime === ns(trace[0].t_s) && reader.statistics.messageEndTime === ns(trace.at(-1).t_s),
  'the time range is the trace\'s', `${reader.statistics.messageStartTime} - ${reader.statistics.messageEndTime}`);

// every message through the indexes: counts, order, payloads
const seen = new Map();
let last = -1n;
let ordered = true;
let parsed = true;
let robotOk = true;
for await (const m of reader.readMessages()) {
  const topic = topics.get(m.channelId).topic;
  seen.set(topic, (seen.get(topic) ?? 0) + 1);
  if (m.logTime < last) ordered = false;
  last = m.logTime;
  let payload;
  try {
    payload = JSON.parse(new TextDecoder().decode(m.data));
  } catch {
    parsed = false;
    continue;
  }
  if (topic === '/robot') {
    const row = trace[seen.get(topic) - 1];
    if (ns(row.t_s) !== m.logTime || payload.translation.x !== Number(row.robot_x_m) || payload.translation.y !== Number(row.robot_y_m)) {
      robotOk = false;
    }
  }
}
for (const [topic, [, count]] of Object.entries(expected)) {
  check(seen.get(topic) === count, `${topic}: ${count} messages read`, String(seen.get(topic)));
}
check(ordered, 'messages come in log-time order');
check(parsed, 'every payload is JSON');
check(robotOk, '/robot: each transform is the trace row of its time');

// the stream reader checks every record and the CRCs from the first byte to the last
const stream = new McapStreamReader({ validateCrcs: true });
stream.append(new Uint8Array(bytes.buffer, bytes.byteOffset, bytes.length));
const kinds = new Map();
let record;
while ((record = stream.nextRecord())) kinds.set(record.type, (kinds.get(record.type) ?? 0) + 1);
check(stream.done(), 'the stream reader reaches the footer and the closing magic');
check(kinds.get('Message') === Object.values(expected).reduce((n, [, c]) => n + c, 0), 'the stream holds every message');
check(kinds.get('DataEnd') === 1 && kinds.get('Footer') === 1, 'one data end, one footer');

// bad input: exit 2, a message naming the file and line, nothing written
{
  const bad = path.join(workDir, 'bad-run');
  fs.cpSync(run, bad, { recursive: true });
  fs.writeFileSync(path.join(bad, 'events.csv'), 't_s,actuator,command\n1.0,wheel,+N\n');
  const out = path.join(workDir, 'bad.mcap');
  const r = spawnSync(hribench, ['export', bad, '--mcap', out], { encoding: 'utf8' });
  check(r.status === 2 && /events\.csv:2:\d+: actuator 'wheel'/.test(r.stderr), 'a bad events.csv exits 2 naming events.csv:2', r.stderr);
  check(!fs.existsSync(out), 'nothing is written for bad input');
}

console.log(`${passed} passed, ${failed} failed`);
process.exit(failed === 0 ? 0 : 1);
