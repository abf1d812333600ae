// ergc's WebAssembly decoder as an ES module: .erg bytes -> a closed surface
// with its topology check, in a browser, a Web Worker or node.
//
//   import { createErgcDecoder } from './ergc_decoder.js';
//   const ergc = await createErgcDecoder();
//   const r = ergc.decode(new Uint8Array(await (await fetch('f.erg')).arrayBuffer()), 'f.erg');
//   // r.positions Float32Array (x y z per vertex), r.indices Uint32Array (3 per
//   // triangle), r.normals Float32Array (area-weighted), r.genus, r.components,
//   // r.original_genus, r.topology_ok, ... (the keys of `ergc decode --json`),
//   // r.decodeSeconds (ergc::decode's own time, as the CLI's `seconds`), and
//   // the sketch's own geometry, in the original's coordinates:
//   // r.contours [{points: Float32Array x y z ..., closed: true, height}]
//   //   every stored section, its height along the sketch's direction;
//   // r.nodes [{position: [x, y, z], type}] the graph's nodes, type one of
//   //   'min' 'max' 'saddle' 'degenerate' 'handle_like' 'macro' (`ergc graph --json`);
//   // r.arcs [[i, j]] the graph's arcs, lower and upper node indices.
//
// A corrupt or unreadable sketch throws an ErgcError whose message is the
// line `ergc decode` prints after "ergc: error: ", and whose code is its exit
// code (3 corrupt input; also as exitCode); the decoder stays usable afterwards.
import createErgcModule from './ergc_wasm.js';

export class ErgcError extends Error {
  constructor(message, code) {
    super(message);
    this.name = 'ErgcError';
    this.code = code;
    this.exitCode = code; // as ErgcWorkerError names it
  }
}

// Node's fetch cannot read a local file, so there the .wasm is read here
// and handed over; a page or worker fetches it beside ergc_wasm.js.
async function nodeWasmBinary() {
  if (typeof process === 'undefined' || !process.versions || !process.versions.node) return undefined;
  const { readFile } = await import('node:fs/promises');
  return readFile(new URL('./ergc_wasm.wasm', import.meta.url));
}

export async function createErgcDecoder() {
  const wasmBinary = await nodeWasmBinary();
  const module = await createErgcModule(wasmBinary ? { wasmBinary } : {});
  return {
    decode(bytes, name = 'sketch.erg') {
      if (!(bytes instanceof Uint8Array)) {
        throw new TypeError('ergc.decode needs a Uint8Array of .erg bytes');
      }
      const result = module.decode(bytes, String(name));
      if (result.error !== undefined) throw new ErgcError(result.error, result.code);
      return result;
    },
  };
}
