// The panel: what was planned and how, the levels with their toggles, the
// playback controls and what else to show. Element ids are stable, for the
// tests and for users' own scripts: play, scrub, speed, level-toggle-<k>
// (k from 0, coarse to fine), ghost-toggle, world-toggle, path-toggle,
// grid-toggle, world-opacity.

function element(tag, attributes = {}, children = []) {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attributes)) {
    if (k === 'text') e.textContent = v;
    else if (k === 'className') e.className = v;
    else e.setAttribute(k, v);
  }
  for (const c of children) e.append(c);
  return e;
}

function formatNumber(value, digits) {
  return typeof value === 'number' && Number.isFinite(value) ? value.toPrecision(digits) : '–';
}

function checkbox(id, text, checked, onChange, swatch) {
  const input = element('input', { type: 'checkbox', id });
  input.checked = checked;
  input.addEventListener('change', () => onChange(input.checked));
  const label = element('label', { for: id });
  if (swatch) label.append(element('span', { className: 'swatch', style: `background:${swatch}` }));
  label.append(text);
  return element('div', { className: 'row' }, [input, label]);
}

/// Fills `panel` and calls `actions` when the user changes something.
export function buildPanel(panel, data, colours, actions) {
  const info = data.info;
  panel.append(element('h1', { text: `${info.problem}` }));

  const solved = info.status === 'solved';
  const summary = element('table');
  const row = (name, value, className) => summary.append(element('tr', {}, [
    element('td', { text: name }), element('td', { text: value, className: className || '' })]));
  row('planner', info.planner ?? '–');
  row('status', info.status ?? '–', solved ? 'status-solved' : 'status-other');
  row('time', typeof info.time === 'number' ? `${info.time.toFixed(3)} s` : '–');
  row('path length', formatNumber(info.length, 4));
  row('waypoints', String(data.frames.waypoints));
  panel.append(summary);
  if (info.reason) panel.append(element('div', { className: 'note', text: info.reason }));

  panel.append(element('h2', { text: 'Levels' }));
  if (data.levels.length === 0) {
    panel.append(element('div', { className: 'note', text: 'The result lists no levels.' }));
  }
  const levels = element('table');
  levels.append(element('tr', {}, [element('td', { text: '' }),
    element('td', { className: 'num note', text: 'vertices' }),
    element('td', { className: 'num note', text: 'edges' })]));
  data.levels.forEach((level, k) => {
    const toggle = checkbox(`level-toggle-${k}`, level.name, true,
      (on) => actions.levelVisible(k, on), colours[k]);
    toggle.title = level.roadmap
      ? `roadmap drawn through link '${level.link}'`
      : 'no roadmap in the result (plan with --roadmap)';
    const count = (v) => (v === null || v === undefined ? '–' : String(v));
    levels.append(element('tr', {}, [element('td', {}, [toggle]),
      element('td', { className: 'num', text: count(level.vertices) }),
      element('td', { className: 'num', text: count(level.edges) })]));
  });
  if (data.levels.length > 0) panel.append(levels);
  if (data.levels.length > 0 && !data.levels.some((l) => l.roadmap)) {
    panel.append(element('div', { className: 'note' }, ['No roadmaps in this result: plan with ',
      element('code', { text: '--roadmap' }), ' to see them.']));
  }

  panel.append(element('h2', { text: 'Path' }));
  const play = element('button', { id: 'play', type: 'button', text: 'Play' });
  play.addEventListener('click', () => actions.togglePlay());
  const scrub = element('input', { id: 'scrub', type: 'range', min: '0', max: '1000', value: '0',
    'aria-label': 'time along the path' });
  scrub.addEventListener('input', () => actions.scrub(Number(scrub.value) / 1000));
  const speed = element('select', { id: 'speed', 'aria-label': 'speed' });
  for (const s of [0.25, 0.5, 1, 2, 4]) {
    const option = element('option', { value: String(s), text: `${s}×` });
    if (s === 1) option.selected = true;
    speed.append(option);
  }
  speed.addEventListener('change', () => actions.speed(Number(speed.value)));
  panel.append(element('div', { className: 'row' }, [play, scrub, speed]));

  panel.append(element('h2', { text: 'Show' }));
  panel.append(checkbox('ghost-toggle', 'start and goal ghosts', true, actions.ghosts,
    null));
  panel.append(checkbox('path-toggle', `path of link '${data.frames.traceLink}'`, true, actions.path,
    null));
  panel.append(checkbox('world-toggle', `world (${data.world.length} obstacles)`, true,
    actions.world, null));
  panel.append(checkbox('grid-toggle', 'grid', true, actions.grid, null));
  const opacity = element('input', { id: 'world-opacity', type: 'range', min: '0.1', max: '1',
    step: '0.05', value: String(actions.initialOpacity) });
  opacity.addEventListener('input', () => actions.worldOpacity(Number(opacity.value)));
  panel.append(element('div', { className: 'row' }, [element('span', { text: 'world opacity' }),
    opacity]));
  panel.append(element('div', { className: 'note', id: 'stats' }));
  panel.append(element('div', { className: 'note',
    text: 'Drag to orbit, right-drag to pan, wheel to zoom.' }));

  return {
    setPlaying(on) { play.textContent = on ? 'Pause' : 'Play'; },
    setFraction(f) { scrub.value = String(Math.round(f * 1000)); },
    setStats(text) { document.getElementById('stats').textContent = text; },
  };
}
