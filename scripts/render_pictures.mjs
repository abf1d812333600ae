// The pictures of scripts/render-pictures.sh, through the viewer in headless
// chromium:
//   node scripts/render_pictures.mjs WORK_DIR WEB_BUILD_DIR OUT_DIR NAME..
// WORK_DIR holds, per NAME, NAME.glb (the original), NAME_graph.glb and
// NAME_graph.json (ergc graph), NAME.erg, NAME_sketch.glb and NAME_sketch.json
// (its native decode) and NAME_info.json; writes OUT_DIR/NAME_{original,
// regions,graph,sketch}.png and prints their captions as a Markdown table.
import { existsSync, readFileSync, statSync } from 'node:fs';
import { join, relative } from 'node:path';
import { launchBrowser } from '../tests/browser/harness.mjs';
import { serveViewer } from '../web/viewer/serve.mjs';

const [work, webBuild, outDir, ...names] = process.argv.slice(2);
if (!outDir || names.length === 0) {
  console.error('usage: node render_pictures.mjs WORK_DIR WEB_BUILD_DIR OUT_DIR NAME..');
  process.exit(2);
}
const width = 400;
const height = 300;
// Where each shape reads best from: the view direction (towards the camera) and up.
const views = {
  fertility: { direction: [0.45, 0.3, 1], up: [0, 1, 0] },
  '3holes': { direction: [0.2, 0.35, 1], up: [0, 1, 0] },
  spot: { direction: [0.8, 0.3, -1], up: [0, 1, 0] },
};
const pictures = [
  ['original', (n) => `${n}.glb`, { surface: true, contours: false, graph: false, wireframe: false }],
  ['regions', (n) => `${n}_graph.glb`, { surface: true, contours: false, graph: false, wireframe: false }],
  ['graph', (n) => `${n}_graph.glb`, { surface: false, contours: true, graph: true, wireframe: false }],
  ['sketch', (n) => `${n}.erg`, { surface: true, contours: false, graph: false, wireframe: false }],
];
const wasm = existsSync(join(webBuild, 'ergc_decoder.js'));
if (!wasm) {
  console.error(`render_pictures: no WebAssembly decoder in ${webBuild}: ` +
                'the sketches are shown from their native decode (NAME_sketch.glb)');
}

const server = await serveViewer({ webBuild, extra: { '/files/': work } });
const browser = await launchBrowser({ width, height });
const failures = [];
try {
  const page = await browser.newPage();
  page.on('console', (message) => {
    if (message.type() === 'error') failures.push(`console: ${message.text()}`);
  });
  page.on('pageerror', (error) => failures.push(`page: ${error.message}`));
  await page.goto(`${server.url}?bare`, { waitUntil: 'load' });
  await page.waitForFunction(() => window.ergcViewer !== undefined);
  const rows = [];
  for (const name of names) {
    const json = (suffix) => JSON.parse(readFileSync(join(work, `${name}${suffix}.json`), 'utf8'));
    const info = json('_info');
    const graph = json('_graph');
    const sketch = json('_sketch');
    const captions = [];
    for (const [kind, fileOf, toggles] of pictures) {
      const file = kind === 'sketch' && !wasm ? `${name}_sketch.glb` : fileOf(name);
      await page.evaluate((t) => window.ergcViewer.setToggles(t), toggles);
      await page.evaluate((v) => window.ergcViewer.setView(v), views[name] ?? {});
      const facts = await page.evaluate((url) => window.ergcViewer.load(url),
                                        `${server.url}files/${file}`);
      if (facts.error) throw new Error(`${file}: ${facts.error}`);
      const out = join(outDir, `${name}_${kind}.png`);
      await page.evaluate(() => window.ergcViewer.render());
      await (await page.$('#canvas')).screenshot({ path: out });
      const bytes = statSync(join(work, fileOf(name))).size.toLocaleString('en-US');
      const kept = sketch.topology_ok ? ', kept' : ', NOT kept';
      captions.push({
        original: `${bytes} B GLB, genus ${info.genus}`,
        regions: `T\\*: ${graph.nodes.total} critical regions`,
        graph: `${graph.nodes.total} nodes, ${graph.loops} loops`,
        sketch: `${bytes} B .erg, genus ${sketch.genus}${kept}`,
      }[kind]);
      console.error(`${relative(process.cwd(), out)}: ${statSync(out).size} bytes`);
    }
    rows.push({ name, captions });
  }
  console.log('| | original | T\\* by region type | contours and graph | decoded sketch |');
  console.log('|---|---|---|---|---|');
  for (const { name, captions } of rows) {
    const cells = pictures.map(([kind], i) =>
      `<img src="docs/images/${name}_${kind}.png" width="180" alt="${name}, ${kind}"><br>${captions[i]}`);
    console.log(`| ${name} | ${cells.join(' | ')} |`);
  }
} finally {
  await browser.close();
  await server.close();
}
if (failures.length) {
  console.error(failures.join('\n'));
  process.exit(1);
}
