// ergc's WebAssembly decoder in a Web Worker (a module worker), so a page
// decodes without freezing:
//
//   const worker = new Worker(new URL('./ergc_worker.js', import.meta.url), { type: 'module' });
//   worker.postMessage({ id, bytes, name });   // bytes: a Uint8Array of .erg bytes
//   // -> { id, result }: what ergc.decode returns (web/ergc_decoder.js), its
//   //    typed arrays transferred, not copied
//   // -> { id, error: { message, exitCode } }: the CLI's one-line message and
//   //    exit code (3 corrupt input, 1 internal error)
//
// `name` (optional) names the sketch in messages. Requests are answered in
// the order they arrive; ergc_worker_client.js wraps this in promises.
import { createErgcDecoder } from './ergc_decoder.js';

const decoder = createErgcDecoder();

// The buffers of every typed array in a result, each once.
function transferables(result) {
  const arrays = [result.positions, result.indices, result.normals,
    ...result.contours.map((c) => c.points)];
  return [...new Set(arrays.map((a) => a.buffer))];
}

self.onmessage = async (event) => {
  const { id, bytes, name } = event.data ?? {};
  try {
    const ergc = await decoder;
    const result = ergc.decode(bytes, name ?? 'sketch.erg');
    self.postMessage({ id, result }, transferables(result));
  } catch (e) {
    // An ErgcError carries the exit code; anything else (a TypeError for
    // bytes that are not a Uint8Array, a module that failed to start) is 1.
    const exitCode = Number.isInteger(e?.code) ? e.code : 1;
    self.postMessage({ id, error: { message: String(e?.message ?? e), exitCode } });
  }
};
