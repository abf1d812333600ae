// Headless Debian chromium through puppeteer-core, for the viewer test and
// scripts/render-pictures.sh. Minimal on purpose: it is to be unified with
// the shared harness of tests/browser/ (startServer, launchBrowser).
//   const browser = await launchBrowser(); ... await browser.close();
// chromiumPath() is null when no chromium is installed (callers skip).
import { existsSync, mkdtempSync, rmSync } from 'node:fs';
import { createRequire } from 'node:module';
import { tmpdir } from 'node:os';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';

const testsDir = dirname(dirname(fileURLToPath(import.meta.url)));

export function chromiumPath() {
  const candidates = [process.env.ERGC_CHROMIUM, '/usr/bin/chromium', '/usr/bin/chromium-browser'];
  return candidates.find((path) => path && existsSync(path)) ?? null;
}

// puppeteer-core from tests/node_modules (npm ci in tests/), or null.
export async function puppeteerModule() {
  try {
    const require = createRequire(join(testsDir, 'package.json'));
    return (await import(require.resolve('puppeteer-core'))).default;
  } catch {
    return null;
  }
}

export async function launchBrowser({ width = 800, height = 600 } = {}) {
  const puppeteer = await puppeteerModule();
  const executablePath = chromiumPath();
  if (!puppeteer || !executablePath) throw new Error('puppeteer-core or chromium is missing');
  const profile = mkdtempSync(join(tmpdir(), 'ergc-chromium-'));
  const browser = await puppeteer.launch({
    executablePath,
    headless: true,
    userDataDir: profile,
    defaultViewport: { width, height },
    args: ['--no-sandbox', '--disable-gpu', '--disable-background-networking',
           '--disable-component-update', '--disable-sync', '--no-first-run', '--disable-quic',
           '--enable-unsafe-swiftshader'],
  });
  const close = browser.close.bind(browser);
  browser.close = async () => {
    await close();
    rmSync(profile, { recursive: true, force: true });
  };
  return browser;
}
