// Reads the MCAP log of an `ergolift sim` run with @mcap/core, an independent reader, and
// checks it against the run's log.csv: the ROS 2 profile, the schemas and channels, one
// message per log row on every channel, and the first box position and wrench decoded
// from CDR.  Usage: node read_log.js DIR   (DIR holds log.mcap and log.csv)
'use strict';
const fs = require('fs');
const path = require('path');
const { McapStreamReader } = require('@mcap/core');

function fail(message) {
  console.error('read_log.js: ' + message);
  process.exit(1);
}

const dir = process.argv[2];
if (!dir) fail('usage: node read_log.js DIR');
const csv = fs.readFileSync(path.join(dir, 'log.csv'), 'utf8').trim().split('\n');
const columns = csv[0].split(',');
const firstRow = csv[1].split(',').map(Number);
const rows = csv.length - 1;
const value = (name) => {
  const i = columns.indexOf(name);
  if (i < 0) fail('log.csv has no column ' + name);
  return firstRow[i];
};

const reader = new McapStreamReader({ validateCrcs: true });
reader.append(fs.readFileSync(path.join(dir, 'log.mcap')));
let header;
let footer = false;
const schemas = new Map();
const channels = new Map();
const counts = new Map();
const first = new Map();
for (let rec; (rec = reader.nextRecord()) !== undefined; ) {
  if (rec.type === 'Header') header = rec;
  else if (rec.type === 'Schema') schemas.set(rec.id, rec);
  else if (rec.type === 'Channel') channels.set(rec.id, rec);
  else if (rec.type === 'Footer') footer = true;
  else if (rec.type === 'Message') {
    counts.set(rec.channelId, (counts.get(rec.channelId) || 0) + 1);
    if (!first.has(rec.channelId)) first.set(rec.channelId, rec);
  }
}
if (!reader.done()) fail('the reader did not reach the closing magic');
if (!header || header.profile !== 'ros2') fail('profile is not ros2');
if (!footer) fail('no footer');
const names = new Set([...schemas.values()].map((s) => s.name));
for (const n of ['geometry_msgs/msg/PointStamped', 'geometry_msgs/msg/WrenchStamped', 'std_msgs/msg/Float64'])
  if (!names.has(n)) fail('no schema ' + n);
for (const s of schemas.values()) if (s.encoding !== 'ros2msg') fail('schema encoding ' + s.encoding);

const byTopic = new Map();
for (const c of channels.values()) {
  if (c.messageEncoding !== 'cdr') fail(c.topic + ': message encoding ' + c.messageEncoding);
  if (!schemas.has(c.schemaId)) fail(c.topic + ': unknown schema ' + c.schemaId);
  if (counts.get(c.id) !== rows) fail(c.topic + ': ' + counts.get(c.id) + ' messages for ' + rows + ' log rows');
  byTopic.set(c.topic, c);
}

// CDR little endian: 4-byte encapsulation, then Header (sec, nanosec, frame_id), then float64s
// aligned to 8 from after the encapsulation.
function stamped(rec) {
  const d = rec.data;
  const v = new DataView(d.buffer, d.byteOffset, d.byteLength);
  if (d[0] !== 0 || d[1] !== 1) fail('not CDR little endian');
  const len = v.getUint32(12, true);
  const frame = Buffer.from(d.subarray(16, 16 + len - 1)).toString();
  let offset = 16 + len;
  offset = 4 + Math.ceil((offset - 4) / 8) * 8;
  const values = [];
  for (; offset + 8 <= d.byteLength; offset += 8) values.push(v.getFloat64(offset, true));
  return { frame, values };
}
const close = (a, b) => Math.abs(a - b) <= 1e-8 * Math.max(1, Math.abs(b));

const box = byTopic.get('/box/position');
if (!box) fail('no /box/position');
const p = stamped(first.get(box.id));
if (p.frame !== 'world') fail('frame_id ' + p.frame);
['x', 'y', 'z'].forEach((a, i) => {
  if (!close(p.values[i], value('p_object_' + a))) fail('box ' + a + ' ' + p.values[i] + ' vs ' + value('p_object_' + a));
});
let wrenches = 0;
for (const [topic, c] of byTopic) {
  const m = /^\/contacts\/(.*)\/wrench$/.exec(topic);
  if (!m) continue;
  ++wrenches;
  const w = stamped(first.get(c.id)).values;
  ['fx', 'fy', 'fz', 'nx', 'ny', 'nz'].forEach((k, i) => {
    if (!close(w[i], value(m[1] + '_' + k))) fail(topic + ' ' + k + ' ' + w[i] + ' vs ' + value(m[1] + '_' + k));
  });
}
if (wrenches === 0) fail('no contact wrench channel');
console.log(`read_log.js: ${channels.size} channels, ${schemas.size} schemas, ${rows} messages each, ${wrenches} wrenches`);
