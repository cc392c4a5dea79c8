// Measures how long a page written by `qmp view` takes to show its first
// frame in headless Debian chromium (software WebGL, SwiftShader): one
// fresh browser, the page loaded RUNS times; the first load includes the
// browser's WebGL start-up, the later ones do not. A measurement, not a test.
//
//   node load_time.mjs --node-modules DIR PAGE.html [--runs 3] [--size 1200x800]
//
// Prints, per load, the wall time from navigation to the first painted
// frame, the page's own timings (window.qmpViewer.timings, ms since
// navigation: data parsed, scene built, first frame drawn by the GPU, first
// frame painted) and what the first frame drew (draw calls, triangles,
// shader programs).
import path from 'node:path';
import { pathToFileURL } from 'node:url';

import { takeOption, withHeadlessChromium } from './headless.mjs';

const args = process.argv.slice(2);
const take = (name, fallback) => takeOption(args, name, fallback);
const nodeModules = path.resolve(take('--node-modules', 'node_modules'));
const runs = Number(take('--runs', '3'));
const [width, height] = take('--size', '1200x800').split('x').map(Number);
const [page] = args;
if (!page || !(runs >= 1)) {
  console.error('usage: node load_time.mjs --node-modules DIR PAGE.html [--runs N] [--size WxH]');
  process.exit(2);
}

await withHeadlessChromium(nodeModules, { width, height }, async (browser) => {
  const tab = browser.pages()[0] || await browser.newPage();
  for (let i = 0; i < runs; ++i) {
    const started = Date.now();
    await tab.goto(pathToFileURL(path.resolve(page)).href);
    await tab.waitForFunction(() => window.qmpViewer && (window.qmpViewer.ready ||
      window.qmpViewer.error), null, { timeout: 120000 });
    const t = await tab.evaluate(() => window.qmpViewer.timings || {});
    const drawn = await tab.evaluate(() => window.qmpViewer.firstFrameDrawn);
    const ms = (x) => (x === undefined ? '-' : `${Math.round(x)}`);
    console.log(`load ${i + 1}: ${Date.now() - started} ms to the first frame (parsed ` +
      `${ms(t.dataParsed)}, scene ${ms(t.sceneBuilt)}, rendered ${ms(t.firstRender)}, ` +
      `painted ${ms(t.firstFrame)}` + (drawn ? `; ${drawn.drawCalls} draw calls, ` +
      `${drawn.triangles} triangles, ${drawn.programs} programs)` : ')'));
  }
});
