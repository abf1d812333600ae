// window.loadGlb(url, how): loads a GLB with GLTFLoader and reports what a
// page sees of its triangle meshes. how: 'plain' (no plugin), 'worker'
// (ERGCLoaderPlugin with its shared Web Worker) or 'main' (the plugin with a
// decoder on the main thread, given to its constructor). A failed load
// resolves to {error, exitCode}.
import * as THREE from 'three';
import { GLTFLoader } from 'three/addons/loaders/GLTFLoader.js';
import { ERGCLoaderPlugin } from '/ergc/ERGCLoaderPlugin.js';
import { createErgcDecoder } from '/ergc/ergc_decoder.js';

const mainThreadDecoder = createErgcDecoder();

function loader(how) {
  const l = new GLTFLoader();
  if (how === 'worker') l.register((parser) => new ERGCLoaderPlugin(parser));
  if (how === 'main') {
    l.register((parser) => new ERGCLoaderPlugin(parser, { decoder: mainThreadDecoder }));
  }
  return l;
}

window.loadGlb = async (url, how) => {
  let gltf;
  try {
    gltf = await loader(how).loadAsync(url);
  } catch (e) {
    return { error: e.message, exitCode: e.exitCode };
  }
  gltf.scene.updateMatrixWorld(true);
  const meshes = [];
  const box = new THREE.Box3();
  gltf.scene.traverse((object) => {
    if (!object.isMesh) return;
    const g = object.geometry;
    const { sketch, ...ergc } = object.userData;
    meshes.push({
      triangles: (g.index ? g.index.count : g.attributes.position.count) / 3,
      normals: g.attributes.normal !== undefined,
      userData: ergc,
      contours: sketch?.contours.length,
      nodes: sketch?.nodes.length,
      arcs: sketch?.arcs.length,
    });
    g.computeBoundingBox();
    box.expandByObject(object, true);
  });
  return { meshes, min: box.min.toArray(), max: box.max.toArray() };
};
window.pageReady = true;
