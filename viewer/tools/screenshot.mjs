// Saves a screenshot of a page written by `qmp view`, as headless Debian
// chromium draws it, for documentation:
//
//   node screenshot.mjs --node-modules DIR PAGE.html OUT.png [--at FRACTION]
//                       [--size 1200x800]
//
// FRACTION (default 0.45) is how far along the path the robot is shown.
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { createRequire } from 'node:module';
import { pathToFileURL } from 'node:url';

const args = process.argv.slice(2);
const take = (name, fallback) => {
  const i = args.indexOf(name);
  if (i < 0) return fallback;
  const [value] = args.splice(i, 2).slice(1);
  return value;
};
const nodeModules = path.resolve(take('--node-modules', 'node_modules'));
const at = Number(take('--at', '0.45'));
const [width, height] = take('--size', '1200x800').split('x').map(Number);
const [page, out] = args;
if (!page || !out) {
  console.error('usage: node screenshot.mjs --node-modules DIR PAGE.html OUT.png [--at F]');
  process.exit(2);
}

const { chromium } = createRequire(path.join(nodeModules, 'index.js'))('playwright-core');
const userDataDir = fs.mkdtempSync(path.join(os.tmpdir(), 'qmp-screenshot-'));
const browser = await chromium.launchPersistentContext(userDataDir, {
  executablePath: '/usr/bin/chromium',
  headless: true,
  viewport: { width, height },
  args: ['--headless', '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
    '--disable-background-networking', '--disable-component-update', '--disable-sync',
    '--use-angle=swiftshader', '--enable-unsafe-swiftshader'],
});
try {
  const tab = await browser.newPage();
  await tab.goto(pathToFileURL(path.resolve(page)).href, { timeout: 120000 });
  await tab.waitForFunction(() => window.qmpViewer && (window.qmpViewer.ready ||
    window.qmpViewer.error), null, { timeout: 120000 });
  const error = await tab.evaluate(() => window.qmpViewer.error);
  if (error) throw new Error(`the page failed: ${error}`);
  await tab.evaluate((f) => window.qmpViewer.setTime(window.qmpViewer.duration * f), at);
  await tab.evaluate(() => new Promise((done) => requestAnimationFrame(() =>
    requestAnimationFrame(done))));
  await tab.screenshot({ path: out });
  console.log(`wrote ${out}`);
} finally {
  await browser.close();
  fs.rmSync(userDataDir, { recursive: true, force: true });
}
