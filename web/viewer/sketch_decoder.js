// The viewer's one door to the WebAssembly decoder: decodeSketch(bytes, name)
// resolves to the decoded surface in the shape the Web Worker client gives
// (web/ergc_worker_client.js):
//   {positions Float32Array, indices Uint32Array, normals Float32Array,
//    genus, components, original_genus, original_components, topology_ok,
//    decodeSeconds, contours: [{points Float32Array xyz.., closed, height}],
//    nodes: [{position [x,y,z], type}], arcs: [[i, j]..]}
// and rejects with an Error whose message is the CLI's one line.
//
// It runs the decoder in a Web Worker (web/ergc_worker.js, through
// web/ergc_worker_client.js), so the page never freezes while a sketch
// decodes; the scripts are served from the web build under ./ergc/.
const clientUrl = new URL('./ergc/ergc_worker_client.js', import.meta.url);
const workerUrl = new URL('./ergc/ergc_worker.js', import.meta.url);

let decoder = null;

async function loadDecoder() {
  let module;
  try {
    module = await import(clientUrl.href);
  } catch {
    throw new Error(
      `the WebAssembly decoder is not served at ${clientUrl.pathname} ` +
        '(build it with scripts/build-web.sh; web/viewer/serve.mjs --web-build DIR)',
    );
  }
  const worker = new module.ErgcWorkerDecoder(workerUrl);
  return (bytes, name) => worker.decode(bytes, name);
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
