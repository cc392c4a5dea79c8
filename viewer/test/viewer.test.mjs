// Browser tests of qmp's viewer: pages written by `qmp view`, opened in
// Debian's headless chromium (playwright-core), looked at as a person
// would, through screenshots.
//
//   node viewer.test.mjs --qmp PATH --node-modules DIR --source DIR
//                        --work DIR [--shared DIR] [--docs-image FILE.png]
//
// Exits 0 when every test passed, 1 when one failed, and 77 (ctest's
// SKIP_RETURN_CODE) when /usr/bin/chromium is not installed.
import { spawnSync } from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { createRequire } from 'node:module';
import { pathToFileURL } from 'node:url';

const CHROMIUM = '/usr/bin/chromium';

function option(name, fallback) {
  const i = process.argv.indexOf(name);
  if (i >= 0 && i + 1 < process.argv.length) return process.argv[i + 1];
  if (fallback === undefined) {
    console.error(`viewer.test.mjs: missing ${name}`);
    process.exit(2);
  }
  return fallback;
}

const qmpPath = path.resolve(option('--qmp'));
const nodeModules = path.resolve(option('--node-modules'));
const sourceDir = path.resolve(option('--source'));
const workDir = path.resolve(option('--work'));
const sharedDir = option('--shared', null);
const docsImage = option('--docs-image', null);
const dataDir = path.join(sourceDir, 'viewer', 'test', 'data');

if (!fs.existsSync(CHROMIUM)) {
  console.log(`viewer tests skipped: ${CHROMIUM} is not installed (apt-get install chromium)`);
  process.exit(77);
}
const { chromium } = createRequire(path.join(nodeModules, 'index.js'))('playwright-core');
fs.rmSync(workDir, { recursive: true, force: true });
fs.mkdirSync(workDir, { recursive: true });

function check(condition, message) {
  if (!condition) throw new Error(message);
}

/// Runs qmp in the work folder; its problem paths then resolve relative to
/// the result file, as for a user who runs qmp elsewhere.
function qmp(...args) {
  const run = spawnSync(qmpPath, args, { cwd: workDir, encoding: 'utf8' });
  check(run.status === 0,
    `qmp ${args.join(' ')} exited ${run.status}: ${run.stderr.trim() || run.stdout.trim()}`);
  return run;
}

const userDataDir = fs.mkdtempSync(path.join(os.tmpdir(), 'qmp-viewer-chromium-'));
const browser = await chromium.launchPersistentContext(userDataDir, {
  executablePath: CHROMIUM,
  headless: true,
  viewport: { width: 1200, height: 800 },
  args: ['--headless', '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
    '--disable-background-networking', '--disable-component-update', '--disable-sync',
    '--use-angle=swiftshader', '--enable-unsafe-swiftshader'],
});
// Nothing may leave the machine: the page must be self-contained.
const requests = [];
await browser.route('**/*', (route) => {
  const url = route.request().url();
  if (url.startsWith('file:') || url.startsWith('data:') || url.startsWith('blob:')) {
    return route.continue();
  }
  requests.push(url);
  return route.abort();
});
const analysis = await browser.newPage();

/// Opens a page and waits until its first frame is on screen. Returns the
/// page and the milliseconds from navigation to that frame.
async function open(file) {
  const page = await browser.newPage();
  const errors = [];
  page.on('pageerror', (e) => errors.push(e.message));
  page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
  const started = Date.now();
  await page.goto(pathToFileURL(file).href, { waitUntil: 'load', timeout: 120000 });
  await page.waitForFunction(() => window.qmpViewer && (window.qmpViewer.ready ||
    window.qmpViewer.error), null, { timeout: 120000 });
  const wall = Date.now() - started;
  const state = await page.evaluate(() => ({ error: window.qmpViewer.error,
    loadMs: window.qmpViewer.loadMs, timings: window.qmpViewer.timings }));
  check(!state.error, `the page failed: ${state.error}`);
  check(errors.length === 0, `the page logged errors: ${errors.join('; ')}`);
  return { page, wall, loadMs: state.loadMs, timings: state.timings };
}

async function settle(page) {
  await page.evaluate(() => new Promise((done) => requestAnimationFrame(() =>
    requestAnimationFrame(done))));
}

/// A screenshot of the 3-D view right of the panel, so that the panel's own
/// changes (the slider) do not count as the scene's.
async function viewShot(page) {
  await settle(page);
  const panel = await page.locator('#panel').boundingBox();
  const size = page.viewportSize();
  const x = Math.ceil(panel.x + panel.width + 4);
  return page.screenshot({ clip: { x, y: 0, width: size.width - x, height: size.height } });
}

/// Pixel statistics of PNG screenshots, computed by the browser's decoder:
/// how many pixels differ from the background (the corner pixel) and, given
/// a second shot, how many differ between the two.
async function pixels(a, b = null) {
  return analysis.evaluate(async ({ a, b }) => {
    const decode = async (base64) => {
      const blob = await (await fetch(`data:image/png;base64,${base64}`)).blob();
      const bitmap = await createImageBitmap(blob);
      const canvas = new OffscreenCanvas(bitmap.width, bitmap.height);
      const context = canvas.getContext('2d');
      context.drawImage(bitmap, 0, 0);
      return context.getImageData(0, 0, bitmap.width, bitmap.height);
    };
    const distance = (p, i, q, j) => Math.abs(p[i] - q[j]) + Math.abs(p[i + 1] - q[j + 1]) +
      Math.abs(p[i + 2] - q[j + 2]);
    const A = await decode(a);
    const total = A.width * A.height;
    let foreground = 0;
    for (let i = 0; i < A.data.length; i += 4) if (distance(A.data, i, A.data, 0) > 30) ++foreground;
    let differing = 0;
    if (b) {
      const B = await decode(b);
      for (let i = 0; i < A.data.length; i += 4) if (distance(A.data, i, B.data, i) > 30) ++differing;
    }
    return { total, foreground: foreground / total, differing: differing / total };
  }, { a: a.toString('base64'), b: b ? b.toString('base64') : null });
}

const results = { passed: 0, failed: 0, skipped: 0 };
async function test(name, body) {
  try {
    const skipped = await body();
    if (typeof skipped === 'string') {
      ++results.skipped;
      console.log(`skipped - ${name}: ${skipped}`);
    } else {
      ++results.passed;
      console.log(`ok - ${name}`);
    }
  } catch (e) {
    ++results.failed;
    console.log(`not ok - ${name}\n    ${String(e && e.stack ? e.stack : e).split('\n').join('\n    ')}`);
  }
}

const doubleL = path.join(workDir, 'double_l.html');
let doubleLPage = null;
const doubleLView = async () => {
  if (!doubleLPage) {
    qmp('view', path.join(dataDir, 'double_l_result.json'), '-o', doubleL);
    doubleLPage = (await open(doubleL)).page;
  }
  return doubleLPage;
};

await test('the double L page is not blank and the robot moves along the path', async () => {
  const page = await doubleLView();
  const duration = await page.evaluate(() => {
    window.qmpViewer.pause();
    window.qmpViewer.setTime(0);
    return window.qmpViewer.duration;
  });
  const first = await viewShot(page);
  await page.evaluate((t) => window.qmpViewer.setTime(t), duration * 0.6);
  const later = await viewShot(page);
  const p = await pixels(first, later);
  console.log(`    foreground ${(100 * p.foreground).toFixed(1)} %, moved ${(100 * p.differing).toFixed(2)} % of the pixels`);
  check(p.foreground > 0.02, `the view is blank: ${(100 * p.foreground).toFixed(2)} % foreground`);
  check(p.differing > 0.003, `the robot did not move: ${(100 * p.differing).toFixed(3)} % changed`);
});

await test('the page\'s frames hold the path\'s poses exactly, in binary base64', async () => {
  const page = await doubleLView();
  const fixture = JSON.parse(fs.readFileSync(path.join(dataDir, 'double_l_result.json'), 'utf8'));
  const frames = await page.evaluate(() => {
    const data = JSON.parse(document.getElementById('qmp-data').textContent);
    const bytes = Uint8Array.from(atob(data.frames.poses), (c) => c.charCodeAt(0));
    const poses = new Float32Array(bytes.buffer);
    const stride = data.robot.links.length * 7;
    return { first: Array.from(poses.slice(0, 7)), last: Array.from(poses.slice(-stride, -stride + 7)),
      count: data.frames.count, floats: poses.length, stride };
  });
  check(frames.floats === frames.count * frames.stride, 'the poses do not fill the frames');
  // The double L's one link is its base: its pose is the state itself.
  const close = (a, b) => a.every((v, i) => Math.abs(v - b[i]) < 1e-5);
  const ends = [fixture.waypoints[0], fixture.waypoints[fixture.waypoints.length - 1]];
  check(close(frames.first, ends[0]), `first frame ${frames.first} is not the start ${ends[0]}`);
  const flipped = (q) => [...q.slice(0, 3), ...q.slice(3).map((v) => -v)];
  check(close(frames.last, ends[1]) || close(flipped(frames.last), ends[1]),
    `last frame ${frames.last} is not the goal ${ends[1]}`);
});

await test('playing moves the robot along the path in time', async () => {
  const page = await doubleLView();
  await page.evaluate(() => { window.qmpViewer.setTime(0); });
  await page.click('#play');
  await page.waitForFunction(() => window.qmpViewer.time() > 0.3, null, { timeout: 30000 });
  check(await page.evaluate(() => window.qmpViewer.isPlaying()), 'Play did not start the motion');
  check((await page.textContent('#play')) === 'Pause', 'the play button does not offer Pause');
  await page.click('#play');
  check(!(await page.evaluate(() => window.qmpViewer.isPlaying())), 'Pause did not stop it');
  await page.locator('#scrub').fill('500');
  const t = await page.evaluate(() => window.qmpViewer.time() / window.qmpViewer.duration);
  check(Math.abs(t - 0.5) < 0.01, `the slider at the middle put the robot at ${t} of the path`);
});

await test('a ghost is left out only while the robot stands on it, where it would not show', async () => {
  const page = await doubleLView();
  const drawnAt = (f) => page.evaluate((f) => {
    window.qmpViewer.setTime(window.qmpViewer.duration * f);
    return window.qmpViewer.ghostsDrawn();
  }, f);
  check(JSON.stringify(await drawnAt(0.5)) === '[true,true]', 'mid-path, a ghost is not drawn');
  check(JSON.stringify(await drawnAt(1)) === '[true,false]', 'at the goal, expected the start ghost only');
  check(JSON.stringify(await drawnAt(0)) === '[false,true]', 'at the start, expected the goal ghost only');
  const without = await viewShot(page);
  // Drawn anyway, the start ghost fails the depth test on the robot.
  await page.evaluate(() => {
    window.qmpViewer.scene.getObjectByName('ghosts').children[0].visible = true;
    window.qmpViewer.render();
  });
  // (Where the two shaders' depths round apart, a speck may pass.)
  const p = await pixels(without, await viewShot(page));
  check(p.differing < 1e-4,
    `the start ghost over the robot changed ${(100 * p.differing).toFixed(3)} % of the view`);
  await page.evaluate(() => window.qmpViewer.setTime(0));
});

await test('each level has a toggle that hides its roadmap', async () => {
  const page = await doubleLView();
  const count = await page.evaluate(() => window.qmpViewer.levelCount);
  check(count === 2, `expected the fixture's 2 levels, found ${count}`);
  await page.evaluate(() => window.qmpViewer.setTime(0));
  for (let k = 0; k < count; ++k) {
    const toggle = page.locator(`#level-toggle-${k}`);
    check(await toggle.count() === 1, `no #level-toggle-${k}`);
    check(await toggle.isChecked(), `level ${k} starts hidden`);
    check(await page.evaluate((k) => window.qmpViewer.hasRoadmap(k), k), `level ${k} drew no roadmap`);
    const shown = await viewShot(page);
    await toggle.click();
    check(!(await page.evaluate((k) => window.qmpViewer.levelVisible(k), k)),
      `unchecking #level-toggle-${k} left its roadmap visible`);
    const hidden = await viewShot(page);
    const p = await pixels(shown, hidden);
    console.log(`    level ${k}: hiding its roadmap changed ${(100 * p.differing).toFixed(2)} % of the pixels`);
    check(p.differing > 0.0005, `hiding level ${k} changed nothing on screen`);
    await toggle.click();
    check(await page.evaluate((k) => window.qmpViewer.levelVisible(k), k), `level ${k} did not come back`);
  }
});

/// The page's ring (16-bit positions over its box, Uint16 indices; see
/// include/qmp/view/scene.h) holds the STL's triangles in order, each corner
/// within half a quantization step of the file's, and fewer vertices than
/// the file's three per triangle (equal positions are merged).
function checkRingMesh(mesh) {
  const stl = fs.readFileSync(path.join(dataDir, 'ring.stl'));
  const count = stl.readUInt32LE(80);
  check(mesh.triangles === count, `the page's ring has ${mesh.triangles} triangles, the STL ${count}`);
  check(mesh.indexBytes === 2, `expected Uint16 indices for ${mesh.vertices} vertices`);
  const bytes = (text) => Buffer.from(text, 'base64');
  const q = bytes(mesh.positions);
  const indices = bytes(mesh.indices);
  check(q.length === mesh.vertices * 6 && indices.length === count * 6, 'wrong buffer sizes');
  check(mesh.vertices < count * 3 / 2, `${mesh.vertices} vertices: equal positions not merged`);
  let worst = 0;
  for (let t = 0; t < count; ++t) {
    for (let c = 0; c < 3; ++c) {
      const v = indices.readUInt16LE((3 * t + c) * 2);
      check(v < mesh.vertices, `index ${v} out of range`);
      for (let k = 0; k < 3; ++k) {
        const page = mesh.min[k] + q.readUInt16LE((3 * v + k) * 2) * mesh.step[k];
        const file = stl.readFloatLE(84 + 50 * t + 12 + 12 * c + 4 * k);
        worst = Math.max(worst, Math.abs(page - file) / (mesh.step[k] / 2 + 1e-6));
      }
    }
  }
  check(worst <= 1, `a corner is ${worst.toFixed(2)} half-steps away from the STL's`);
}

await test('a page for a mesh world shows the mesh', async () => {
  const file = path.join(workDir, 'mesh_world.html');
  qmp('view', path.join(dataDir, 'mesh_world_result.json'), '-o', file);
  const { page } = await open(file);
  const meshes = await page.evaluate(() =>
    JSON.parse(document.getElementById('qmp-data').textContent).meshes.length);
  check(meshes === 1, `expected the ring's one mesh in the page, found ${meshes}`);
  checkRingMesh(await page.evaluate(() =>
    JSON.parse(document.getElementById('qmp-data').textContent).meshes[0]));
  check(await page.evaluate(() => window.qmpViewer.worldMeshCount()) === 1,
    'the world has no mesh object');
  await page.evaluate(() => window.qmpViewer.setTime(0));
  const withWorld = await viewShot(page);
  await page.locator('#world-toggle').click();
  const without = await viewShot(page);
  const p = await pixels(withWorld, without);
  console.log(`    the ring covers ${(100 * p.differing).toFixed(1)} % of the view`);
  check(p.differing > 0.01, 'hiding the mesh world changed nothing on screen');
  await page.locator('#world-toggle').click();
  fs.writeFileSync(path.join(workDir, 'mesh_world.png'), await page.screenshot());
  await page.close();
});

await test('qmp plan --roadmap --view writes a page with every level\'s roadmap', async () => {
  const file = path.join(workDir, 'planned.html');
  qmp('plan', path.join(dataDir, 'mesh_world.yaml'), '--planner', 'qmp', '--seed', '1',
    '--time-limit', '30', '--output', path.join(workDir, 'planned.json'), '--roadmap',
    '--view', file, '--quiet');
  const result = JSON.parse(fs.readFileSync(path.join(workDir, 'planned.json'), 'utf8'));
  check(result.levels.every((l) => l.roadmap && l.roadmap.vertices.length === l.vertices),
    'the result lacks a roadmap, or one of another size than the level\'s');
  const { page } = await open(file);
  const levels = await page.evaluate(() => window.qmpViewer.levelCount);
  check(levels === result.levels.length, `the page has ${levels} levels, the result ${result.levels.length}`);
  for (let k = 0; k < levels; ++k) {
    check(await page.evaluate((k) => window.qmpViewer.hasRoadmap(k), k), `level ${k} drew no roadmap`);
  }
  await page.close();
});

await test('the double L screenshot for the README', async () => {
  const page = await doubleLView();
  await page.evaluate(() => window.qmpViewer.setTime(window.qmpViewer.duration * 0.45));
  await settle(page);
  const shot = await page.screenshot();
  const out = path.join(workDir, 'double_l.png');
  fs.writeFileSync(out, shot);
  if (docsImage) fs.copyFileSync(out, path.resolve(docsImage));
  console.log(`    wrote ${out}${docsImage ? ` and ${docsImage}` : ''}`);
  check((await pixels(shot)).foreground > 0.05, 'the screenshot is blank');
});

await test('the Baxter page loads (time reported)', async () => {
  const urdf = sharedDir && path.join(sharedDir, 'assets', 'baxter', 'baxter.urdf');
  if (!urdf || !fs.existsSync(urdf)) return 'no ../shared/assets/baxter';
  const problem = path.join(workDir, 'baxter.yaml');
  fs.writeFileSync(problem, `name: baxter
robot:
  urdf: ${urdf}
  srdf: ${path.join(path.dirname(urdf), 'baxter.srdf')}
start: {}
goal:
  joints: {left_s0: 0.6, right_s0: -0.6, left_e1: 1.2, right_e1: 1.2}
`);
  // The viewer draws what it is given: a result without a path shows the
  // robot at its start, with the goal's ghost.
  const result = path.join(workDir, 'baxter_result.json');
  fs.writeFileSync(result, JSON.stringify({ status: 'timeout', planner: 'none', problem: 'baxter',
    waypoints: [], levels: [] }));
  const file = path.join(workDir, 'baxter.html');
  qmp('view', result, '--problem', problem, '-o', file);
  const { page, wall, loadMs, timings } = await open(file);
  const stats = await page.textContent('#stats');
  const kib = Math.round(fs.statSync(file).size / 1024);
  console.log(`    baxter page: ${kib} KiB, ${stats}; first frame ${Math.round(loadMs)} ms after ` +
    `navigation (${wall} ms wall, goal: under 3000 ms; load average ${os.loadavg()[0].toFixed(1)})`);
  const t = Object.entries(timings).map(([k, v]) => `${k} ${Math.round(v)}`).join(', ');
  console.log(`    ms after navigation: ${t}`);
  check((await pixels(await viewShot(page))).foreground > 0.02, 'the Baxter view is blank');
  fs.writeFileSync(path.join(workDir, 'baxter.png'), await page.screenshot());
  await page.close();
});

await test('qmp view refuses a built-in problem with one clear line', async () => {
  const result = path.join(workDir, 'builtin_result.json');
  fs.writeFileSync(result, JSON.stringify({ status: 'solved', problem: 'builtin:double-l',
    waypoints: [] }));
  const run = spawnSync(qmpPath, ['view', result, '-o', path.join(workDir, 'builtin.html')],
    { cwd: workDir, encoding: 'utf8' });
  check(run.status === 2, `expected exit 2, got ${run.status}`);
  check(/built-in problem/.test(run.stderr) && run.stderr.trim().split('\n').length === 1,
    `unclear message: ${run.stderr}`);
});

await test('no page asked for anything over the network', async () => {
  check(requests.length === 0, `requests: ${requests.join(', ')}`);
});

await browser.close();
fs.rmSync(userDataDir, { recursive: true, force: true });
console.log(`${results.passed} passed, ${results.failed} failed, ${results.skipped} skipped`);
process.exit(results.failed > 0 ? 1 : 0);
