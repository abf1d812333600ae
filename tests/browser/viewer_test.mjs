// The viewer (web/viewer/) in headless chromium against this build's ergc:
//   node tests/browser/viewer_test.mjs glb|sketch ERGC_BINARY WEB_BUILD_DIR SOURCE_DIR
// glb:    GLBs that `ergc decode` writes (meshopt, Draco, plain) show the
//         triangle count, genus and components `ergc decode --json` reports;
//         a graph GLB (`ergc graph -o .glb`) shows T* with its contours and nodes;
//         a truncated GLB shows its error in the panel. No WebAssembly needed.
// sketch: three golden sketches decode in the page (the WebAssembly decoder)
//         to the triangle count, genus and topology check of `ergc decode --json`;
//         a corrupt sketch shows the CLI's one-line error in the panel.
// Both: no console error, and the canvas is not blank (pixel variance above a
// threshold the empty canvas stays under).
import assert from 'node:assert/strict';
import { execFileSync, spawnSync } from 'node:child_process';
import { mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { after, before, test } from 'node:test';
import { serveViewer } from '../../web/viewer/serve.mjs';
import { launchBrowser } from './harness.mjs';

const [mode, ergcBinary, webBuildDir, sourceDir] = process.argv.slice(2);
if (!['glb', 'sketch'].includes(mode) || !sourceDir) {
  console.error('usage: node viewer_test.mjs glb|sketch ERGC_BINARY WEB_BUILD_DIR SOURCE_DIR');
  process.exit(2);
}
const dataDir = join(sourceDir, 'tests', 'data');
const work = mkdtempSync(join(tmpdir(), 'ergc-viewer-test-'));
// Variance of the canvas's luminance (0-255): a rendered shape is far above
// this; the empty canvas (one clear colour) is 0.
const kMinVariance = 20;

let server;
let browser;
let page;
const consoleErrors = [];

before(async () => {
  server = await serveViewer({
    webBuild: webBuildDir,
    three: join(sourceDir, 'tests', 'node_modules', 'three'),
    extra: { '/files/': work },
  });
  browser = await launchBrowser({ width: 800, height: 600 });
  page = await browser.newPage();
  page.on('console', (message) => {
    if (message.type() === 'error') consoleErrors.push(message.text());
  });
  page.on('pageerror', (error) => consoleErrors.push(`page error: ${error.message}`));
  await page.goto(server.url, { waitUntil: 'load' });
  await page.waitForFunction(() => window.ergcViewer !== undefined, { timeout: 30000 });
});

after(async () => {
  await browser?.close();
  await server?.close();
  rmSync(work, { recursive: true, force: true });
});

const load = (file, slot = 0) =>
  page.evaluate((url, slot) => window.ergcViewer.load(url, undefined, slot),
                `${server.url}files/${file}`, slot);

const panelText = (slot = 0) =>
  page.evaluate((slot) => document.getElementById(`panel-${slot}`).textContent, slot);

// Luminance variance of the WebGL canvas (its drawing buffer is preserved).
const canvasVariance = () =>
  page.evaluate(() => {
    window.ergcViewer.render();
    const source = document.getElementById('canvas');
    const copy = document.createElement('canvas');
    copy.width = source.width;
    copy.height = source.height;
    const context = copy.getContext('2d');
    context.drawImage(source, 0, 0);
    const { data } = context.getImageData(0, 0, copy.width, copy.height);
    let sum = 0;
    let sumSquares = 0;
    const n = data.length / 4;
    for (let i = 0; i < data.length; i += 4) {
      const y = 0.299 * data[i] + 0.587 * data[i + 1] + 0.114 * data[i + 2];
      sum += y;
      sumSquares += y * y;
    }
    return sumSquares / n - (sum / n) ** 2;
  });

function ergcJson(args) {
  return JSON.parse(execFileSync(ergcBinary, [...args, '--json'], { encoding: 'utf8' }));
}

// The CLI's one-line message for a bad sketch in the work folder, named as
// the page names it (its file name), without "ergc: error: ".
function nativeError(file) {
  const run = spawnSync(ergcBinary, ['decode', file, '-o', 'refused.glb'], {
    cwd: work,
    encoding: 'utf8',
  });
  assert.equal(run.status, 3, run.stderr);
  return run.stderr.trim().replace(/^ergc: error: /, '');
}

test('the empty canvas measures as blank', async () => {
  assert.ok((await canvasVariance()) < kMinVariance);
});

if (mode === 'glb') {
  const sketch = join(dataDir, 'torus_v3.erg');
  for (const [file, flags] of [
    ['torus_meshopt.glb', ['--compress', 'meshopt']],
    ['torus_draco.glb', []],
    ['sphere_plain.glb', ['--compress', 'none']],
  ]) {
    test(`${file}: the triangles and genus of ergc decode --json`, async () => {
      const from = file.startsWith('sphere') ? join(dataDir, 'sphere_v3.erg') : sketch;
      const native = ergcJson(['decode', from, '-o', join(work, file), ...flags]);
      const facts = await load(file);
      assert.equal(facts.error, null);
      assert.equal(facts.kind, 'glb');
      assert.equal(facts.triangles, native.faces);
      assert.equal(facts.genus, native.genus);
      assert.equal(facts.components, native.components);
      assert.equal(facts.bytes, readFileSync(join(work, file)).length);
      assert.ok((await panelText()).includes(native.faces.toLocaleString('en-US')));
      assert.ok((await canvasVariance()) > kMinVariance);
    });
  }

  test('a graph GLB: T* by region, its contours and its nodes', async () => {
    const mesh = join(sourceDir, 'samples', 'fertility.off');
    const graph = ergcJson(['graph', mesh, '-o', join(work, 'graph.glb'), '--slices', '16']);
    const original = ergcJson(['info', mesh]);
    const facts = await load('graph.glb');
    assert.equal(facts.error, null);
    assert.equal(facts.genus, graph.genus);
    assert.equal(facts.components, original.components);
    assert.ok(facts.triangles >= original.faces, `T* has ${facts.triangles} triangles`);
    assert.equal(facts.contours, 1);  // one line set holds every contour
    assert.equal(facts.nodes, graph.nodes.total);
    assert.ok((await canvasVariance()) > kMinVariance);
  });

  test('two files side by side, and a truncated GLB shows its error', async () => {
    const bytes = readFileSync(join(work, 'torus_meshopt.glb'));
    writeFileSync(join(work, 'truncated.glb'), bytes.subarray(0, bytes.length >> 1));
    const left = await load('torus_meshopt.glb', 0);
    const right = await load('truncated.glb', 1);
    assert.equal(left.error, null);
    assert.ok(right.error, 'a truncated GLB gives an error');
    assert.ok((await panelText(1)).includes(right.error));
    assert.ok((await canvasVariance()) > kMinVariance);
    await page.evaluate(() => window.ergcViewer.unload(1));
  });
}

if (mode === 'sketch') {
  for (const file of ['sphere_v3.erg', 'torus_v3.erg', 'fertility_v1.erg']) {
    test(`${file}: decoded in the page as ergc decode --json does`, async () => {
      writeFileSync(join(work, file), readFileSync(join(dataDir, file)));
      // Every triangle kept: the page's WebAssembly decoder does not decimate.
      const native = ergcJson(['decode', join(dataDir, file), '-o', join(work, 'native.glb'),
                               '--max-error', '0']);
      const facts = await load(file);
      assert.equal(facts.error, null);
      assert.equal(facts.kind, 'erg');
      assert.equal(facts.triangles, native.faces);
      assert.equal(facts.genus, native.genus);
      assert.equal(facts.components, native.components);
      assert.equal(facts.topology_ok, native.topology_ok);
      assert.equal(facts.original_genus, native.original_genus);
      assert.deepEqual(facts.genusPerComponent, native.genus_per_component);
      assert.ok(facts.decodeSeconds > 0);
      const panel = await panelText();
      assert.ok(panel.includes(native.faces.toLocaleString('en-US')), panel);
      assert.ok(panel.includes('kept'), panel);
      assert.ok((await canvasVariance()) > kMinVariance);
    });
  }

  test('a corrupt sketch shows the CLI error in the panel', async () => {
    const bytes = Buffer.from(readFileSync(join(dataDir, 'torus_v3.erg')));
    bytes[bytes.length >> 1] ^= 0x10;
    writeFileSync(join(work, 'corrupt.erg'), bytes);
    const expected = nativeError('corrupt.erg');
    const facts = await load('corrupt.erg');
    assert.equal(facts.error, expected);
    assert.ok((await panelText()).includes(expected));
    assert.ok((await canvasVariance()) < kMinVariance, 'the failed file leaves nothing drawn');
  });
}

test('no console error', () => {
  assert.deepEqual(consoleErrors, []);
});
