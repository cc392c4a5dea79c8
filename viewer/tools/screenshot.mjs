// Saves a screenshot of a page written by `qmp view`, as headless Debian
// chromium draws it, for documentation:
//
//   node screenshot.mjs --node-modules DIR PAGE.html OUT.png [--at FRACTION]
//                       [--size 1200x800]
//
// FRACTION (default 0.45) is how far along the path the robot is shown.
import path from 'node:path';
import { pathToFileURL } from 'node:url';

import { takeOption, withHeadlessChromium } from './headless.mjs';

const args = process.argv.slice(2);
const take = (name, fallback) => takeOption(args, name, fallback);
const nodeModules = path.resolve(take('--node-modules', 'node_modules'));
const at = Number(take('--at', '0.45'));
const [width, height] = take('--size', '1200x800').split('x').map(Number);
const [page, out] = args;
if (!page || !out) {
  console.error('usage: node screenshot.mjs --node-modules DIR PAGE.html OUT.png [--at F]');
  process.exit(2);
}

await withHeadlessChromium(nodeModules, { width, height }, async (browser) => {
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
});
