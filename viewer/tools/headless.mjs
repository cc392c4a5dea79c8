// What the scripts of viewer/tools share: their command-line options, and
// a headless Debian chromium (software WebGL) in a throw-away profile.
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { createRequire } from 'node:module';

/// Removes `--name VALUE` from `args` and returns VALUE, or `fallback`.
export function takeOption(args, name, fallback) {
  const i = args.indexOf(name);
  if (i < 0) return fallback;
  const [value] = args.splice(i, 2).slice(1);
  return value;
}

/// Runs `work(browser)` in a fresh headless chromium of the given viewport
/// size, with playwright-core from `nodeModules`; closes it and removes its
/// profile afterwards.
export async function withHeadlessChromium(nodeModules, { width, height }, work) {
  const { chromium } = createRequire(path.join(nodeModules, 'index.js'))('playwright-core');
  const userDataDir = fs.mkdtempSync(path.join(os.tmpdir(), 'qmp-headless-'));
  const browser = await chromium.launchPersistentContext(userDataDir, {
    executablePath: '/usr/bin/chromium',
    headless: true,
    viewport: { width, height },
    args: ['--headless', '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
      '--disable-background-networking', '--disable-component-update', '--disable-sync',
      '--use-angle=swiftshader', '--enable-unsafe-swiftshader'],
  });
  try {
    return await work(browser);
  } finally {
    await browser.close();
    fs.rmSync(userDataDir, { recursive: true, force: true });
  }
}
