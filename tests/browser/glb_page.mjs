// window.inspectGlb(url): loads a GLB with GLTFLoader (+ DRACOLoader and
// MeshoptDecoder), renders it and reports what a client sees: triangles of
// the triangle meshes, the world bounding box of their vertices (through the
// node transform, so a quantized file is dequantized), which meshes carry
// normals, the luminance variance of the rendered pixels, and the load time
// (fetch, decode, parse; the first Draco file also fetches its decoder).
import * as THREE from 'three';
import { GLTFLoader } from 'three/addons/loaders/GLTFLoader.js';
import { DRACOLoader } from 'three/addons/loaders/DRACOLoader.js';
import { MeshoptDecoder } from 'three/addons/libs/meshopt_decoder.module.js';

const canvas = document.getElementById('view');
const renderer = new THREE.WebGLRenderer({ canvas, antialias: false });
const target = new THREE.WebGLRenderTarget(canvas.width, canvas.height);
const draco = new DRACOLoader().setDecoderPath('/three/examples/jsm/libs/draco/');
const loader = new GLTFLoader().setDRACOLoader(draco).setMeshoptDecoder(MeshoptDecoder);

function isTriangleMesh(object) {
  return object.isMesh && !object.isLine && !object.isPoints;
}

function renderedVariance(scene, box) {
  const center = box.getCenter(new THREE.Vector3());
  const radius = box.getSize(new THREE.Vector3()).length() / 2;
  const camera = new THREE.PerspectiveCamera(40, 1, radius / 100, radius * 10);
  camera.position.copy(center).add(new THREE.Vector3(0.6, 0.5, 1).normalize().multiplyScalar(3 * radius));
  camera.lookAt(center);
  scene.add(new THREE.HemisphereLight(0xffffff, 0x202020, 1.5));
  const sun = new THREE.DirectionalLight(0xffffff, 2);
  sun.position.copy(camera.position);
  scene.add(sun);
  renderer.setRenderTarget(target);
  renderer.render(scene, camera);
  const pixels = new Uint8Array(target.width * target.height * 4);
  renderer.readRenderTargetPixels(target, 0, 0, target.width, target.height, pixels);
  renderer.setRenderTarget(null);
  let sum = 0;
  let sumSquares = 0;
  const count = target.width * target.height;
  for (let i = 0; i < pixels.length; i += 4) {
    const luminance = 0.2126 * pixels[i] + 0.7152 * pixels[i + 1] + 0.0722 * pixels[i + 2];
    sum += luminance;
    sumSquares += luminance * luminance;
  }
  const mean = sum / count;
  return sumSquares / count - mean * mean;
}

window.inspectGlb = async (url) => {
  const started = performance.now();
  const gltf = await loader.loadAsync(url);
  const loadMs = performance.now() - started;
  const scene = gltf.scene;
  scene.updateMatrixWorld(true);
  let triangles = 0;
  const normals = [];
  const box = new THREE.Box3();
  scene.traverse((object) => {
    if (!isTriangleMesh(object)) return;
    const geometry = object.geometry;
    triangles += (geometry.index ? geometry.index.count : geometry.attributes.position.count) / 3;
    normals.push(geometry.attributes.normal !== undefined);
    // From the vertices, not the accessor bounds GLTFLoader copies.
    geometry.computeBoundingBox();
    box.expandByObject(object, true);
  });
  const variance = box.isEmpty() ? 0 : renderedVariance(scene, box);
  return { triangles, normals, min: box.min.toArray(), max: box.max.toArray(), variance, loadMs };
};
window.pageReady = true;
