// A three.js GLTFLoader plugin for the ERGC_sketch extension: a mesh that
// carries an ergc shape sketch (the .erg bytes in a buffer view) is shown as
// the surface ergc's WebAssembly decoder rebuilds from it.
//
//   import { GLTFLoader } from 'three/addons/loaders/GLTFLoader.js';
//   import { ERGCLoaderPlugin } from './ERGCLoaderPlugin.js';
//   const loader = new GLTFLoader();
//   loader.register((parser) => new ERGCLoaderPlugin(parser));             // a shared Web Worker
//   loader.register((parser) => new ERGCLoaderPlugin(parser, { decoder })); // or your decoder
//
// `decoder` is anything with decode(Uint8Array, name) returning the result
// of web/ergc_decoder.js, or a promise of it: an ErgcWorkerDecoder
// (ergc_worker_client.js) or createErgcDecoder()'s decoder (the main thread).
// Without one, every loader shares one ErgcWorkerDecoder of the
// ergc_worker.js beside this file.
//
// The mesh object returned is a THREE.Mesh of the decoded surface (indexed,
// with its normals), the material of the mesh's first primitive (glTF's
// default material when it has none), and in userData: genus, components,
// original_genus, topology_ok, triangles, decodeSeconds, and sketch
// {contours, nodes, arcs} (the stored sections and graph, web/ergc_decoder.js).
// The surface is in the coordinates of the original, which are those of the
// file's primitives after the transform of the node that shows the mesh (a
// compact GLB's dequantizing scale and offset), so the plugin gives the
// geometry that node's inverse transform and the surface lands where the
// primitives would.
//
// When the sketch cannot be used (corrupt, refused, a mesh shown by nodes of
// different transforms): with ERGC_sketch in extensionsUsed only, the mesh
// in the file is loaded instead (with a console warning); with it in
// extensionsRequired (a sketch-only GLB, no mesh to fall back to) the load
// fails with the decoder's message.
import { BufferAttribute, BufferGeometry, FrontSide, Matrix4, Mesh, MeshStandardMaterial,
  Quaternion, Vector3 } from 'three';

import { ErgcWorkerDecoder } from './ergc_worker_client.js';

export const ERGC_SKETCH = 'ERGC_sketch';

let sharedDecoder = null;

// The local transform of a glTF node as a Matrix4.
function nodeMatrix(node) {
  if (node.matrix !== undefined) return new Matrix4().fromArray(node.matrix);
  return new Matrix4().compose(
    new Vector3().fromArray(node.translation ?? [0, 0, 0]),
    new Quaternion().fromArray(node.rotation ?? [0, 0, 0, 1]),
    new Vector3().fromArray(node.scale ?? [1, 1, 1]));
}

export class ERGCLoaderPlugin {
  constructor(parser, { decoder } = {}) {
    this.parser = parser;
    this.name = ERGC_SKETCH;
    this.decoder = decoder ?? null;
  }

  loadMesh(meshIndex) {
    const json = this.parser.json;
    const meshDef = json.meshes[meshIndex];
    const extension = meshDef.extensions?.[ERGC_SKETCH];
    if (extension === undefined) return null;
    const required = (json.extensionsRequired ?? []).includes(ERGC_SKETCH);
    return this._decodedMesh(meshIndex, meshDef, extension).catch((error) => {
      if (required) throw error;
      console.warn(`THREE.GLTFLoader: ${error.message}; showing the mesh in the file instead`);
      return this.parser.loadMesh(meshIndex);
    });
  }

  async _decodedMesh(meshIndex, meshDef, extension) {
    const where = `mesh ${meshIndex} (ERGC_sketch)`;
    const placement = this._inverseNodeTransform(meshIndex, where);
    const bytes = await this._sketchBytes(extension, where);
    const decoder = await (this.decoder ?? (sharedDecoder ??= new ErgcWorkerDecoder()));
    const result = await decoder.decode(bytes, where);

    const geometry = new BufferGeometry();
    geometry.setAttribute('position', new BufferAttribute(result.positions, 3));
    geometry.setAttribute('normal', new BufferAttribute(result.normals, 3));
    geometry.setIndex(new BufferAttribute(result.indices, 1));
    if (placement !== null) geometry.applyMatrix4(placement);

    const materialIndex = meshDef.primitives?.[0]?.material;
    const material = materialIndex !== undefined
      ? await this.parser.getDependency('material', materialIndex)
      : new MeshStandardMaterial({ color: 0xffffff, metalness: 1, roughness: 1, side: FrontSide });
    const mesh = new Mesh(geometry, material);
    mesh.name = this.parser.createUniqueName(meshDef.name || `mesh_${meshIndex}`);
    if (typeof meshDef.extras === 'object') Object.assign(mesh.userData, meshDef.extras);
    Object.assign(mesh.userData, {
      genus: result.genus,
      components: result.components,
      original_genus: result.original_genus,
      topology_ok: result.topology_ok,
      triangles: result.faces,
      decodeSeconds: result.decodeSeconds,
      sketch: { contours: result.contours, nodes: result.nodes, arcs: result.arcs },
    });
    this.parser.assignFinalMaterial(mesh);
    this.parser.associations.set(mesh, { meshes: meshIndex, primitives: 0 });
    return mesh;
  }

  // The .erg bytes, after the checks the extension's definition allows.
  async _sketchBytes(extension, where) {
    const views = this.parser.json.bufferViews ?? [];
    const index = extension.bufferView;
    if (!Number.isInteger(index) || index < 0 || index >= views.length) {
      throw new Error(`${where}: bufferView ${index} does not exist`);
    }
    if (views[index].byteLength !== extension.byteLength) {
      throw new Error(`${where}: byteLength ${extension.byteLength} is not the bufferView's ` +
        `${views[index].byteLength}`);
    }
    return new Uint8Array(await this.parser.getDependency('bufferView', index));
  }

  // The inverse of the transform of the nodes that show the mesh, or null
  // when there is none to undo (no node, or the identity).
  _inverseNodeTransform(meshIndex, where) {
    const matrices = (this.parser.json.nodes ?? [])
      .filter((node) => node.mesh === meshIndex).map(nodeMatrix);
    if (matrices.length === 0) return null;
    if (!matrices.every((m) => m.equals(matrices[0]))) {
      throw new Error(`${where}: the mesh is shown by nodes of different transforms, so the ` +
        'decoded surface has no single place');
    }
    if (matrices[0].equals(new Matrix4())) return null;
    if (matrices[0].determinant() === 0) throw new Error(`${where}: its node's transform is singular`);
    return matrices[0].clone().invert();
  }
}
