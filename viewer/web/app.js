// The FAIS run viewer: fetches /api/run (fais_view, viewer/src/replay.cpp) once and redraws the
// map and the score marker for the chosen cycle. Everything it needs is in the bundle.
// Live mode (fais view --live, run.live in /api/run, viewer/src/live_state.cpp): the same page,
// which then polls /api/live?since=NEWEST every POLL_MS and appends each new cycle; the slider
// follows the newest cycle unless the user moved it back (dragging it to the end follows again).
import uPlot from 'uplot';
import 'uplot/dist/uPlot.min.css';
import './style.css';
import { FIERYNESS, ROAD, CLOSED_ROAD, MISSION, OTHER_PLAN, IGNITION, waterColour } from './palette.js';

const SVG = 'http://www.w3.org/2000/svg';
const POLL_MS = 500;

function svg(tag, attrs, parent) {
  const el = document.createElementNS(SVG, tag);
  for (const [k, v] of Object.entries(attrs)) el.setAttribute(k, v);
  if (parent) parent.appendChild(el);
  return el;
}

function pathOf(outline) {
  let d = '';
  for (let i = 0; i < outline.length; i += 2) d += (i ? 'L' : 'M') + outline[i] + ' ' + outline[i + 1];
  return d + 'Z';
}

// The last entry of `list` (sorted by entry[0], the cycle) at or before `cycle`.
function lastAtOrBefore(list, cycle) {
  let lo = 0, hi = list.length - 1, found = null;
  while (lo <= hi) {
    const mid = (lo + hi) >> 1;
    if (list[mid][0] <= cycle) { found = list[mid]; lo = mid + 1; } else hi = mid - 1;
  }
  return found;
}

/// Fieryness of every building that changed up to `cycle`; the others are unburnt (0).
export function fierynessAt(changes, cycle) {
  const out = new Map();
  for (const [c, building, fieryness] of changes) {
    if (c > cycle) break;
    out.set(building, fieryness);
  }
  return out;
}

function buildLegend(box, maxWater) {
  const fire = document.createElement('ul');
  FIERYNESS.forEach((f, i) => {
    const li = document.createElement('li');
    li.innerHTML = `<span class="swatch" style="background:${f.colour}"></span>${i} ${f.name}`;
    fire.appendChild(li);
  });
  const other = document.createElement('ul');
  const items = [
    [`<span class="swatch" style="background:${ROAD}"></span>road`],
    [`<span class="swatch" style="background:${CLOSED_ROAD}"></span>closed road`],
    [`<svg width="22" height="12"><circle cx="6" cy="6" r="5" fill="${waterColour(1)}" stroke="#111"/><circle cx="17" cy="6" r="5" fill="${waterColour(0)}" stroke="#111"/></svg>brigade, full / empty tank (${maxWater} l)`],
    [`<svg width="22" height="12"><circle cx="11" cy="6" r="5" fill="${waterColour(1)}" fill-opacity=".3" stroke="#999" stroke-dasharray="2 2"/></svg>brigade without an agent process`],
    [`<span class="swatch" style="background:${FIERYNESS[0].colour};border:2px solid #1565c0"></span>refuge`],
    [`<svg width="22" height="12"><rect x="6" y="1" width="10" height="10" fill="#fff" stroke="#111"/></svg>fire station`],
    [`<svg width="22" height="12"><line x1="0" y1="6" x2="22" y2="6" stroke="${MISSION}" stroke-width="2.5"/></svg>mission (station's order)`],
    [`<svg width="22" height="12"><line x1="0" y1="6" x2="22" y2="6" stroke="${OTHER_PLAN}" stroke-width="1.2" stroke-dasharray="6 4" opacity=".6"/></svg>other plan's target`],
    ...Object.entries(IGNITION).map(([cause, colour]) =>
      [`<svg width="22" height="12"><polygon points="11,0 22,6 11,12 0,6" fill="none" stroke="${colour}" stroke-width="2"/></svg>fire started: ${cause.replace('_', ' ')}`]),
  ];
  for (const [html] of items) {
    const li = document.createElement('li');
    li.innerHTML = html;
    other.appendChild(li);
  }
  box.append(fire, other);
}

function start(data) {
  const [width, height] = data.extent;
  const live = data.run.live === true;
  let first = data.cycles.length ? data.cycles[0] : 0;
  let last = data.cycles.length ? data.cycles[data.cycles.length - 1] : 0;
  document.getElementById('title').textContent = live
    ? `FAIS live viewer: ${data.run.map}, seed ${data.run.seed}, DDS domain ${data.run.domain}`
    : `FAIS run viewer: ${data.run.map}, seed ${data.run.seed}, team ${data.run.team || '?'} (${data.run.status})`;

  const map = document.getElementById('map');
  const pad = Math.max(width, height) * 0.01;
  map.setAttribute('viewBox', `${-pad} ${-pad} ${width + 2 * pad} ${height + 2 * pad}`);
  // RCRS y grows north, SVG y grows down.
  const world = svg('g', { transform: `translate(0 ${height}) scale(1 -1)` }, map);
  const roadLayer = svg('g', { id: 'roads' }, world);
  const buildingLayer = svg('g', { id: 'buildings' }, world);
  const ignitionLayer = svg('g', { id: 'ignitions' }, world);
  const missionLayer = svg('g', { id: 'missions' }, world);
  const agentLayer = svg('g', { id: 'agents' }, world);

  const centroids = new Map();
  const roads = new Map();
  for (const r of data.roads) {
    centroids.set(r.id, r.centroid);
    roads.set(r.id, svg('path', { d: pathOf(r.outline), class: 'road', fill: ROAD, 'data-id': r.id }, roadLayer));
  }
  const buildings = new Map();
  for (const b of data.buildings) {
    centroids.set(b.id, b.centroid);
    const cls = 'building' + (b.use === 'refuge' ? ' refuge' : '');
    buildings.set(b.id, svg('path', { d: pathOf(b.outline), class: cls, 'data-id': b.id, 'data-use': b.use }, buildingLayer));
  }

  let maxWater = data.agents.reduce((m, a) => a.states.reduce((n, s) => Math.max(n, s[3]), m), 1);
  const radius = Math.max(width, height) / 160;
  const agents = data.agents.map((a) => {
    const shape = a.kind === 'station'
      ? svg('rect', { width: 2 * radius, height: 2 * radius, class: 'agent station', fill: '#fff' }, agentLayer)
      : svg('circle', { r: radius, class: 'agent' + (a.controlled ? '' : ' uncontrolled') }, agentLayer);
    shape.setAttribute('data-id', a.id);
    return { ...a, shape };
  });
  const agentById = new Map(agents.map((a) => [a.id, a]));
  const legend = document.getElementById('legend');
  buildLegend(legend, maxWater);

  // The score curve; the marker at the current cycle is drawn by a hook on every redraw.
  let current = first;
  const box = document.getElementById('score');
  const plotted = [data.cycles.slice(), data.scores.map((s) => (s === null ? null : s))];
  const plot = new uPlot({
    width: box.clientWidth || 800,
    height: 200,
    // At least one cycle wide: with a single cycle (live mode's first poll) uPlot's own range is
    // narrower than the smallest step in `incrs`, it finds no step for the axis and its draw
    // throws ('object null is not iterable' in drawAxesGrid); with none, a placeholder range.
    scales: { x: { time: false, range: (u, min, max) => (min == null || max == null ? [0, 1] : [min, Math.max(max, min + 1)]) } },
    axes: [{ label: 'cycle', incrs: [1, 2, 5, 10, 20, 25, 50, 100, 200, 500] }, { label: 'score', size: 60 }],
    series: [{ label: 'cycle' }, { label: 'building damage score', stroke: '#c62828', width: 2 }],
    legend: { show: true },
    hooks: {
      draw: [(u) => {
        const x = Math.round(u.valToPos(current, 'x', true));
        const ctx = u.ctx;
        ctx.save();
        ctx.strokeStyle = '#1565c0';
        ctx.lineWidth = 2 * devicePixelRatio;
        ctx.beginPath();
        ctx.moveTo(x, u.bbox.top);
        ctx.lineTo(x, u.bbox.top + u.bbox.height);
        ctx.stroke();
        ctx.restore();
      }],
    },
  }, plotted, box);
  box.dataset.scores = JSON.stringify(data.scores);
  if (!data.cycles.length) box.dataset.empty = 'true';
  // Clicking the chart picks that cycle.
  plot.over.addEventListener('click', (e) => setCycle(Math.round(plot.posToVal(e.offsetX, 'x'))));
  window.addEventListener('resize', () => plot.setSize({ width: box.clientWidth || 800, height: 200 }));

  const slider = document.getElementById('cycle');
  const label = document.getElementById('cycle-label');
  const readout = document.getElementById('readout');
  slider.min = first;
  slider.max = last;
  slider.disabled = !data.cycles.length;
  // Live mode: whether the page moves on to each new cycle (the user did not move back).
  let following = true;

  function setCycle(wanted) {
    const cycle = Math.max(first, Math.min(last, Number.isFinite(wanted) ? wanted : first));
    current = cycle;
    following = cycle >= last;
    const fieryness = fierynessAt(data.fieryness, cycle);
    for (const [id, el] of buildings) {
      const f = fieryness.get(id) ?? 0;
      el.setAttribute('fill', FIERYNESS[f].colour);
      el.setAttribute('data-fieryness', f);
    }
    for (const c of data.closures) {
      const el = roads.get(c.road);
      if (!el) continue;
      const closed = cycle < c.open_at;
      el.setAttribute('fill', closed ? CLOSED_ROAD : ROAD);
      el.classList.toggle('closed', closed);
    }
    // Where fires started by the cycle shown, and how many by each cause (the record's ignition table).
    ignitionLayer.replaceChildren();
    const ignited = { scenario: 0, random: 0, gas_station: 0, spread: 0 };
    for (const [c, building, cause, source] of data.ignitions ?? []) {
      if (c > cycle) break;
      ignited[cause] = (ignited[cause] ?? 0) + 1;
      if (!IGNITION[cause] || !centroids.has(building)) continue;
      const [bx, by] = centroids.get(building);
      const r = 1.6 * radius;
      svg('polygon', {
        points: `${bx},${by - r} ${bx + r},${by} ${bx},${by + r} ${bx - r},${by}`,
        class: 'ignition', fill: 'none', stroke: IGNITION[cause], 'stroke-width': radius / 3,
        'data-building': building, 'data-cause': cause, 'data-cycle': c, 'data-source': source,
      }, ignitionLayer);
    }
    missionLayer.replaceChildren();
    for (const a of agents) {
      const s = lastAtOrBefore(a.states, cycle);
      if (!s) { a.shape.setAttribute('visibility', 'hidden'); continue; }
      const [, x, y, water, hp, status] = s;
      a.shape.setAttribute('visibility', 'visible');
      if (a.kind === 'station') {
        a.shape.setAttribute('x', x - radius);
        a.shape.setAttribute('y', y - radius);
      } else {
        a.shape.setAttribute('cx', x);
        a.shape.setAttribute('cy', y);
        a.shape.setAttribute('fill', waterColour(water / maxWater));
      }
      a.shape.setAttribute('data-water', water);
      a.shape.setAttribute('data-status', status);
      a.shape.setAttribute('opacity', hp > 0 ? 1 : 0.4);
      const t = lastAtOrBefore(a.targets, cycle);
      if (t && t[2] >= 0 && centroids.has(t[2])) {
        const [tx, ty] = centroids.get(t[2]);
        const mission = t[1] === 'mission';
        svg('line', {
          x1: x, y1: y, x2: tx, y2: ty,
          class: mission ? 'mission' : 'other-plan',
          stroke: mission ? MISSION : OTHER_PLAN,
          'data-agent': a.id, 'data-plan': t[1], 'data-target': t[2],
        }, missionLayer);
      }
    }
    const i = data.cycles.indexOf(cycle);
    const score = i >= 0 && data.scores[i] !== null ? data.scores[i].toFixed(4) : '-';
    const onFire = i >= 0 ? data.on_fire[i] : '-';
    slider.value = cycle;
    label.textContent = `${cycle} / ${last}`;
    readout.textContent = `score ${score}, ${onFire} buildings on fire; fires started: ${ignited.scenario} scenario, `
      + `${ignited.random} random, ${ignited.gas_station} gas station, ${ignited.spread} spread`;
    plot.redraw(false);
    if (live) showLive();
    const url = new URL(window.location.href);
    url.searchParams.set('cycle', cycle);
    window.history.replaceState(null, '', url);
    document.documentElement.dataset.cycle = cycle;
    window.faisView.cycle = cycle;
  }

  slider.addEventListener('input', () => setCycle(Number(slider.value)));

  const play = document.getElementById('play');
  let timer = null;
  function pause() { clearInterval(timer); timer = null; play.textContent = 'Play'; }
  play.disabled = false;
  play.addEventListener('click', () => {
    if (timer) return pause();
    if (current >= last) setCycle(first);
    play.textContent = 'Pause';
    timer = setInterval(() => (current >= last ? pause() : setCycle(current + 1)), 150);
  });

  const hover = document.getElementById('hover');
  map.addEventListener('mouseover', (e) => {
    const el = e.target.closest('[data-id]');
    if (!el) return;
    const f = el.getAttribute('data-fieryness');
    const what = el.classList.contains('building') ? `building ${el.dataset.id} (${el.dataset.use}): ${FIERYNESS[f].name}`
      : el.classList.contains('road') ? `road ${el.dataset.id}${el.classList.contains('closed') ? ' (closed)' : ''}`
      : `agent ${el.dataset.id}: ${el.dataset.status ? el.dataset.status + ', ' : ''}${el.dataset.water} l`;
    hover.textContent = what;
  });

  // ---- live mode -------------------------------------------------------------------------
  const liveBox = document.getElementById('live');
  let liveStatus = data.live ?? null;
  let lostSince = null;  // the error of the last poll, if it failed

  function showLive() {
    if (!liveStatus) return;
    const total = liveStatus.last_cycle ?? '?';
    let text = liveStatus.state === 'waiting' ? `live: waiting for the first cycle (run of ${total} cycles)`
      : `live: ${data.cycles.length} cycles so far, newest ${last} of ${total}`;
    if (liveStatus.state === 'ended') text += ', the run ended';
    else if (liveStatus.state === 'running') text += following ? ' (following)' : ' (moved back: drag to the end to follow)';
    if (liveStatus.joined_late) text += `; joined at cycle ${first}: buildings that changed before show unburnt until they change again`;
    text += '; no target lines or fire starts live (they come from the reports and the record at the end: replay its folder)';
    if (lostSince) text += `; cannot reach fais view (${lostSince}), retrying`;
    liveBox.textContent = text;
    liveBox.hidden = false;
    liveBox.dataset.state = liveStatus.state;
    document.documentElement.dataset.following = following;
  }

  // Appends what /api/live?since=... returned (viewer/include/fais/viewer/live_state.hpp).
  function extend(inc) {
    liveStatus = inc.live;
    for (const a of agents) {
      const controlled = inc.controlled.includes(a.id);
      if (controlled !== a.controlled && a.kind !== 'station') a.shape.classList.toggle('uncontrolled', !controlled);
      a.controlled = controlled;
    }
    if (!inc.cycles.length) return showLive();
    const wasFollowing = following || !data.cycles.length;
    data.cycles.push(...inc.cycles);
    data.scores.push(...inc.scores);
    data.on_fire.push(...inc.on_fire);
    data.fieryness.push(...inc.fieryness);
    let water = maxWater;
    for (const [c, id, x, y, w, hp, status] of inc.states) {
      const a = agentById.get(id);
      if (!a) continue;
      a.states.push([c, x, y, w, hp, status]);
      water = Math.max(water, w);
    }
    if (water > maxWater) {
      maxWater = water;
      legend.replaceChildren();
      buildLegend(legend, maxWater);
    }
    first = data.cycles[0];
    last = data.cycles[data.cycles.length - 1];
    slider.min = first;
    slider.max = last;
    slider.disabled = false;
    plot.setData([data.cycles.slice(), data.scores.slice()]);
    box.dataset.scores = JSON.stringify(data.scores);
    delete box.dataset.empty;
    window.faisView.last = last;
    if (wasFollowing) setCycle(last);
    else {
      following = false;
      label.textContent = `${current} / ${last}`;
      showLive();
    }
  }

  async function poll() {
    try {
      const since = data.cycles.length ? data.cycles[data.cycles.length - 1] : -1;
      const r = await fetch(`api/live?since=${since}`);
      if (!r.ok) throw new Error(`HTTP ${r.status}`);
      lostSince = null;
      extend(await r.json());
      window.faisView.polls += 1;
      if (liveStatus.state === 'ended') return;  // nothing newer will come
    } catch (e) {
      lostSince = e.message;
      showLive();
    }
    setTimeout(poll, lostSince ? 4 * POLL_MS : POLL_MS);
  }

  window.faisView = {
    data, cycles: data.cycles, scores: data.scores, cycle: null, setCycle, live, last, polls: 0,
    following: () => following,
    liveState: () => liveStatus,
    plotted: () => plot.data.map((series) => Array.from(series)),
  };
  const asked = Number(new URLSearchParams(window.location.search).get('cycle'));
  setCycle(new URLSearchParams(window.location.search).has('cycle') ? asked : live ? last : first);
  window.faisView.ready = true;
  document.documentElement.dataset.ready = 'true';
  if (live) poll();
}

fetch('api/run')
  .then((r) => (r.ok ? r.json() : Promise.reject(new Error(`/api/run: HTTP ${r.status}`))))
  .then(start)
  .catch((e) => {
    const el = document.getElementById('error');
    el.hidden = false;
    el.textContent = `Cannot show the run: ${e.message}`;
    document.documentElement.dataset.error = e.message;
  });
