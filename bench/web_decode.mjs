// Decode time of the WebAssembly decoder in node, for bench/web_decode.sh:
//   node bench/web_decode.mjs WEB_BUILD_DIR REPEATS FILE.erg...
// prints one JSON line per file: the first call's decodeSeconds, the fastest
// of the REPEATS calls after it, the triangles and genus decoded, and whether
// the surface is bit for bit the native one in FILE.obj beside it (`ergc
// decode -o FILE.obj` writes the shortest exact doubles).
import { readFileSync } from 'node:fs';
import path from 'node:path';

const [webBuild, repeatsText, ...files] = process.argv.slice(2);
const repeats = Number(repeatsText);
const { createErgcDecoder } = await import(path.resolve(webBuild, 'ergc_decoder.js'));
const ergc = await createErgcDecoder();
for (const file of files) {
  const bytes = new Uint8Array(readFileSync(file));
  const first = ergc.decode(bytes, path.basename(file));
  let warm = Infinity;
  for (let k = 0; k < repeats; ++k) warm = Math.min(warm, ergc.decode(bytes).decodeSeconds);
  const positions = [];
  const indices = [];
  for (const line of readFileSync(file.replace(/\.erg$/, '.obj'), 'utf8').split('\n')) {
    const [kind, ...values] = line.split(' ');
    if (kind === 'v') positions.push(...values.map((v) => Math.fround(Number(v))));
    if (kind === 'f') indices.push(...values.map((v) => Number(v) - 1));
  }
  const same = positions.length === first.positions.length && indices.length === first.indices.length &&
    positions.every((v, i) => v === first.positions[i]) && indices.every((v, i) => v === first.indices[i]);
  console.log(JSON.stringify({ file, first: first.decodeSeconds, warm,
                               triangles: first.indices.length / 3, genus: first.genus, same }));
}
