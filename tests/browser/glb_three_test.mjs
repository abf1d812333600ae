// ctest browser_glb_three: every GLB variant ergc writes (meshopt, quantized,
// float, Draco, each with and without normals, and the graph GLB) loads in
// three.js in headless chromium with the triangles and the bounding box that
// `ergc info --json` reports for it, normals exactly when they were written,
// a render that is not blank, and no console error.
// Usage: node glb_three_test.mjs ERGC SOURCE_DIR   (exit 77: skipped)
import { execFileSync } from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { launchBrowser, nodeModules, openPage, runBrowserTest, skipUnlessBrowserTools,
         startServer } from './harness.mjs';

skipUnlessBrowserTools();
const [ergc, sourceDir] = process.argv.slice(2);
// bits: null where the decode picks them (Decoded::position_bits, from the
// sketch's error; read back off the file's dequantizing scale below).
// A lit mesh over a black background has a luminance variance in the
// hundreds or thousands; a blank or uniformly filled canvas has 0.
const kMinVariance = 50;

const variants = {
  meshopt: { args: ['--compress', 'meshopt'], normals: true, bits: null },
  meshopt_flat: { args: ['--compress', 'meshopt', '--no-normals'], normals: false, bits: null },
  quantized: { args: ['--compress', 'none'], normals: true, bits: null },
  quantized_flat: { args: ['--compress', 'none', '--no-normals'], normals: false,
                    bits: null },
  plain: { args: ['--compress', 'none', '--position-bits', '0'], normals: true, bits: 0 },
  plain_flat: { args: ['--compress', 'none', '--position-bits', '0', '--no-normals'],
                normals: false, bits: 0 },
  draco: { args: ['--compress', 'draco'], normals: true, bits: null },
  draco_flat: { args: ['--compress', 'draco', '--no-normals'], normals: false,
                bits: null },
};
// Genus 1 and genus 4 with thin handles: 16 decodes, a few seconds on CI.
const sketches = ['torus_v4', 'fertility_v4'];

const work = fs.mkdtempSync(path.join(os.tmpdir(), 'ergc-glb-three-'));
const run = (...args) => execFileSync(ergc, args, { encoding: 'utf8' });
const info = (file) => JSON.parse(run('info', file, '--json'));

// Each file with what ergc says of it and what the test expects a client to see.
function makeFiles() {
const files = [];
for (const sketch of sketches) {
  const erg = path.join(sourceDir, 'tests', 'data', `${sketch}.erg`);
  let reference = null;  // the decoded surface in floats, with normals
  for (const [variant, spec] of Object.entries(variants)) {
    const name = `${sketch}.${variant}.glb`;
    const decoded = JSON.parse(run('decode', erg, '-o', path.join(work, name), ...spec.args, '--json'));
    const report = info(path.join(work, name));
    if (report.faces !== decoded.faces) {
      throw new Error(`${name}: ergc info reads ${report.faces} triangles, decode wrote ${decoded.faces}`);
    }
    if (variant === 'plain') reference = report;
    files.push({ name, report, spec, sketch });
  }
  // The decode's bits, off the meshopt file's scale: extent / scale = 2^bits - 1
  // (the Draco files are written with the same bits).
  const extent = Math.max(...reference.bbox.max.map((v, i) => v - reference.bbox.min[i]));
  const meshopt = fs.readFileSync(path.join(work, `${sketch}.meshopt.glb`));
  const json = JSON.parse(meshopt.subarray(20, 20 + meshopt.readUInt32LE(12)).toString());
  const bits = Math.round(Math.log2(extent / json.nodes[0].scale[0] + 1));
  if (!(bits >= 10 && bits <= 16)) throw new Error(`${sketch}: ${bits} position bits, not 10 to 16`);
  for (const file of files.filter((f) => f.sketch === sketch)) {
    file.reference = reference;
    file.bits = file.spec.bits ?? bits;
  }
}
{
  // The graph of the decoded torus: T* by region (float positions, no
  // normals), contours as line loops, the graph as points and lines; its
  // triangles are T*'s, its bounds the mesh's.
  const mesh = path.join(work, 'torus.obj');
  run('decode', path.join(sourceDir, 'tests', 'data', 'torus_v4.erg'), '-o', mesh);
  run('graph', mesh, '-o', path.join(work, 'torus.graph.glb'));
  files.push({ name: 'torus.graph.glb', report: info(path.join(work, 'torus.graph.glb')),
               reference: info(mesh), spec: { normals: false, bits: 0 }, bits: 0 });
}
return files;
}

function check(file, seen) {
  const problems = [];
  const { report, reference, spec, bits } = file;
  if (seen.triangles !== report.faces) {
    problems.push(`${seen.triangles} triangles in three.js, ergc info reports ${report.faces}`);
  }
  // The same file: three's float32 dequantization against ergc's double one.
  const diagonal = report.bbox.diagonal;
  const close = (a, b, tolerance) => a.every((v, i) => Math.abs(v - b[i]) <= tolerance);
  for (const end of ['min', 'max']) {
    if (!close(seen[end], report.bbox[end], 1e-5 * diagonal)) {
      problems.push(`bbox ${end} [${seen[end]}] in three.js, ergc info reports [${report.bbox[end]}]`);
    }
  }
  // Quantized against the float file: within one quantization step of the
  // largest side (positions round to the nearest step).
  const extent = Math.max(...reference.bbox.max.map((v, i) => v - reference.bbox.min[i]));
  const step = bits > 0 ? extent / (2 ** bits - 1) : 1e-6 * diagonal;
  for (const end of ['min', 'max']) {
    if (!close(seen[end], reference.bbox[end], step)) {
      problems.push(`bbox ${end} [${seen[end]}] is more than ${step} from the float file's ` +
                    `[${reference.bbox[end]}]`);
    }
  }
  if (seen.normals.length === 0 || !seen.normals.every((n) => n === spec.normals)) {
    problems.push(`normals [${seen.normals}], expected ${spec.normals ? 'on every' : 'on no'} mesh`);
  }
  if (!(seen.variance > kMinVariance)) {
    problems.push(`render is blank (luminance variance ${seen.variance.toFixed(1)})`);
  }
  if (seen.errors.length > 0) problems.push(seen.errors.join('; '));
  return problems;
}

await runBrowserTest(async (opened) => {
  opened({ close: async () => fs.rmSync(work, { recursive: true, force: true }) });
  const started = performance.now();
  const seconds = (from) => ((performance.now() - from) / 1000).toFixed(1);
  const files = makeFiles();
  const written = performance.now();
  const writeSeconds = seconds(started);
  const server = opened(await startServer({
    '/': path.dirname(fileURLToPath(import.meta.url)),
    '/three/': path.join(nodeModules, 'three'),
    '/files/': work,
  }));
  const browser = opened(await launchBrowser());
  const { page, errors } = await openPage(browser, `${server.origin}/glb_page.html`);
  await page.waitForFunction('window.pageReady === true', { timeout: 20000 });
  let failures = 0;
  for (const file of files) {
    const seen = await page.evaluate((url) => window.inspectGlb(url), `/files/${file.name}`);
    seen.errors = errors.splice(0);
    const problems = check(file, seen);
    failures += problems.length > 0 ? 1 : 0;
    console.log(`${file.name}: ${seen.triangles} triangles, normals ${seen.normals}, variance ` +
                `${seen.variance.toFixed(0)}, loaded in ${seen.loadMs.toFixed(0)} ms${problems.length ? `: FAIL: ${problems.join('; ')}` : ''}`);
  }
  if (failures > 0) throw new Error(`${failures} of ${files.length} GLB files`);
  console.log(`all ${files.length} GLB files load in three.js as ergc reports them ` +
              `(written in ${writeSeconds} s, checked in chromium in ${seconds(written)} s)`);
});
