// The FAIS run viewer: fetches /api/run (fais_view, viewer/src/replay.cpp) once and redraws the
// map and the score marker for the chosen cycle. Everything it needs is in the bundle.
import uPlot from 'uplot';
import 'uplot/dist/uPlot.min.css';
import './style.css';
import { FIERYNESS, ROAD, CLOSED_ROAD, MISSION, OTHER_PLAN, waterColour } from './palette.js';

const SVG = 'http://www.w3.org/2000/svg';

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
  const first = data.cycles.length ? data.cycles[0] : 0;
  const last = data.cycles.length ? data.cycles[data.cycles.length - 1] : 0;
  document.getElementById('title').textContent =
    `FAIS run viewer: ${data.run.map}, seed ${data.run.seed}, team ${data.run.team || '?'} (${data.run.status})`;

  const map = document.getElementById('map');
  const pad = Math.max(width, height) * 0.01;
  map.setAttribute('viewBox', `${-pad} ${-pad} ${width + 2 * pad} ${height + 2 * pad}`);
  // RCRS y grows north, SVG y grows down.
  const world = svg('g', { transform: `translate(0 ${height}) scale(1 -1)` }, map);
  const roadLayer = svg('g', { id: 'roads' }, world);
  const buildingLayer = svg('g', { id: 'buildings' }, world);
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

  const maxWater = data.agents.reduce((m, a) => a.states.reduce((n, s) => Math.max(n, s[3]), m), 1);
  const radius = Math.max(width, height) / 160;
  const agents = data.agents.map((a) => {
    const shape = a.kind === 'station'
      ? svg('rect', { width: 2 * radius, height: 2 * radius, class: 'agent station', fill: '#fff' }, agentLayer)
      : svg('circle', { r: radius, class: 'agent' + (a.controlled ? '' : ' uncontrolled') }, agentLayer);
    shape.setAttribute('data-id', a.id);
    return { ...a, shape };
  });
  buildLegend(document.getElementById('legend'), maxWater);

  // The score curve; the marker at the current cycle is drawn by a hook on every redraw.
  let current = first;
  const box = document.getElementById('score');
  const plotted = [data.cycles.slice(), data.scores.map((s) => (s === null ? null : s))];
  const plot = new uPlot({
    width: box.clientWidth || 800,
    height: 200,
    scales: { x: { time: false } },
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
  // Clicking the chart picks that cycle.
  plot.over.addEventListener('click', (e) => setCycle(Math.round(plot.posToVal(e.offsetX, 'x'))));
  window.addEventListener('resize', () => plot.setSize({ width: box.clientWidth || 800, height: 200 }));

  const slider = document.getElementById('cycle');
  const label = document.getElementById('cycle-label');
  const readout = document.getElementById('readout');
  slider.min = first;
  slider.max = last;
  slider.disabled = false;

  function setCycle(wanted) {
    const cycle = Math.max(first, Math.min(last, Number.isFinite(wanted) ? wanted : first));
    current = cycle;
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
    readout.textContent = `score ${score}, ${onFire} buildings on fire`;
    plot.redraw(false);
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
      : `agent ${el.dataset.id}: ${el.dataset.status}, ${el.dataset.water} l`;
    hover.textContent = what;
  });

  window.faisView = {
    data, cycles: data.cycles, scores: data.scores, cycle: null, setCycle,
    plotted: () => plot.data.map((series) => Array.from(series)),
  };
  const asked = Number(new URLSearchParams(window.location.search).get('cycle'));
  setCycle(new URLSearchParams(window.location.search).has('cycle') ? asked : first);
  window.faisView.ready = true;
  document.documentElement.dataset.ready = 'true';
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
