// A GLB whose EXT_meshopt_compression buffer views are decoded, for the
// Khronos validator, which cannot read compressed buffers: every compressed
// view is replaced by its decoded bytes (meshoptimizer's reference decoder,
// the one three.js ships), every other view is copied, and the extension and
// its fallback buffer are dropped. Accessors, nodes and materials are kept as
// they were written, so the validator checks ergc's accessors (bounds,
// component types, normalization) against the data they describe.
import { MeshoptDecoder } from 'three/examples/jsm/libs/meshopt_decoder.module.js';

const kMagic = 0x46546c67;  // 'glTF'
const kJsonChunk = 0x4e4f534a;
const kBinChunk = 0x004e4942;
const kExtension = 'EXT_meshopt_compression';

function readGlb(bytes) {
  const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  if (bytes.byteLength < 20 || view.getUint32(0, true) !== kMagic) throw new Error('not a GLB');
  let json = null;
  let bin = new Uint8Array(0);
  for (let at = 12; at + 8 <= bytes.byteLength;) {
    const length = view.getUint32(at, true);
    const type = view.getUint32(at + 4, true);
    const data = bytes.subarray(at + 8, at + 8 + length);
    if (type === kJsonChunk) json = JSON.parse(new TextDecoder().decode(data));
    if (type === kBinChunk) bin = data;
    at += 8 + length;
  }
  if (!json) throw new Error('GLB without a JSON chunk');
  return { json, bin };
}

function padded(length) { return (length + 3) & ~3; }

function writeGlb(json, bin) {
  const text = new TextEncoder().encode(JSON.stringify(json));
  const jsonLength = padded(text.length);
  const binLength = padded(bin.length);
  const out = new Uint8Array(12 + 8 + jsonLength + 8 + binLength);
  const view = new DataView(out.buffer);
  view.setUint32(0, kMagic, true);
  view.setUint32(4, 2, true);
  view.setUint32(8, out.length, true);
  view.setUint32(12, jsonLength, true);
  view.setUint32(16, kJsonChunk, true);
  out.fill(0x20, 20, 20 + jsonLength);
  out.set(text, 20);
  const binAt = 20 + jsonLength;
  view.setUint32(binAt, binLength, true);
  view.setUint32(binAt + 4, kBinChunk, true);
  out.set(bin, binAt + 8);
  return out;
}

//! True when the GLB uses EXT_meshopt_compression.
export function usesMeshopt(bytes) {
  return (readGlb(bytes).json.extensionsUsed || []).includes(kExtension);
}

//! The GLB with every meshopt buffer view decoded into buffer 0 (the BIN chunk).
export async function unpackMeshopt(bytes) {
  await MeshoptDecoder.ready;
  const { json, bin } = readGlb(bytes);
  const buffers = json.buffers || [];
  const isFallback = (index) => !!buffers[index]?.extensions?.[kExtension]?.fallback;
  const parts = [];
  let length = 0;
  for (const bufferView of json.bufferViews || []) {
    const compressed = bufferView.extensions?.[kExtension];
    let data;
    if (compressed) {
      if (compressed.buffer !== 0) throw new Error('meshopt source outside the BIN chunk');
      const source = bin.subarray(compressed.byteOffset || 0,
                                  (compressed.byteOffset || 0) + compressed.byteLength);
      data = new Uint8Array(compressed.count * compressed.byteStride);
      MeshoptDecoder.decodeGltfBuffer(data, compressed.count, compressed.byteStride, source,
                                      compressed.mode, compressed.filter || 'NONE');
      delete bufferView.extensions[kExtension];
      if (Object.keys(bufferView.extensions).length === 0) delete bufferView.extensions;
    } else {
      if (bufferView.buffer !== 0 || isFallback(0)) throw new Error('view outside the BIN chunk');
      const at = bufferView.byteOffset || 0;
      data = bin.subarray(at, at + bufferView.byteLength);
    }
    bufferView.buffer = 0;
    bufferView.byteOffset = length;
    bufferView.byteLength = data.length;
    parts.push({ at: length, data });
    length = padded(length + data.length);
  }
  const unpacked = new Uint8Array(length);
  for (const part of parts) unpacked.set(part.data, part.at);
  // Only buffer 0 is left: the fallback buffers held no data.
  if (buffers.some((b, i) => i > 0 && !isFallback(i))) throw new Error('more than one buffer');
  json.buffers = [{ byteLength: length }];
  for (const key of ['extensionsUsed', 'extensionsRequired']) {
    if (!json[key]) continue;
    json[key] = json[key].filter((name) => name !== kExtension);
    if (json[key].length === 0) delete json[key];
  }
  return writeGlb(json, unpacked);
}
