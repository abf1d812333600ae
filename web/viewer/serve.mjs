// A static server for the viewer on 127.0.0.1, with no dependency but node:
//   node web/viewer/serve.mjs [--port 8080] [--web-build build/web] [--three tests/node_modules/three]
// then open http://127.0.0.1:8080/ . The page's URLs map to folders:
//   /         web/viewer/           (index.html, viewer.js, style.css)
//   /three/   the npm three package (the page's import map points here)
//   /ergc/    the WebAssembly decoder's build (ergc_decoder.js, ergc_wasm.js, ergc_wasm.wasm)
// The tests and scripts/render-pictures.sh import serveViewer from here.
import { createReadStream, statSync } from 'node:fs';
import { createServer } from 'node:http';
import { dirname, extname, join, normalize, resolve, sep } from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';

const viewerDir = dirname(fileURLToPath(import.meta.url));
const sourceDir = resolve(viewerDir, '..', '..');

const contentTypes = {
  '.html': 'text/html; charset=utf-8',
  '.js': 'text/javascript; charset=utf-8',
  '.mjs': 'text/javascript; charset=utf-8',
  '.css': 'text/css; charset=utf-8',
  '.json': 'application/json',
  '.wasm': 'application/wasm',
  '.glb': 'model/gltf-binary',
  '.png': 'image/png',
  '.svg': 'image/svg+xml',
};

// The file a URL path names under one of the mounts, or null: a path that
// leaves its mount's folder (.., encoded or not) names nothing.
function fileFor(mounts, urlPath) {
  let path;
  try {
    path = decodeURIComponent(urlPath.split('?')[0]);
  } catch {
    return null;
  }
  const prefixes = Object.keys(mounts).sort((a, b) => b.length - a.length);
  for (const prefix of prefixes) {
    if (!path.startsWith(prefix)) continue;
    const root = resolve(mounts[prefix]);
    let file = normalize(join(root, path.slice(prefix.length)));
    if (file !== root && !file.startsWith(root + sep)) return null;
    try {
      if (statSync(file).isDirectory()) file = join(file, 'index.html');
      if (statSync(file).isFile()) return file;
    } catch {
      return null;
    }
    return null;
  }
  return null;
}

// Serves `mounts` ({'/url/prefix/': folder}, the longest prefix wins) on
// 127.0.0.1; port 0 picks a free one. Resolves to {url, close()}.
export function startServer(mounts, port = 0) {
  const server = createServer((request, response) => {
    const file = request.method === 'GET' ? fileFor(mounts, request.url) : null;
    if (!file) {
      response.writeHead(404, { 'content-type': 'text/plain' });
      response.end('not found\n');
      return;
    }
    response.writeHead(200, {
      'content-type': contentTypes[extname(file)] ?? 'application/octet-stream',
      'cache-control': 'no-store',
    });
    createReadStream(file).pipe(response);
  });
  return new Promise((resolvePromise, reject) => {
    server.once('error', reject);
    server.listen(port, '127.0.0.1', () => {
      const url = `http://127.0.0.1:${server.address().port}/`;
      resolvePromise({ url, close: () => new Promise((done) => server.close(done)) });
    });
  });
}

// The viewer's mounts: the page, three.js, the WebAssembly decoder's build,
// and any extra ones (e.g. {'/files/': folder of meshes}).
export function serveViewer({
  webBuild = join(sourceDir, 'build', 'web'),
  three = join(sourceDir, 'tests', 'node_modules', 'three'),
  extra = {},
  port = 0,
} = {}) {
  return startServer({ '/': viewerDir, '/three/': three, '/ergc/': webBuild, ...extra }, port);
}

if (import.meta.url === pathToFileURL(process.argv[1] ?? '').href) {
  const options = { port: 8080 };
  const args = process.argv.slice(2);
  for (let i = 0; i < args.length; i += 2) {
    const [flag, value] = [args[i], args[i + 1]];
    if (value === undefined) {
      console.error(`serve.mjs: ${flag} needs a value`);
      process.exit(2);
    }
    if (flag === '--port') options.port = Number(value);
    else if (flag === '--web-build') options.webBuild = resolve(value);
    else if (flag === '--three') options.three = resolve(value);
    else {
      console.error(`serve.mjs: unknown option ${flag} (--port, --web-build, --three)`);
      process.exit(2);
    }
  }
  const { url } = await serveViewer(options);
  console.log(`ergc viewer: ${url}  (Ctrl-C stops)`);
}
