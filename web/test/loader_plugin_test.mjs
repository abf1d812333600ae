// ctest web_loader_plugin: web/ERGCLoaderPlugin.js in headless chromium.
// The test writes, by the ERGC_sketch spec (docs/web.md), a GLB that carries
// a sketch beside its mesh (`ergc decode --compress none`, quantized with
// the dequantizing node transform, plus the .erg in the BIN chunk) and a
// sketch-only GLB (a placeholder primitive, the extension required), then
// loads them from a 127.0.0.1 server with GLTFLoader and the plugin:
// - the decoded surface has the triangles and genus of native `ergc decode
//   --json`, lies where the file's own mesh lies, and carries the sketch's
//   contours, nodes and arcs as `ergc info --json` counts them;
// - through the plugin's Web Worker and through a main-thread decoder;
// - a corrupt sketch beside a mesh falls back to that mesh; a corrupt
//   sketch-only file fails the load with the CLI's message and exit code;
// - no console error, no failed request.
// Usage: node loader_plugin_test.mjs ERGC WEB_BUILD_DIR SOURCE_DIR   (exit 77: skipped)
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import fs from 'node:fs';
import http from 'node:http';
import os from 'node:os';
import path from 'node:path';
import { launchBrowser, openPage } from '../../tests/browser/harness.mjs';

const [ergc, webBuild, sourceDir] = process.argv.slice(2);
const nodeModules = path.join(sourceDir, 'tests', 'node_modules');
const chromium = process.env.ERGC_CHROMIUM || '/usr/bin/chromium';
{
  const missing = [];
  if (!fs.existsSync(chromium)) missing.push(`${chromium} (Debian chromium)`);
  for (const p of ['puppeteer-core', 'three']) {
    if (!fs.existsSync(path.join(nodeModules, p, 'package.json'))) missing.push(`npm ${p} (npm ci in tests/)`);
  }
  if (!fs.existsSync(path.join(webBuild, 'ergc_wasm.js'))) {
    missing.push(`the WebAssembly decoder in ${webBuild} (scripts/build-web.sh)`);
  }
  if (missing.length > 0) {
    console.log(`SKIP: ${missing.join(', ')} missing`);
    process.exit(77);
  }
}
const started = Date.now();
const work = fs.mkdtempSync(path.join(os.tmpdir(), 'ergc-loader-plugin-'));
const run = (...args) => JSON.parse(execFileSync(ergc, args, { encoding: 'utf8' }));

// GLB container: a JSON chunk and a BIN chunk, each padded to 4 bytes.
function readGlb(bytes) {
  const jsonLength = bytes.readUInt32LE(12);
  const json = JSON.parse(bytes.subarray(20, 20 + jsonLength).toString('utf8'));
  const binStart = 20 + jsonLength;
  const bin = binStart < bytes.length
    ? bytes.subarray(binStart + 8, binStart + 8 + bytes.readUInt32LE(binStart)) : Buffer.alloc(0);
  return { json, bin };
}
function writeGlb(json, bin) {
  const pad = (b, fill) => Buffer.concat([b, Buffer.alloc((4 - (b.length % 4)) % 4, fill)]);
  const jsonChunk = pad(Buffer.from(JSON.stringify(json)), 0x20);
  const binChunk = pad(bin, 0);
  const header = Buffer.alloc(12);
  header.write('glTF', 0);
  header.writeUInt32LE(2, 4);
  header.writeUInt32LE(12 + 8 + jsonChunk.length + 8 + binChunk.length, 8);
  const chunkHeader = (length, type) => {
    const h = Buffer.alloc(8);
    h.writeUInt32LE(length, 0);
    h.writeUInt32LE(type, 4);
    return h;
  };
  return Buffer.concat([header, chunkHeader(jsonChunk.length, 0x4e4f534a), jsonChunk,
    chunkHeader(binChunk.length, 0x004e4942), binChunk]);
}
function sketchExtension(erg, view, info) {
  return { bufferView: view, byteLength: erg.length, originalGenus: info.original.genus,
    originalComponents: info.original.components };
}
// The mesh GLB with the .erg appended to its BIN chunk (4-byte aligned, a
// view without stride) and ERGC_sketch on meshes[0], used only.
function withSketch(meshGlb, erg, info) {
  const { json, bin } = readGlb(meshGlb);
  const offset = Math.ceil(bin.length / 4) * 4;
  const grown = Buffer.concat([bin, Buffer.alloc(offset - bin.length), erg]);
  json.bufferViews.push({ buffer: 0, byteOffset: offset, byteLength: erg.length });
  json.buffers[0].byteLength = grown.length;
  json.meshes[0].extensions = { ERGC_sketch: sketchExtension(erg, json.bufferViews.length - 1, info) };
  json.extensionsUsed = [...(json.extensionsUsed ?? []), 'ERGC_sketch'];
  return writeGlb(json, grown);
}
// The sketch alone: a placeholder primitive (POSITION of 3 vertices, no
// buffer view), ERGC_sketch used and required.
function sketchOnly(erg, info) {
  const json = {
    asset: { version: '2.0' }, scene: 0, scenes: [{ nodes: [0] }], nodes: [{ mesh: 0 }],
    meshes: [{ primitives: [{ attributes: { POSITION: 0 }, mode: 4 }],
      extensions: { ERGC_sketch: sketchExtension(erg, 0, info) } }],
    accessors: [{ componentType: 5126, count: 3, type: 'VEC3', min: [0, 0, 0], max: [0, 0, 0] }],
    bufferViews: [{ buffer: 0, byteLength: erg.length }],
    buffers: [{ byteLength: erg.length }],
    extensionsUsed: ['ERGC_sketch'], extensionsRequired: ['ERGC_sketch'],
  };
  return writeGlb(json, erg);
}
function flipped(erg) {
  const copy = Buffer.from(erg);
  copy[Math.floor(copy.length / 2)] ^= 0x10;
  return copy;
}

// Two sketches: the torus with a mesh beside it, the sphere alone.
const cases = {};
let quantizationStep = 0;  // of the torus's mesh GLB: its node's scale
for (const [name, form] of [['torus_v4', 'with_mesh'], ['sphere_v4', 'sketch_only']]) {
  const ergPath = path.join(sourceDir, 'tests', 'data', `${name}.erg`);
  const erg = fs.readFileSync(ergPath);
  const info = run('info', ergPath, '--json');
  const meshPath = path.join(work, `${name}.mesh.glb`);
  // Every triangle kept (--max-error 0): the WebAssembly decoder does not
  // decimate, and the plugin's surface is compared with this one.
  const decoded = run('decode', ergPath, '-o', meshPath, '--compress', 'none', '--max-error', '0',
                      '--json');
  const write = (file, bytes) => fs.writeFileSync(path.join(work, file), bytes);
  if (form === 'with_mesh') {
    const meshGlb = fs.readFileSync(meshPath);
    assert.ok(readGlb(meshGlb).json.nodes[0].scale, 'the mesh GLB is quantized with a node scale');
    quantizationStep = readGlb(meshGlb).json.nodes[0].scale[0];
    write(`${name}.glb`, withSketch(meshGlb, erg, info));
    write(`${name}.corrupt.glb`, withSketch(meshGlb, flipped(erg), info));
  } else {
    write(`${name}.glb`, sketchOnly(erg, info));
    write(`${name}.corrupt.glb`, sketchOnly(flipped(erg), info));
  }
  fs.writeFileSync(path.join(work, `${name}.corrupt.erg`), flipped(erg));
  let nativeError = '';
  try {
    execFileSync(ergc, ['decode', path.join(work, `${name}.corrupt.erg`), '-o',
      path.join(work, 'x.glb')], { stdio: ['ignore', 'ignore', 'pipe'] });
  } catch (e) {
    nativeError = { message: e.stderr.toString().trim(), code: e.status };
  }
  cases[name] = { form, info, decoded, nativeError };
}

const kTypes = { '.html': 'text/html', '.js': 'text/javascript', '.mjs': 'text/javascript',
  '.glb': 'model/gltf-binary' };
const roots = { '/three/': path.join(nodeModules, 'three'), '/ergc/': webBuild,
  '/test/': path.join(sourceDir, 'web', 'test'), '/data/': work };
const server = http.createServer((request, response) => {
  const url = decodeURIComponent(new URL(request.url, 'http://host').pathname);
  const prefix = Object.keys(roots).find((p) => url.startsWith(p));
  const file = prefix && path.resolve(roots[prefix], url.slice(prefix.length));
  if (!file || !file.startsWith(path.resolve(roots[prefix]) + path.sep) ||
      !fs.existsSync(file) || !fs.statSync(file).isFile()) {
    response.writeHead(404).end();
    return;
  }
  response.writeHead(200, { 'Content-Type': kTypes[path.extname(file)] ?? 'application/octet-stream' });
  response.end(fs.readFileSync(file));
});
await new Promise((resolve) => server.listen(0, '127.0.0.1', resolve));
const origin = `http://127.0.0.1:${server.address().port}`;

const browser = await launchBrowser();
let failed = false;
try {
  const { page, errors: problems } = await openPage(browser, `${origin}/test/loader_plugin_page.html`);
  await page.waitForFunction('window.pageReady === true', { timeout: 30000 });
  const load = (file, how) => page.evaluate((u, h) => window.loadGlb(u, h), `/data/${file}`, how);

  const expectDecoded = (seen, name, label) => {
    const { decoded, info } = cases[name];
    assert.equal(seen.error, undefined, `${label}: ${seen.error}`);
    assert.equal(seen.meshes.length, 1, label);
    const [mesh] = seen.meshes;
    assert.equal(mesh.triangles, decoded.faces, `${label}: triangles`);
    assert.equal(mesh.userData.triangles, decoded.faces, `${label}: userData.triangles`);
    assert.equal(mesh.userData.genus, decoded.genus, `${label}: genus`);
    assert.equal(mesh.userData.original_genus, decoded.original_genus, `${label}: original_genus`);
    assert.equal(mesh.userData.components, decoded.components, `${label}: components`);
    assert.equal(mesh.userData.topology_ok, true, `${label}: topology_ok`);
    assert.ok(mesh.userData.decodeSeconds > 0, `${label}: decodeSeconds`);
    assert.ok(mesh.normals, `${label}: normals`);
    assert.equal(mesh.contours, info.contours, `${label}: contours`);
    assert.equal(mesh.nodes, info.nodes.total, `${label}: nodes`);
    assert.equal(mesh.arcs, info.arcs, `${label}: arcs`);
    console.log(`${label}: ${mesh.triangles} triangles, genus ${mesh.userData.genus}, ` +
      `decoded in ${mesh.userData.decodeSeconds.toFixed(3)} s`);
    return seen;
  };

  // The torus beside its mesh: the decoded surface replaces the mesh, in
  // the same place (the quantized mesh's node transform undone), within a
  // quantization step of the file (its node's dequantizing scale).
  const plain = await load('torus_v4.glb', 'plain');
  assert.equal(plain.meshes[0].triangles, cases.torus_v4.decoded.faces);
  assert.equal(plain.meshes[0].userData.genus, undefined);
  for (const how of ['worker', 'main']) {
    const seen = expectDecoded(await load('torus_v4.glb', how), 'torus_v4', `torus_v4.glb (${how})`);
    const step = quantizationStep;
    for (const k of [0, 1, 2]) {
      assert.ok(Math.abs(seen.min[k] - plain.min[k]) <= step, `min ${seen.min} vs ${plain.min}`);
      assert.ok(Math.abs(seen.max[k] - plain.max[k]) <= step, `max ${seen.max} vs ${plain.max}`);
    }
  }
  // A corrupt sketch beside a mesh: the mesh in the file.
  const fallback = await load('torus_v4.corrupt.glb', 'worker');
  assert.equal(fallback.error, undefined, fallback.error);
  assert.equal(fallback.meshes[0].triangles, cases.torus_v4.decoded.faces);
  assert.equal(fallback.meshes[0].userData.genus, undefined);
  assert.deepEqual(fallback.min, plain.min);

  // The sketch alone, and a corrupt one: the load fails as the CLI does.
  expectDecoded(await load('sphere_v4.glb', 'worker'), 'sphere_v4', 'sphere_v4.glb (sketch only)');
  const refused = await load('sphere_v4.corrupt.glb', 'worker');
  const native = cases.sphere_v4.nativeError;
  assert.equal(refused.exitCode, native.code, JSON.stringify(refused));
  const cliProblem = native.message.replace(/^ergc: error: [^:]*: /, '');
  assert.equal(refused.error, `mesh 0 (ERGC_sketch): ${cliProblem}`);
  assert.equal((await load('sphere_v4.corrupt.glb', 'main')).exitCode, native.code);

  assert.deepEqual(problems, []);
  console.log(`web_loader_plugin: passed in ${((Date.now() - started) / 1000).toFixed(1)} s`);
} catch (e) {
  failed = true;
  console.error(`web_loader_plugin: ${e.message}`);
} finally {
  await browser.close();
  server.close();
  fs.rmSync(work, { recursive: true, force: true });
}
process.exit(failed ? 1 : 0);
