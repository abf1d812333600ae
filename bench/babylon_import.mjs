// Babylon.js's glTF loader on GLB files, in headless chromium (the harness
// of tests/browser/): per file, the triangles and the world bounding box
// Babylon imports, or its error. Babylon's meshopt and Draco decoders come
// from three's copies (the same meshoptimizer and Google Draco builds it
// would fetch from its CDN): MeshoptDecoder as the global it expects, Draco
// by DracoDecoder.DefaultConfiguration. Prints one JSON object.
// Usage: node bench/babylon_import.mjs BABYLON_DIR FILE...   (bench/gltf_clients.sh babylon)
//   BABYLON_DIR holds the npm packages babylonjs/ and babylonjs-loaders/.
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { launchBrowser, nodeModules, openPage, startServer } from '../tests/browser/harness.mjs';

const [babylonDir, ...files] = process.argv.slice(2);
const page = fs.mkdtempSync(path.join(os.tmpdir(), 'ergc-babylon-'));
const filesDir = fs.mkdtempSync(path.join(os.tmpdir(), 'ergc-babylon-files-'));
for (const f of files) fs.copyFileSync(f, path.join(filesDir, path.basename(f)));
fs.writeFileSync(path.join(page, 'empty.js'), '// MeshoptDecoder is set by the page\n');
const draco = '/three/examples/jsm/libs/draco/gltf';
fs.writeFileSync(path.join(page, 'index.html'), `<!doctype html><html><body>
<script src="/babylon/babylon.js"></script>
<script src="/loaders/babylonjs.loaders.min.js"></script>
<script type="module">
import { MeshoptDecoder } from '/three/examples/jsm/libs/meshopt_decoder.module.js';
window.MeshoptDecoder = MeshoptDecoder;
BABYLON.MeshoptCompression.Configuration = { decoder: { url: '/page/empty.js' } };
BABYLON.DracoDecoder.DefaultConfiguration = {
  wasmUrl: '${draco}/draco_wasm_wrapper.js', wasmBinaryUrl: '${draco}/draco_decoder.wasm',
  fallbackUrl: '${draco}/draco_decoder.js' };
window.importGlb = async (name) => {
  const engine = new BABYLON.NullEngine();
  const scene = new BABYLON.Scene(engine);
  scene.useRightHandedSystem = true;  // glTF's axes, no conversion node
  try {
    const result = await BABYLON.SceneLoader.ImportMeshAsync('', '/files/', name, scene);
    let triangles = 0, normals = false;
    for (const mesh of result.meshes) {
      if (!mesh.getTotalIndices || mesh.getTotalIndices() === 0) continue;
      triangles += mesh.getTotalIndices() / 3;
      normals = normals || mesh.isVerticesDataPresent(BABYLON.VertexBuffer.NormalKind);
    }
    const { min, max } = result.meshes[0].getHierarchyBoundingVectors(true);
    return { triangles, normals, min: [min.x, min.y, min.z], max: [max.x, max.y, max.z] };
  } catch (e) {
    return { error: String(e && e.message ? e.message : e).split('\\n')[0] };
  } finally {
    scene.dispose();
    engine.dispose();
  }
};
window.ready = true;
</script></body></html>`);

const server = await startServer({ '/babylon/': path.join(babylonDir, 'babylonjs'),
                                   '/loaders/': path.join(babylonDir, 'babylonjs-loaders'),
                                   '/three/': path.join(nodeModules, 'three'),
                                   '/files/': filesDir, '/page/': page });
const browser = await launchBrowser();
try {
  const { page: tab } = await openPage(browser, `${server.origin}/page/index.html`);
  await tab.waitForFunction('window.ready === true', { timeout: 60000 });
  const report = {};
  for (const f of files) report[f] = await tab.evaluate((n) => window.importGlb(n), path.basename(f));
  console.log(JSON.stringify(report));
} finally {
  await browser.close();
  await server.close();
  fs.rmSync(page, { recursive: true, force: true });
  fs.rmSync(filesDir, { recursive: true, force: true });
}
