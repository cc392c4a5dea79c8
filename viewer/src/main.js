// qmp's viewer: the robot moving along its path through the world, with
// its start and goal ghosts and each level's roadmap. Everything is in the
// page (see include/qmp/view/scene.h for the data); it loads nothing.
//
// window.qmpViewer lets tests and scripts drive the page: setTime(s),
// play(), pause(), levelVisible(k), setLevelVisible(k, on), render().
import * as THREE from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import { buildPanel } from './panel.js';
import {
  GeometryCache, LEVEL_COLOURS, RobotInstance, buildLevel, buildWorld, fatLine, float32,
  solidMaterial,
} from './scene.js';

/// Seconds for the whole path at 1×, from the number of frames, so that a
/// short path is not a blink and a long one not a crawl.
function baseDuration(frameCount) {
  return Math.min(20, Math.max(4, frameCount / 60));
}

/// True for a software renderer (SwiftShader, llvmpipe).
function softwareRenderer(gl) {
  const info = gl.getExtension('WEBGL_debug_renderer_info');
  const name = info ? String(gl.getParameter(info.UNMASKED_RENDERER_WEBGL)) : '';
  return /swiftshader|llvmpipe|software/i.test(name);
}

/// The renderer, without multisampling on a software renderer, where it
/// costs seconds of the first frame. The canvas's own context, made
/// without it, tells which renderer this is: losing a separate probe
/// context held the GPU process for 0.28 s before the page's own context
/// could start (a chromium trace of a first load on SwiftShader). On a GPU,
/// a fresh canvas gets an antialiased context instead.
function makeRenderer(canvas) {
  // three.js's own attributes, but for antialias.
  const gl = canvas.getContext('webgl2', { alpha: true, depth: true, stencil: false,
    antialias: false, premultipliedAlpha: true, preserveDrawingBuffer: false });
  if (!gl || softwareRenderer(gl)) return new THREE.WebGLRenderer({ canvas, context: gl });
  const lose = gl.getExtension('WEBGL_lose_context');
  if (lose) lose.loseContext();
  const fresh = canvas.cloneNode(false);
  canvas.replaceWith(fresh);
  return new THREE.WebGLRenderer({ canvas: fresh, antialias: true });
}

function start() {
  // Milliseconds since navigation, for the tests' load-time report.
  const timings = { scriptStart: performance.now() };
  const data = JSON.parse(document.getElementById('qmp-data').textContent);
  timings.dataParsed = performance.now();
  const renderer = makeRenderer(document.getElementById('view'));
  const canvas = renderer.domElement;
  renderer.setPixelRatio(window.devicePixelRatio || 1);
  renderer.setSize(window.innerWidth, window.innerHeight, false);
  const resolution = new THREE.Vector2(window.innerWidth, window.innerHeight);

  const scene = new THREE.Scene();
  scene.background = new THREE.Color('#eef0f3');
  const geometries = new GeometryCache(data.meshes);

  // The robot, and its ghosts at the start and the goal.
  const robotMaterials = new Map();
  const robotMaterial = (part) => {
    // Colours unlike any level's; collision shapes a shade darker.
    const colour = part.set === 'visual' ? '#8fa3bf' : '#5d6d84';
    if (!robotMaterials.has(colour)) robotMaterials.set(colour, solidMaterial(colour));
    return robotMaterials.get(colour);
  };
  const robot = new RobotInstance(data.robot, geometries, robotMaterial);
  robot.group.name = 'robot';
  scene.add(robot.group);
  const ghosts = new THREE.Group();
  ghosts.name = 'ghosts';
  const startMaterial = solidMaterial('#2ca02c', 0.28);
  const goalMaterial = solidMaterial('#d62728', 0.28);
  // A ghost exactly where the robot is fails the depth test, so that it does
  // not tint the robot at the start and the goal.
  startMaterial.depthFunc = THREE.LessDepth;
  goalMaterial.depthFunc = THREE.LessDepth;
  const startGhost = new RobotInstance(data.robot, geometries, () => startMaterial);
  const goalGhost = new RobotInstance(data.robot, geometries, () => goalMaterial);
  const startPoses = float32(data.start);
  const goalPoses = float32(data.goal);
  startGhost.showFrame(startPoses, 0);
  goalGhost.showFrame(goalPoses, 0);
  ghosts.add(startGhost.group, goalGhost.group);
  scene.add(ghosts);

  // The world, see-through by default so that narrow passages show.
  const initialOpacity = data.world.length > 0 ? 0.4 : 1;
  const worldMaterial = solidMaterial('#a9afb8', initialOpacity);
  // The ghosts' depth test, so that the two share their GPU state.
  worldMaterial.depthFunc = THREE.LessDepth;
  const world = buildWorld(data.world, geometries, worldMaterial);
  scene.add(world);

  // The path and the levels' roadmaps.
  const frames = data.frames;
  const poses = float32(frames.poses);
  const trace = float32(frames.trace);
  const lines = [];
  // A ghost is not drawn while the robot stands on it, at the first or the
  // last frame where those have the ghost's poses. It would fail the depth
  // test all but everywhere (on the Baxter page, 77 pixels of 960000 passed,
  // specks where the two programs' depths round apart), and on SwiftShader
  // it was a third of the first frame's triangles.
  const linkFloats = data.robot.links.length * 7;
  const atFrame = (ghost, frame) => ghost.every((v, i) => v === poses[frame * linkFloats + i]);
  const startAtFirst = atFrame(startPoses, 0);
  const goalAtLast = atFrame(goalPoses, frames.count - 1);
  const pathLine = frames.count > 1 ? fatLine(Array.from(trace), '#1d232b', 2, resolution) : null;
  if (pathLine) {
    pathLine.name = 'path';
    lines.push(pathLine);
    scene.add(pathLine);
  }
  const levelGroups = data.levels.map((level, k) => {
    const group = buildLevel(level, LEVEL_COLOURS[k % LEVEL_COLOURS.length], resolution);
    group.traverse((o) => { if (o.isLine2) lines.push(o); });
    scene.add(group);
    return group;
  });

  // Frame the motion: the robot at a spread of frames and at its ghosts.
  const focus = new THREE.Box3();
  const step = Math.max(1, Math.floor(frames.count / 24));
  for (let f = 0; f < frames.count; f += step) {
    robot.showFrame(poses, f);
    focus.expandByObject(robot.group);
  }
  robot.showFrame(poses, frames.count - 1);
  focus.expandByObject(robot.group);
  focus.expandByObject(ghosts);
  if (focus.isEmpty()) focus.setFromCenterAndSize(new THREE.Vector3(), new THREE.Vector3(1, 1, 1));
  const centre = focus.getCenter(new THREE.Vector3());
  const radius = Math.max(0.05, focus.getSize(new THREE.Vector3()).length() / 2);

  const camera = new THREE.PerspectiveCamera(40, window.innerWidth / window.innerHeight,
    radius / 100, radius * 400);
  camera.up.set(0, 0, 1);
  // The panel covers the left of the view: the scene is centred, and fitted,
  // in the part right of it (where the window is wide enough to have one).
  const panelElement = document.getElementById('panel');
  const uncovered = () => {
    const covered = panelElement.getBoundingClientRect().right + 10;
    return covered < window.innerWidth / 2 ? covered : 0;
  };
  const fitView = () => {
    const w = window.innerWidth;
    const h = window.innerHeight;
    const p = uncovered();
    camera.aspect = w / h;
    if (p > 0) camera.setViewOffset(w + p, h, 0, 0, w, h);
    else camera.clearViewOffset();
    camera.updateProjectionMatrix();
    return (w - p) / h;
  };
  const freeAspect = fitView();
  const halfFov = THREE.MathUtils.degToRad(camera.fov / 2);
  const halfWidthFov = Math.atan(Math.tan(halfFov) * freeAspect);
  const distance = radius / Math.sin(Math.min(halfFov, halfWidthFov)) * 1.05;
  camera.position.copy(centre).add(new THREE.Vector3(0.7, -1, 0.6).normalize().multiplyScalar(distance));
  const controls = new OrbitControls(camera, canvas);
  controls.target.copy(centre);
  controls.update();

  scene.add(new THREE.HemisphereLight('#ffffff', '#7d7f86', 1.6).translateZ(1));
  const sun = new THREE.DirectionalLight('#ffffff', 1.8);
  sun.position.copy(centre).add(new THREE.Vector3(2, -3, 5).multiplyScalar(radius));
  sun.target.position.copy(centre);
  scene.add(sun, sun.target);

  // A round size (1, 2 or 5 times a power of ten) of about the motion's.
  const unit = Math.pow(10, Math.floor(Math.log10(radius * 4)));
  const gridSize = [1, 2, 5, 10].find((m) => m * unit >= radius * 4) * unit;
  const grid = new THREE.GridHelper(gridSize, 20, '#9aa1ab', '#c9cdd3');
  grid.rotateX(Math.PI / 2);
  grid.position.set(centre.x, centre.y, focus.min.z);
  scene.add(grid);

  // Playback: time t in [0, duration] maps to a fractional frame.
  const duration = baseDuration(frames.count);
  let time = 0;
  let speed = 1;
  let playing = false;
  let last = null;
  const qa = new THREE.Quaternion();
  const qb = new THREE.Quaternion();
  let panel = null;

  const render = () => renderer.render(scene, camera);
  const showTime = (t) => {
    time = Math.min(Math.max(t, 0), duration);
    const u = frames.count > 1 ? (time / duration) * (frames.count - 1) : 0;
    const f = Math.min(Math.floor(u), Math.max(0, frames.count - 2));
    if (frames.count > 1) robot.showBetween(poses, f, u - f, qa, qb);
    else robot.showFrame(poses, 0);
    startGhost.group.visible = !(startAtFirst && u === 0);
    goalGhost.group.visible = !(goalAtLast && u === frames.count - 1);
    if (panel) panel.setFraction(duration > 0 ? time / duration : 0);
  };
  const tick = (now) => {
    if (last !== null) {
      let t = time + ((now - last) / 1000) * speed;
      if (t > duration) t = 0; // loop
      showTime(t);
    }
    last = now;
    render();
  };
  const setPlaying = (on) => {
    playing = on && frames.count > 1;
    last = null;
    renderer.setAnimationLoop(playing ? tick : null);
    if (panel) panel.setPlaying(playing);
    render();
  };

  panel = buildPanel(document.getElementById('panel'), data, LEVEL_COLOURS, {
    togglePlay: () => setPlaying(!playing),
    scrub: (fraction) => { showTime(fraction * duration); render(); },
    speed: (s) => { speed = s; },
    levelVisible: (k, on) => { levelGroups[k].visible = on; render(); },
    ghosts: (on) => { ghosts.visible = on; render(); },
    path: (on) => { if (pathLine) pathLine.visible = on; render(); },
    world: (on) => { world.visible = on; render(); },
    grid: (on) => { grid.visible = on; render(); },
    worldOpacity: (o) => {
      worldMaterial.opacity = o;
      worldMaterial.transparent = o < 1;
      worldMaterial.depthWrite = o >= 1;
      worldMaterial.needsUpdate = true;
      render();
    },
    initialOpacity,
  });
  panel.setStats(`${data.meshes.length} meshes (${geometries.triangles} triangles), ` +
    `${data.robot.parts.length} robot parts, ${frames.count} frames`);

  controls.addEventListener('change', () => { if (!playing) render(); });
  window.addEventListener('resize', () => {
    fitView();
    renderer.setSize(window.innerWidth, window.innerHeight, false);
    resolution.set(window.innerWidth, window.innerHeight);
    for (const l of lines) l.material.resolution.copy(resolution);
    render();
  });

  timings.sceneBuilt = performance.now();
  showTime(0);
  render();
  // Waits for the GPU, so that the timing includes compiling the shaders
  // and drawing the first frame, not only issuing them: reading a pixel
  // does, where chromium's gl.finish() is only a flush.
  const gl = renderer.getContext();
  gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, new Uint8Array(4));
  timings.firstRender = performance.now();
  // What the first frame drew, for the load-time report.
  const firstFrameDrawn = { drawCalls: renderer.info.render.calls,
    triangles: renderer.info.render.triangles, programs: renderer.info.programs.length };
  const api = {
    ready: false,
    loadMs: null,
    duration,
    frameCount: frames.count,
    levelCount: levelGroups.length,
    setTime: (t) => { showTime(t); render(); },
    time: () => time,
    play: () => setPlaying(true),
    pause: () => setPlaying(false),
    isPlaying: () => playing,
    levelVisible: (k) => levelGroups[k].visible,
    // Whether the start and the goal ghost are drawn now (both hidden by
    // the panel's ghost toggle, each while the robot stands on it).
    ghostsDrawn: () => [ghosts.visible && startGhost.group.visible,
      ghosts.visible && goalGhost.group.visible],
    setLevelVisible: (k, on) => { levelGroups[k].visible = on; render(); },
    hasRoadmap: (k) => levelGroups[k].children.length > 0,
    // Obstacles drawn from the page's meshes (primitives have their own types).
    worldMeshCount: () => world.children.filter((m) => m.geometry.type === 'BufferGeometry')
      .length,
    render,
    scene,
    timings,
    firstFrameDrawn,
  };
  window.qmpViewer = api;
  // Ready once the first frame has been painted: the second animation
  // frame starts after the first one was handed to the compositor.
  requestAnimationFrame(() => requestAnimationFrame(() => {
    api.loadMs = performance.now();
    timings.firstFrame = api.loadMs;
    api.ready = true;
  }));
}

try {
  start();
} catch (e) {
  document.getElementById('error').textContent = `The viewer failed: ${e && e.message ? e.message : e}`;
  window.qmpViewer = { ready: false, error: String(e) };
  throw e;
}
