// The viewer's one door to the WebAssembly decoder: decodeSketch(bytes, name)
// resolves to the decoded surface in the shape the Web Worker client gives
// (web/ergc_worker_client.js):
//   {positions Float32Array, indices Uint32Array, normals Float32Array,
//    genus, components, original_genus, original_components, topology_ok,
//    decodeSeconds, contours: [{points Float32Array xyz.., closed, height}],
//    nodes: [{position [x,y,z], type}], arcs: [[i, j]..]}
// and rejects with an Error whose message is the CLI's one line.
//
// Until the worker is on main this runs web/ergc_decoder.js on the page's
// thread (the page waits while a sketch decodes), and that decoder gives no
// contours, nodes or arcs: they stay empty. Wiring the worker replaces the
// body of loadDecoder() by
//   const { ErgcWorkerDecoder } = await import('./ergc/ergc_worker_client.js');
//   const worker = new ErgcWorkerDecoder(new URL('./ergc/ergc_worker.js', import.meta.url));
//   return (bytes) => worker.decode(bytes);
const decoderUrl = new URL('./ergc/ergc_decoder.js', import.meta.url);

let decoder = null;

async function loadDecoder() {
  let module;
  try {
    module = await import(decoderUrl.href);
  } catch {
    throw new Error(
      `the WebAssembly decoder is not served at ${decoderUrl.pathname} ` +
        '(build it with scripts/build-web.sh; web/viewer/serve.mjs --web-build DIR)',
    );
  }
  const ergc = await module.createErgcDecoder();
  return async (bytes, name) => {
    const start = performance.now();
    const r = ergc.decode(bytes, name);
    return {
      ...r,
      decodeSeconds: (performance.now() - start) / 1000,
      contours: r.contours ?? [],
      nodes: r.nodes ?? [],
      arcs: r.arcs ?? [],
    };
  };
}

export async function decodeSketch(bytes, name) {
  decoder ??= loadDecoder();
  let decode;
  try {
    decode = await decoder;
  } catch (error) {
    decoder = null;  // a later call tries again (the build may appear)
    throw error;
  }
  return decode(bytes, name);
}
