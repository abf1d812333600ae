// The ergc viewer: an .erg sketch (decoded by the WebAssembly decoder) or a
// GLB, smooth-shaded under orbit controls, with its contours, its graph and
// its wireframe on toggles and a panel of facts; two files side by side under
// one camera. A test or a script drives it through window.ergcViewer:
//   await ergcViewer.load(urlOrBytes, name, slot)  -> the panel's facts
//   ergcViewer.setToggles({surface, contours, graph, wireframe})
//   ergcViewer.setView({direction: [x, y, z], up: [x, y, z]})
import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import { DRACOLoader } from 'three/addons/loaders/DRACOLoader.js';
import { GLTFLoader } from 'three/addons/loaders/GLTFLoader.js';
import { LineMaterial } from 'three/addons/lines/LineMaterial.js';
import { LineSegments2 } from 'three/addons/lines/LineSegments2.js';
import { LineSegmentsGeometry } from 'three/addons/lines/LineSegmentsGeometry.js';
import { MeshoptDecoder } from 'three/addons/libs/meshopt_decoder.module.js';
import { meshTopology } from './mesh_topology.js';
import { decodeSketch } from './sketch_decoder.js';

// The colours `ergc graph -o .glb` writes (graph_export/graph_glb.cpp), linear RGB.
const NODE_COLORS = {
  min: [0.15, 0.35, 0.85],
  max: [0.85, 0.15, 0.15],
  saddle: [0.15, 0.7, 0.3],
  degenerate: [0.6, 0.3, 0.75],
  handle_like: [0.95, 0.6, 0.1],
  macro: [0.1, 0.65, 0.75],
};
const CONTOUR_COLOR = [0.1, 0.1, 0.1];
const ARC_COLOR = [1, 0.85, 0.2];
const NODE_PIXELS = 11;
const ARC_PIXELS = 3;
const BACKGROUND = 0xf3f4f6;

const canvas = document.getElementById('canvas');
const views = document.getElementById('views');
const renderer = new THREE.WebGLRenderer({ canvas, antialias: true, preserveDrawingBuffer: true });
renderer.setPixelRatio(window.devicePixelRatio);
renderer.setClearColor(BACKGROUND);
renderer.setScissorTest(true);

const camera = new THREE.PerspectiveCamera(35, 1, 0.01, 100);
const controls = new OrbitControls(camera, canvas);
controls.enableDamping = false;
controls.addEventListener('change', () => render());
// Where the camera looks from (towards it) and which way is up; setView changes them.
const view = {
  direction: new THREE.Vector3(0.45, 0.3, 1).normalize(),
  up: new THREE.Vector3(0, 1, 0),
};

const toggles = {};
for (const name of ['surface', 'contours', 'graph', 'wireframe']) {
  toggles[name] = document.getElementById(name);
  toggles[name].addEventListener('change', () => applyToggles());
}

// What the surface of an .erg, or a GLB mesh of one colour, is drawn with, so
// an original and its sketch side by side look alike.
function surfaceMaterial() {
  return new THREE.MeshStandardMaterial({
    color: 0xc9d2de, roughness: 0.55, metalness: 0.0,
    polygonOffset: true, polygonOffsetFactor: 1, polygonOffsetUnits: 1,
  });
}

// A round point sprite, so graph nodes read as dots.
const discTexture = (() => {
  const size = 64;
  const disc = document.createElement('canvas');
  disc.width = disc.height = size;
  const g = disc.getContext('2d');
  g.fillStyle = '#fff';
  g.beginPath();
  g.arc(size / 2, size / 2, size / 2 - 2, 0, 2 * Math.PI);
  g.fill();
  g.strokeStyle = '#000';
  g.lineWidth = 5;
  g.stroke();
  return new THREE.CanvasTexture(disc);
})();

function pointsMaterial(color) {
  const material = new THREE.PointsMaterial({
    size: NODE_PIXELS, sizeAttenuation: false, map: discTexture, alphaTest: 0.5,
    depthTest: false, vertexColors: color === undefined,
  });
  if (color !== undefined) material.color.copy(color);
  return material;
}

// The graph's arcs as lines ARC_PIXELS wide (WebGL draws plain lines one
// pixel wide), over the surface; `positions` hold two points per segment.
const arcMaterials = new Set();  // their resolution follows the viewport
function arcLines(positions, color) {
  const geometry = new LineSegmentsGeometry().setPositions(positions);
  const material = new LineMaterial({ color, linewidth: ARC_PIXELS, depthTest: false });
  arcMaterials.add(material);
  const lines = new LineSegments2(geometry, material);
  lines.renderOrder = 1;
  lines.userData.layer = 'graph';
  return lines;
}

// The segments of a line object's geometry, two points each, in its frame.
function segmentPositions(line) {
  const position = line.geometry.attributes.position;
  const index = line.geometry.index;
  const count = index ? index.count : position.count;
  const at = (i) => (index ? index.getX(i) : i);
  const out = [];
  for (let i = 0; i + 1 < count; i += line.isLineSegments ? 2 : 1) {
    out.push(position.getX(at(i)), position.getY(at(i)), position.getZ(at(i)),
             position.getX(at(i + 1)), position.getY(at(i + 1)), position.getZ(at(i + 1)));
  }
  if (line.isLineLoop && count > 2) {
    out.push(...out.slice(-3), ...out.slice(0, 3));
  }
  return out;
}

// One file's view: its scene (in layers the toggles show and hide), its
// panel and its facts.
class Slot {
  constructor(index) {
    this.panel = document.getElementById(`panel-${index}`);
    this.scene = new THREE.Scene();
    this.scene.add(new THREE.HemisphereLight(0xffffff, 0x6a6f78, 1.6));
    this.light = new THREE.DirectionalLight(0xffffff, 1.8);
    this.scene.add(this.light, this.light.target);
    this.content = null;
    this.layers = { surface: [], contours: [], graph: [], wireframe: [] };
    this.facts = null;
    this.loading = 0;  // the latest load's number: an older one finishing is dropped
  }

  clear() {
    if (this.content) {
      this.scene.remove(this.content);
      this.content.traverse((object) => {
        object.geometry?.dispose();
        arcMaterials.delete(object.material);
      });
    }
    this.content = null;
    this.layers = { surface: [], contours: [], graph: [], wireframe: [] };
  }

  // Gives the content its layers: surfaces get a wireframe overlay as a
  // child (shown by the wireframe toggle even when the surface is hidden).
  show(content) {
    this.clear();
    this.content = content;
    content.updateMatrixWorld(true);
    content.traverse((object) => {
      if (object.userData.layer) this.layers[object.userData.layer].push(object);
    });
    for (const surface of this.layers.surface) {
      const wire = new THREE.LineSegments(
        new THREE.WireframeGeometry(surface.geometry),
        new THREE.LineBasicMaterial({ color: 0x20242b, transparent: true, opacity: 0.35 }),
      );
      surface.add(wire);
      this.layers.wireframe.push(wire);
    }
    this.scene.add(content);
  }
}

const slots = [new Slot(0), new Slot(1)];

function applyToggles() {
  for (const slot of slots) {
    if (!slot.content) continue;
    for (const surface of slot.layers.surface) surface.material.visible = toggles.surface.checked;
    for (const name of ['contours', 'graph', 'wireframe']) {
      for (const object of slot.layers[name]) object.visible = toggles[name].checked;
    }
  }
  render();
}

function resize() {
  const width = Math.max(1, views.clientWidth);
  const height = Math.max(1, views.clientHeight);
  renderer.setSize(width, height, false);
}

function render() {
  resize();
  const width = canvas.width / renderer.getPixelRatio();
  const height = canvas.height / renderer.getPixelRatio();
  const shown = slots[1].content || slots[1].facts ? 2 : 1;
  document.getElementById('divider').hidden = shown === 1;
  camera.aspect = width / shown / height;
  camera.updateProjectionMatrix();
  for (const material of arcMaterials) material.resolution.set(width / shown, height);
  for (let i = 0; i < shown; ++i) {
    const slot = slots[i];
    // The key light comes from above the camera, so shapes read from their shading.
    const lift = camera.position.distanceTo(controls.target) * 0.5;
    slot.light.position.copy(camera.position).addScaledVector(camera.up, lift);
    slot.light.target.position.copy(controls.target);
    const left = Math.round((width * i) / shown);
    const right = Math.round((width * (i + 1)) / shown);
    renderer.setViewport(left, 0, right - left, height);
    renderer.setScissor(left, 0, right - left, height);
    renderer.render(slot.scene, camera);
  }
}

// Puts the camera on the view direction, centred on the loaded files'
// extent across the view and close enough for them to fill it.
function frame() {
  const points = [];
  for (const slot of slots) {
    if (!slot.content) continue;
    slot.content.updateMatrixWorld(true);
    slot.content.traverse((object) => {
      const position = object.geometry?.attributes.position;
      // (wide lines hold a template quad, their ends lie inside the shape)
      if (!position || object.userData.layer === undefined || object.isLineSegments2) return;
      const stride = Math.max(1, Math.floor(position.count / 20000));  // enough to frame
      for (let i = 0; i < position.count; i += stride) {
        const p = new THREE.Vector3().fromBufferAttribute(position, i);
        points.push(p.applyMatrix4(object.matrixWorld));
      }
    });
  }
  if (points.length === 0) return render();
  resize();
  const shown = slots[1].content || slots[1].facts ? 2 : 1;
  const tanY = Math.tan(THREE.MathUtils.degToRad(camera.fov / 2));
  const tanX = tanY * (canvas.width / shown / canvas.height);
  // The view's axes: w towards the camera, u to the right, v up.
  const w = view.direction.clone();
  const u = new THREE.Vector3().crossVectors(view.up, w).normalize();
  const v = new THREE.Vector3().crossVectors(w, u);
  const low = new THREE.Vector3(Infinity, Infinity, Infinity);
  const high = new THREE.Vector3(-Infinity, -Infinity, -Infinity);
  for (const p of points) {
    const q = new THREE.Vector3(p.dot(u), p.dot(v), p.dot(w));
    low.min(q);
    high.max(q);
  }
  const middle = low.clone().add(high).multiplyScalar(0.5);
  let distance = 0;
  for (const p of points) {
    const du = Math.abs(p.dot(u) - middle.x);
    const dv = Math.abs(p.dot(v) - middle.y);
    distance = Math.max(distance, p.dot(w) - middle.z + Math.max(du / tanX, dv / tanY));
  }
  distance *= 1.06;  // a margin
  const centre = u.multiplyScalar(middle.x).addScaledVector(v, middle.y);
  centre.addScaledVector(w, middle.z);
  camera.up.copy(view.up);
  camera.position.copy(centre).addScaledVector(w, distance);
  const size = high.clone().sub(low).length();
  camera.near = Math.max(distance - size, distance / 100);
  camera.far = distance + size * 2;
  controls.target.copy(centre);
  controls.update();
  render();
}

// --- loading --------------------------------------------------------------

function lineSegments(positions, color, layer) {
  const geometry = new THREE.BufferGeometry();
  geometry.setAttribute('position', new THREE.Float32BufferAttribute(positions, 3));
  const lines = new THREE.LineSegments(
    geometry, new THREE.LineBasicMaterial({ color: new THREE.Color(...color) }),
  );
  lines.userData.layer = layer;
  return lines;
}

// The decoded sketch: its surface, its contours and its graph (nodes
// coloured by type, arcs from node to node).
function sketchContent(r) {
  const group = new THREE.Group();
  const geometry = new THREE.BufferGeometry();
  geometry.setAttribute('position', new THREE.BufferAttribute(new Float32Array(r.positions), 3));
  geometry.setAttribute('normal', new THREE.BufferAttribute(new Float32Array(r.normals), 3));
  geometry.setIndex(new THREE.BufferAttribute(new Uint32Array(r.indices), 1));
  const surface = new THREE.Mesh(geometry, surfaceMaterial());
  surface.userData.layer = 'surface';
  group.add(surface);

  const contour = [];
  for (const { points, closed } of r.contours) {
    const n = points.length / 3;
    for (let i = 0; i < (closed ? n : n - 1); ++i) {
      const j = (i + 1) % n;
      contour.push(points[3 * i], points[3 * i + 1], points[3 * i + 2],
                   points[3 * j], points[3 * j + 1], points[3 * j + 2]);
    }
  }
  if (contour.length) group.add(lineSegments(contour, CONTOUR_COLOR, 'contours'));

  if (r.nodes.length) {
    const arcs = r.arcs.flatMap(([i, j]) => [...r.nodes[i].position, ...r.nodes[j].position]);
    group.add(arcLines(arcs, new THREE.Color(...ARC_COLOR)));
    const geometryOfNodes = new THREE.BufferGeometry();
    geometryOfNodes.setAttribute('position', new THREE.Float32BufferAttribute(
      r.nodes.flatMap((node) => node.position), 3));
    geometryOfNodes.setAttribute('color', new THREE.Float32BufferAttribute(
      r.nodes.flatMap((node) => NODE_COLORS[node.type] ?? [1, 1, 1]), 3));
    const nodes = new THREE.Points(geometryOfNodes, pointsMaterial());
    nodes.userData.layer = 'graph';
    nodes.renderOrder = 2;
    group.add(nodes);
  }
  return group;
}

async function gltfLoader() {
  const loader = new GLTFLoader();
  const draco = new DRACOLoader();
  draco.setDecoderPath(new URL('./three/examples/jsm/libs/draco/', import.meta.url).href);
  loader.setDRACOLoader(draco);
  loader.setMeshoptDecoder(MeshoptDecoder);
  // ERGC_sketch: a GLB carrying a sketch shows the surface decoded from it
  // (web/ERGCLoaderPlugin.js, served with the web build under ./ergc/, and
  // the same worker as .erg files); without the build every other GLB opens.
  const plugin = await import(new URL('./ergc/ERGCLoaderPlugin.js', import.meta.url).href).catch(
    () => null,
  );
  if (plugin) {
    const decoder = { decode: decodeSketch };
    loader.register((parser) => new plugin.ERGCLoaderPlugin(parser, { decoder }));
  }
  return loader;
}
let loader = null;  // a promise of the loader, made once

// A GLB as written: meshes of one colour get the viewer's surface material;
// vertex colours (T* by region), textures, lines and points stay as they are.
// Lines named "contours" are the contours layer, other lines and points the graph.
function glbContent(gltf) {
  const content = gltf.scene;
  const graphLines = [];
  content.traverse((object) => {
    if (object.isPoints) {
      const color = object.material.color.clone();
      object.material = pointsMaterial(object.geometry.attributes.color ? undefined : color);
      object.renderOrder = 2;
      object.userData.layer = 'graph';
    } else if (object.isLine) {
      const contour = /contour/i.test(object.name) || /contour/i.test(object.parent?.name ?? '');
      object.userData.layer = contour ? 'contours' : 'graph';
      if (!contour) graphLines.push(object);
    } else if (object.isMesh) {
      const keeps = object.geometry.attributes.color || object.material.map;
      if (!keeps) object.material = surfaceMaterial();
      object.material.polygonOffset = true;
      object.material.polygonOffsetFactor = 1;
      object.material.polygonOffsetUnits = 1;
      if (!object.geometry.attributes.normal) object.geometry.computeVertexNormals();
      object.userData.layer = 'surface';
    }
  });
  for (const line of graphLines) {
    const wide = arcLines(segmentPositions(line), line.material.color);
    wide.name = line.name;
    wide.applyMatrix4(line.matrix);
    line.parent.add(wide);
    line.removeFromParent();
  }
  return content;
}

// The surfaces' triangles and topology, in world coordinates (node transforms applied).
function surfaceFacts(content) {
  const positions = [];
  const indices = [];
  content.updateMatrixWorld(true);
  content.traverse((object) => {
    if (!object.isMesh || object.userData.layer !== 'surface') return;
    const position = object.geometry.attributes.position;
    const first = positions.length / 3;
    const p = new THREE.Vector3();
    for (let v = 0; v < position.count; ++v) {
      p.fromBufferAttribute(position, v).applyMatrix4(object.matrixWorld);
      positions.push(p.x, p.y, p.z);
    }
    const index = object.geometry.index;
    const count = index ? index.count : position.count;
    for (let i = 0; i < count; ++i) indices.push(first + (index ? index.getX(i) : i));
  });
  return { triangles: indices.length / 3, ...meshTopology(positions, indices) };
}

// The ERGC_sketch extension's record of the original's topology, if any.
function recordedOriginal(json) {
  for (const mesh of json.meshes ?? []) {
    const sketch = mesh.extensions?.ERGC_sketch;
    if (sketch) return { genus: sketch.originalGenus, components: sketch.originalComponents };
  }
  return null;
}

async function parseGlb(bytes) {
  loader ??= gltfLoader();
  const gltf = await loader;
  const buffer = bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.byteLength);
  return new Promise((resolve, reject) => {
    gltf.parse(buffer, '', resolve, (error) =>
      reject(error instanceof Error ? error : new Error(String(error))));
  });
}

function kindOf(bytes, name) {
  const magic = String.fromCharCode(...bytes.subarray(0, 4));
  if (magic === 'glTF') return 'glb';
  if (magic === 'ERG\x1a') return 'erg';
  if (/\.erg$/i.test(name)) return 'erg';
  if (/\.glb$/i.test(name)) return 'glb';
  return null;
}

async function bytesOf(source) {
  if (typeof source === 'string' || source instanceof URL) {
    const response = await fetch(source);
    if (!response.ok) throw new Error(`${source}: HTTP ${response.status}`);
    return new Uint8Array(await response.arrayBuffer());
  }
  if (source instanceof Blob) return new Uint8Array(await source.arrayBuffer());
  if (source instanceof ArrayBuffer) return new Uint8Array(source);
  if (ArrayBuffer.isView(source)) {
    return new Uint8Array(source.buffer, source.byteOffset, source.byteLength);
  }
  throw new TypeError('ergcViewer.load takes a URL, a File/Blob, an ArrayBuffer or a Uint8Array');
}

function nameOf(source) {
  if (source instanceof File) return source.name;
  if (typeof source === 'string' || source instanceof URL) {
    return decodeURIComponent(String(source).split(/[?#]/)[0].split('/').pop()) || 'file';
  }
  return 'file';
}

async function decodeFile(bytes, name) {
  const kind = kindOf(bytes, name);
  if (kind === 'erg') {
    const r = await decodeSketch(bytes, name);
    const content = sketchContent(r);
    const measured = surfaceFacts(content);
    return {
      content,
      facts: {
        kind, triangles: r.indices.length / 3, genus: r.genus, components: r.components,
        genusPerComponent: measured.genusPerComponent, closed: measured.closed,
        topology_ok: r.topology_ok, original_genus: r.original_genus,
        original_components: r.original_components ?? null, decodeSeconds: r.decodeSeconds,
        contours: r.contours.length, nodes: r.nodes.length,
      },
    };
  }
  if (kind === 'glb') {
    const start = performance.now();
    const gltf = await parseGlb(bytes);
    const decodeSeconds = (performance.now() - start) / 1000;
    const content = glbContent(gltf);
    const measured = surfaceFacts(content);
    const original = recordedOriginal(gltf.parser.json);
    let contours = 0;
    let nodes = 0;
    content.traverse((object) => {
      if (object.userData.layer === 'contours') contours += 1;
      if (object.isPoints) nodes += object.geometry.attributes.position.count;
    });
    return {
      content,
      facts: {
        kind, triangles: measured.triangles, genus: measured.genus,
        components: measured.components, genusPerComponent: measured.genusPerComponent,
        closed: measured.closed,
        topology_ok: original
          ? measured.genus === original.genus && measured.components === original.components
          : null,
        original_genus: original?.genus ?? null, original_components: original?.components ?? null,
        decodeSeconds, contours, nodes,
      },
    };
  }
  throw new Error(`${name}: neither an .erg sketch nor a GLB ` +
                  '(its first bytes are not "ERG\\x1a" or "glTF")');
}

// --- the panel ------------------------------------------------------------

const escapeHtml = (text) => String(text).replace(/[&<>"]/g, (c) => `&#${c.charCodeAt(0)};`);
const count = (n) => Number(n).toLocaleString('en-US');

function genusText(facts) {
  if (!facts.closed && facts.kind === 'glb') return 'not a closed surface';
  const list = facts.genusPerComponent;
  if (list.length === 1) return `${list[0]}`;
  return `${list.join(' + ')} (${list.length} components)`;
}

function topologyText(facts) {
  if (facts.topology_ok === null) return '<span>no original recorded</span>';
  const original = `original: genus ${facts.original_genus}` +
    (facts.original_components != null ? `, ${facts.original_components} component(s)` : '');
  return facts.topology_ok
    ? `<span class="ok">kept (${original})</span>`
    : `<span class="bad">NOT kept (${original})</span>`;
}

function showPanel(slot, name, facts) {
  slot.panel.hidden = false;
  if (facts === undefined) {
    slot.panel.innerHTML = `<div class="name">${escapeHtml(name)}</div><div>decoding…</div>`;
    return;
  }
  const rows = facts.error
    ? `<div class="error">${escapeHtml(facts.error)}</div>`
    : `<table>
        <tr><th>bytes</th><td>${count(facts.bytes)}</td></tr>
        <tr><th>triangles</th><td>${count(facts.triangles)}</td></tr>
        <tr><th>decode</th><td>${(facts.decodeSeconds * 1000).toFixed(0)} ms</td></tr>
        <tr><th>genus</th><td>${genusText(facts)}</td></tr>
        <tr><th>topology</th><td>${topologyText(facts)}</td></tr>
      </table>`;
  slot.panel.innerHTML = `<div class="name">${escapeHtml(name)}</div>${rows}`;
}

// Loads a file into a slot (0 left, 1 right) and resolves to the panel's
// facts; a file that fails resolves too, with `error` set and shown.
async function load(source, name = nameOf(source), slotIndex = 0) {
  const slot = slots[slotIndex];
  const ticket = ++slot.loading;
  showPanel(slot, name);
  let facts;
  let content = null;
  try {
    const bytes = await bytesOf(source);
    const decoded = await decodeFile(bytes, name);
    content = decoded.content;
    facts = { name, bytes: bytes.length, error: null, ...decoded.facts };
  } catch (error) {
    facts = {
      name, bytes: null, triangles: null, genus: null, components: null, topology_ok: null,
      original_genus: null, decodeSeconds: null, error: error?.message ?? String(error),
    };
  }
  if (ticket !== slot.loading) return facts;  // a newer load owns the slot
  slot.facts = facts;
  if (content) slot.show(content);
  else slot.clear();
  showPanel(slot, name, facts);
  applyToggles();
  frame();
  return facts;
}

function unload(slotIndex) {
  const slot = slots[slotIndex];
  ++slot.loading;
  slot.clear();
  slot.facts = null;
  slot.panel.hidden = true;
  frame();
}

// --- page wiring ----------------------------------------------------------

for (const [id, slotIndex] of [['open-left', 0], ['open-right', 1]]) {
  document.getElementById(id).addEventListener('change', (event) => {
    const file = event.target.files[0];
    if (file) load(file, file.name, slotIndex);
    event.target.value = '';
  });
}
views.addEventListener('dragover', (event) => event.preventDefault());
views.addEventListener('drop', (event) => {
  event.preventDefault();
  const files = [...event.dataTransfer.files];
  if (files.length >= 2) {
    load(files[0], files[0].name, 0);
    load(files[1], files[1].name, 1);
  } else if (files.length === 1) {
    const right = slots[1].facts && event.offsetX > views.clientWidth / 2;
    load(files[0], files[0].name, right ? 1 : 0);
  }
});
new ResizeObserver(() => frame()).observe(views);
if (new URLSearchParams(location.search).has('bare')) document.body.classList.add('bare');
render();

window.ergcViewer = {
  load,
  unload,
  setToggles(values) {
    for (const [name, on] of Object.entries(values)) {
      if (!toggles[name]) throw new Error(`no toggle "${name}" (${Object.keys(toggles)})`);
      toggles[name].checked = Boolean(on);
    }
    applyToggles();
  },
  setView({ direction, up } = {}) {
    if (direction) view.direction.set(...direction).normalize();
    if (up) view.up.set(...up).normalize();
    frame();
  },
  facts: () => slots.map((slot) => slot.facts),
  render,
};
