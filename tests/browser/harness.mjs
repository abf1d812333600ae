// What every browser test needs: a static server on 127.0.0.1 for a page and
// the npm packages it imports, headless Debian chromium driven by
// puppeteer-core, and a page that records every console error, uncaught
// exception and failed request. A test calls skipUnlessBrowserTools() first:
// ctest counts exit 77 as a skip (SKIP_RETURN_CODE) when chromium or
// tests/node_modules are missing.
import fs from 'node:fs';
import http from 'node:http';
import os from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

export const kSkipExitCode = 77;
export const testsDir = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..');
export const nodeModules = path.join(testsDir, 'node_modules');
const chromium = process.env.ERGC_CHROMIUM || '/usr/bin/chromium';

//! Exits 77 with a SKIP line when chromium or one of the npm packages is missing.
export function skipUnlessBrowserTools(packages = ['puppeteer-core', 'three']) {
  const missing = [];
  if (!fs.existsSync(chromium)) missing.push(`${chromium} (Debian package chromium)`);
  for (const p of packages) {
    if (!fs.existsSync(path.join(nodeModules, p, 'package.json'))) missing.push(`npm ${p}`);
  }
  if (missing.length > 0) {
    console.log(`SKIP: ${missing.join(', ')} not installed (scripts/install-deps.sh, ` +
                `or 'npm ci' in tests/)`);
    process.exit(kSkipExitCode);
  }
}

const kContentTypes = {
  '.html': 'text/html', '.js': 'text/javascript', '.mjs': 'text/javascript',
  '.json': 'application/json', '.wasm': 'application/wasm', '.glb': 'model/gltf-binary',
  '.gltf': 'model/gltf+json', '.bin': 'application/octet-stream', '.png': 'image/png',
};

//! Serves GET requests under each URL prefix of `roots` ({'/three/': dir, ...})
//! from its folder, nothing outside it (paths resolved by their real path).
//! Resolves to {origin, close()}.
export function startServer(roots) {
  const mounts = Object.entries(roots).map(([prefix, dir]) => [prefix, fs.realpathSync(dir)]);
  mounts.sort((a, b) => b[0].length - a[0].length);  // the longest prefix wins
  const server = http.createServer((request, response) => {
    const fail = (code) => { response.writeHead(code).end(); };
    if (request.method !== 'GET' && request.method !== 'HEAD') return fail(405);
    const urlPath = decodeURIComponent(new URL(request.url, 'http://host').pathname);
    const mount = mounts.find(([prefix]) => urlPath.startsWith(prefix));
    if (!mount) return fail(404);
    let file;
    try {
      file = fs.realpathSync(path.join(mount[1], urlPath.slice(mount[0].length)));
    } catch {
      return fail(404);
    }
    if (!file.startsWith(mount[1] + path.sep) || !fs.statSync(file).isFile()) return fail(404);
    const body = fs.readFileSync(file);
    response.writeHead(200, {
      'Content-Type': kContentTypes[path.extname(file)] || 'application/octet-stream',
      'Content-Length': body.length,
      'Cache-Control': 'no-store',
    });
    response.end(request.method === 'HEAD' ? undefined : body);
  });
  return new Promise((resolve, reject) => {
    server.once('error', reject);
    server.listen(0, '127.0.0.1', () => {
      resolve({
        origin: `http://127.0.0.1:${server.address().port}`,
        close: () => new Promise((done) => server.close(done)),
      });
    });
  });
}

//! Headless chromium with a fresh profile and pages of width x height;
//! close() also removes the profile.
export async function launchBrowser({ width = 800, height = 600 } = {}) {
  const { default: puppeteer } = await import('puppeteer-core');
  const profile = fs.mkdtempSync(path.join(os.tmpdir(), 'ergc-chromium-'));
  const browser = await puppeteer.launch({
    executablePath: chromium,
    headless: true,
    userDataDir: profile,
    defaultViewport: { width, height },
    args: ['--no-sandbox', '--disable-gpu', '--disable-background-networking',
           '--disable-component-update', '--disable-sync', '--no-first-run', '--disable-quic',
           // WebGL on the software rasterizer: this machine has no GPU.
           '--enable-unsafe-swiftshader'],
  });
  const close = browser.close.bind(browser);
  browser.close = async () => {
    await close();
    fs.rmSync(profile, { recursive: true, force: true });
  };
  return browser;
}

//! Opens `url` and resolves to {page, errors}: `errors` collects, from then
//! on, console errors, uncaught exceptions, requests that got no response
//! and responses of status 400 or more.
export async function openPage(browser, url) {
  const page = await browser.newPage();
  const errors = [];
  page.on('console', (m) => { if (m.type() === 'error') errors.push(`console: ${m.text()}`); });
  page.on('pageerror', (e) => errors.push(`exception: ${e.message}`));
  // Chromium reports a fetch whose body three.js streams as aborted after its
  // 200 response (net::ERR_ABORTED): only a request with no response failed;
  // a body cut short fails the loader, which the page reports.
  page.on('requestfailed', (r) => {
    if (r.response() === null) errors.push(`request failed: ${r.url()} (${r.failure()?.errorText})`);
  });
  page.on('response', (r) => { if (r.status() >= 400) errors.push(`HTTP ${r.status()}: ${r.url()}`); });
  await page.goto(url, { waitUntil: 'load' });
  return { page, errors };
}

//! Runs `body`, then closes whatever it opened; a thrown error is a failure
//! (exit 1) with a one-line message.
export async function runBrowserTest(body) {
  const opened = [];
  try {
    await body((resource) => { opened.push(resource); return resource; });
  } catch (e) {
    console.log(`FAIL: ${e.message}`);
    process.exitCode = 1;
  } finally {
    for (const resource of opened.reverse()) await resource.close();
  }
}
