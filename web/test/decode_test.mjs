// The WebAssembly decoder against the native one, in node (node:test):
//   node web/test/decode_test.mjs ERGC_BINARY WEB_BUILD_DIR TEST_DATA_DIR
// - the golden sketches decode to the same surface as `ergc decode` (every
//   float32 coordinate and every index) with the same topology report;
// - a corrupt sketch throws an ErgcError with the CLI's one-line message and
//   exit code;
// - every truncation of two golden sketches and hundreds of deterministic bit
//   flips (plain, and with the checksums forged so the flips reach the
//   parsers and the decoder) throw an ErgcError or decode, never trap, and
//   the same module decodes a good sketch afterwards.
import assert from 'node:assert/strict';
import { execFileSync, spawnSync } from 'node:child_process';
import { mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { after, before, test } from 'node:test';
import { pathToFileURL } from 'node:url';

const [ergcBinary, webBuildDir, dataDir] = process.argv.slice(2);
if (!ergcBinary || !webBuildDir || !dataDir) {
  console.error('usage: node decode_test.mjs ERGC_BINARY WEB_BUILD_DIR TEST_DATA_DIR');
  process.exit(2);
}
const { createErgcDecoder, ErgcError } = await import(
  pathToFileURL(join(webBuildDir, 'ergc_decoder.js')).href
);

const work = mkdtempSync(join(tmpdir(), 'ergc-web-test-'));
let ergc;
before(async () => {
  ergc = await createErgcDecoder();
});
after(() => rmSync(work, { recursive: true, force: true }));

const golden = (name) => new Uint8Array(readFileSync(join(dataDir, name)));

// The native decoder's report (--json) and surface (OBJ: shortest exact doubles).
function nativeDecode(path) {
  const obj = join(work, 'native.obj');
  const json = JSON.parse(execFileSync(ergcBinary, ['decode', path, '-o', obj, '--json']));
  const positions = [];
  const indices = [];
  for (const line of readFileSync(obj, 'utf8').split('\n')) {
    const [kind, ...values] = line.split(' ');
    if (kind === 'v') positions.push(...values.map(Number));
    if (kind === 'f') indices.push(...values.map((v) => Number(v) - 1));
  }
  return { json, positions, indices };
}

// The CLI's message for a bad file, without its "ergc: error: " prefix, and its exit code.
function nativeError(path) {
  const run = spawnSync(ergcBinary, ['decode', path, '-o', join(work, 'refused.glb')], {
    encoding: 'utf8',
  });
  const line = run.stderr.trim();
  assert.ok(line.startsWith('ergc: error: '), line);
  assert.equal(line.split('\n').length, 1, line);
  return { message: line.slice('ergc: error: '.length), code: run.status };
}

// Decodes and expects either a valid surface or an ErgcError, never anything else.
function decodeOrRefuse(bytes, name) {
  try {
    const r = ergc.decode(bytes, name);
    assert.equal(r.indices.length, 3 * r.faces);
    assert.equal(r.positions.length, 3 * r.vertices);
    return 'decoded';
  } catch (e) {
    if (!(e instanceof ErgcError)) throw e; // a trap or a binding bug
    assert.ok([1, 3].includes(e.code), `${name}: code ${e.code}: ${e.message}`);
    assert.ok(e.message.length > 0 && !e.message.includes('\n'), e.message);
    return e.code === 3 ? 'refused' : 'internal';
  }
}

// tray_bottom.erg (the default sketch of the corpus's 1002_tray_bottom.STL,
// genus 23) has many equal-cost loop cuts and decoded to two more triangles
// in the web build while the decoder's sorts left ties to the library.
for (const name of ['sphere_v3.erg', 'torus_v3.erg', 'fertility_v3.erg', 'fertility_v5.erg', 'tray_bottom.erg']) {
  test(`${name} decodes as natively`, () => {
    const path = join(dataDir, name);
    const native = nativeDecode(path);
    const r = ergc.decode(golden(name), path);
    for (const key of ['vertices', 'faces', 'closed', 'manifold', 'euler', 'genus', 'components',
      'genus_per_component', 'original_genus', 'original_components',
      'original_genus_per_component', 'topology_ok']) {
      assert.deepEqual(r[key], native.json[key], key);
    }
    assert.ok(r.topology_ok);
    assert.ok(r.positions instanceof Float32Array && r.indices instanceof Uint32Array);
    assert.deepEqual(Array.from(r.indices), native.indices);
    assert.deepEqual(Array.from(r.positions), native.positions.map(Math.fround));
    // Unit normals that point out of the closed surface: their flux, weighted
    // by the vertex areas, is positive (a third of each triangle per corner).
    assert.equal(r.normals.length, r.positions.length);
    let flux = 0;
    for (let t = 0; t < r.indices.length; t += 3) {
      const [a, b, c] = [0, 1, 2].map((k) => 3 * r.indices[t + k]);
      const u = [0, 1, 2].map((k) => r.positions[b + k] - r.positions[a + k]);
      const v = [0, 1, 2].map((k) => r.positions[c + k] - r.positions[a + k]);
      const n = [u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]];
      for (const corner of [a, b, c]) {
        flux += [0, 1, 2].reduce((s, k) => s + n[k] * r.normals[corner + k], 0);
      }
    }
    assert.ok(flux > 0, `flux ${flux}`);
    for (let i = 0; i < r.normals.length; i += 3) {
      const length = Math.hypot(r.normals[i], r.normals[i + 1], r.normals[i + 2]);
      assert.ok(Math.abs(length - 1) < 1e-5, `normal ${i / 3} has length ${length}`);
    }
  });
}

// The sketch's own geometry beside the surface: every stored section as a
// closed 3D polyline on its level, the graph's nodes by type and its arcs,
// as many of each as `ergc info --json` counts in the file.
for (const name of ['torus_v3.erg', 'fertility_v4.erg']) {
  test(`${name} carries its contours, nodes and arcs`, () => {
    const path = join(dataDir, name);
    const info = JSON.parse(execFileSync(ergcBinary, ['info', path, '--json']));
    const r = ergc.decode(golden(name), path);
    assert.ok(r.decodeSeconds > 0 && r.decodeSeconds < 600, `decodeSeconds ${r.decodeSeconds}`);

    assert.equal(r.contours.length, info.contours);
    assert.ok(r.contours.length > 0);
    let points = 0;
    const [dx, dy, dz] = info.direction;
    const diagonal = Math.hypot(...info.original.bbox_max.map((v, k) => v - info.original.bbox_min[k]));
    for (const c of r.contours) {
      assert.equal(c.closed, true);
      assert.ok(c.points instanceof Float32Array);
      assert.equal(c.points.length % 3, 0);
      assert.ok(c.points.length >= 9, `a section of ${c.points.length / 3} points`);
      points += c.points.length / 3;
      for (let i = 0; i < c.points.length; i += 3) {
        const height = dx * c.points[i] + dy * c.points[i + 1] + dz * c.points[i + 2];
        assert.ok(Math.abs(height - c.height) < 1e-6 * diagonal, `${height} off level ${c.height}`);
      }
    }
    assert.equal(points, info.points);

    assert.equal(r.nodes.length, info.nodes.total);
    for (const type of ['min', 'max', 'saddle', 'degenerate', 'handle_like', 'macro']) {
      assert.equal(r.nodes.filter((n) => n.type === type).length, info.nodes[type], type);
    }
    for (const n of r.nodes) {
      assert.equal(n.position.length, 3);
      assert.ok(n.position.every(Number.isFinite));
    }
    assert.equal(r.arcs.length, info.arcs);
    for (const [i, j] of r.arcs) {
      assert.ok(Number.isInteger(i) && Number.isInteger(j));
      assert.ok(i >= 0 && i < r.nodes.length && j >= 0 && j < r.nodes.length);
    }
    // The stored graph has a cycle per handle: arcs - nodes + components = genus.
    assert.equal(r.arcs.length - r.nodes.length + r.original_components, r.original_genus);
  });
}

test('a corrupt sketch throws the CLI message and exit code', () => {
  const torus = golden('torus_v3.erg');
  const flipped = torus.slice();
  flipped[40] ^= 4;
  const cases = { 'truncated.erg': torus.slice(0, 60), 'flipped.erg': flipped,
    'empty.erg': new Uint8Array(0) };
  for (const [name, bytes] of Object.entries(cases)) {
    const path = join(work, name);
    writeFileSync(path, bytes);
    const expected = nativeError(path);
    assert.throws(() => ergc.decode(bytes, path), (e) => {
      assert.ok(e instanceof ErgcError);
      assert.equal(e.message, expected.message);
      assert.equal(e.code, expected.code);
      return true;
    });
  }
  // Natively a --draco sketch decodes; the web build refuses its Draco stream, clearly.
  assert.throws(() => ergc.decode(golden('fertility_draco_v3.erg'), 'd.erg'), (e) => {
    assert.ok(e instanceof ErgcError);
    assert.match(e.message, /^d\.erg: a Draco point stream .* encode without --draco \(byte \d+\)$/);
    assert.equal(e.code, 3);
    return true;
  });
  assert.throws(() => ergc.decode('not bytes'), TypeError);
});

test('every truncation of two golden sketches is refused, never a trap', () => {
  for (const name of ['sphere_v3.erg', 'torus_v3.erg']) {
    const bytes = golden(name);
    for (let size = 0; size < bytes.length; ++size) {
      assert.equal(decodeOrRefuse(bytes.slice(0, size), `${name}[0:${size}]`), 'refused');
    }
  }
});

// CRC-32 (zlib's) and the section layout of docs/FORMAT.md (version 2+: a
// varint length, the payload, its CRC over length and payload), as a forger would.
const crcTable = Array.from({ length: 256 }, (_, n) => {
  let c = n;
  for (let k = 0; k < 8; ++k) c = c & 1 ? 0xedb88320 ^ (c >>> 1) : c >>> 1;
  return c >>> 0;
});
function crc32(bytes) {
  let c = 0xffffffff;
  for (const b of bytes) c = crcTable[(c ^ b) & 0xff] ^ (c >>> 8);
  return (c ^ 0xffffffff) >>> 0;
}
function sections(bytes) {
  const out = [];
  for (let position = 5; position < bytes.length;) {
    let length = 0;
    let i = position;
    for (let shift = 0; ; ++i, shift += 7) {
      length += (bytes[i] & 0x7f) * 2 ** shift;
      if ((bytes[i] & 0x80) === 0) break;
    }
    out.push({ start: position, payload: i + 1, length });
    position = i + 1 + length + 4;
  }
  return out;
}
function withFixedChecksums(bytes, layout) {
  const out = bytes.slice();
  for (const { start, payload, length } of layout) {
    const crc = crc32(out.subarray(start, payload + length));
    new DataView(out.buffer).setUint32(payload + length, crc, true);
  }
  return out;
}

test('bit flips, plain and with forged checksums, throw or decode, never trap', () => {
  let seed = 20;
  const random = (n) => {
    seed = (Math.imul(seed, 1103515245) + 12345) >>> 0;
    return (seed >>> 8) % n;
  };
  const counts = { decoded: 0, refused: 0, internal: 0 };
  for (const name of ['sphere_v3.erg', 'torus_v3.erg', 'fertility_v3.erg']) {
    const bytes = golden(name);
    for (let trial = 0; trial < 100; ++trial) {
      const flipped = bytes.slice();
      for (let f = 1 + random(3); f > 0; --f) flipped[random(bytes.length)] ^= 1 << random(8);
      ++counts[decodeOrRefuse(flipped, `${name} flip ${trial}`)];
    }
  }
  assert.equal(counts.decoded, 0); // the checksums catch every plain flip
  for (const name of ['sphere_v3.erg', 'torus_v3.erg']) {
    const bytes = golden(name);
    const layout = sections(bytes);
    for (let trial = 0; trial < 60; ++trial) {
      const flipped = bytes.slice();
      const s = layout[random(layout.length)];
      if (s.length === 0) continue;
      flipped[s.payload + random(s.length)] ^= 1 << random(8);
      ++counts[decodeOrRefuse(withFixedChecksums(flipped, layout), `${name} forged ${trial}`)];
    }
  }
  console.log(`bit flips: ${JSON.stringify(counts)}`);
  assert.ok(counts.refused > 300);
  assert.equal(counts.internal, 0);
  // The module is still whole: a good sketch decodes as before.
  const again = ergc.decode(golden('torus_v3.erg'), 'torus_v3.erg');
  assert.equal(again.genus, 1);
  assert.ok(again.topology_ok);
});
