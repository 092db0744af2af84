// What the viewer's browser tests share: their environment, the record read with the sqlite3 CLI,
// waiting on a child's output and exit, a page that notes its errors and foreign requests, and the
// comparison of what is drawn with the record.
//
// Environment (set by viewer/CMakeLists.txt): FAIS_ROOT, FAIS_BIN, FAIS_NODE_MODULES,
// FAIS_CHROMIUM, FAIS_SQLITE3, FAIS_ARTEFACTS.
import { execFileSync } from 'node:child_process';
import { createRequire } from 'node:module';
import path from 'node:path';

export const env = (name) => {
  const v = process.env[name];
  if (!v) throw new Error(`${name} is not set (run this through ctest)`);
  if (v.endsWith('-NOTFOUND')) throw new Error(`${name}: not found when CMake ran (launch/bootstrap.sh installs chromium and sqlite3)`);
  return v;
};
export const ROOT = env('FAIS_ROOT');
export const BIN = env('FAIS_BIN');
export const ARTEFACTS = env('FAIS_ARTEFACTS');
const SQLITE3 = env('FAIS_SQLITE3');
export const { chromium } = createRequire(path.join(env('FAIS_NODE_MODULES'), 'noop.js'))('playwright-core');

// The tests' own copy of the legend (viewer/web/palette.js): a wrong mapping on the page fails here.
const FIERYNESS_COLOURS = ['#d8d2c4', '#ffd54f', '#fb8c00', '#d50000', '#4fc3f7', '#a5d6a7', '#43a047', '#1b5e20', '#263238'];
const rgb = (hex) => `rgb(${parseInt(hex.slice(1, 3), 16)}, ${parseInt(hex.slice(3, 5), 16)}, ${parseInt(hex.slice(5, 7), 16)})`;

export const sql = (db, query) => {
  const out = execFileSync(SQLITE3, ['-readonly', '-json', db, query], { encoding: 'utf8' });
  return out.trim() ? JSON.parse(out) : [];
};

/// Each building's fieryness at `cycle`: its last change up to it (none: 0).
export const fierynessAt = (db, cycle) => {
  const fieryness = new Map();
  for (const r of sql(db, `SELECT building, fieryness FROM building_change WHERE cycle <= ${cycle} ORDER BY cycle, rowid`)) {
    fieryness.set(r.building, r.fieryness);
  }
  return fieryness;
};
export const agentsAt = (db, cycle) => new Map(sql(db, `SELECT agent, x, y, water_l FROM agent_state WHERE cycle = ${cycle}`).map((r) => [r.agent, r]));

// Resolves with the first match of `re` in the child's output, or rejects at the deadline or
// if the child exits first.
export function waitForOutput(child, name, re, ms) {
  return new Promise((resolve, reject) => {
    let seen = '';
    const timer = setTimeout(() => reject(new Error(`${name} printed nothing like ${re} within ${ms} ms:\n${seen}`)), ms);
    const look = (chunk) => {
      seen += chunk;
      const m = seen.match(re);
      if (m) { clearTimeout(timer); resolve(m); }
    };
    child.stdout.on('data', look);
    child.stderr?.on('data', (chunk) => { seen += chunk; });
    child.on('exit', (code, signal) => { clearTimeout(timer); reject(new Error(`${name} exited ${code ?? signal}:\n${seen}`)); });
  });
}

export function exited(child, ms) {
  return new Promise((resolve, reject) => {
    if (child.exitCode !== null || child.signalCode !== null) return resolve(child.exitCode);
    const timer = setTimeout(() => reject(new Error(`process ${child.pid} did not stop within ${ms} ms`)), ms);
    child.on('exit', (code) => { clearTimeout(timer); resolve(code); });
  });
}

/// A page of `browser` that collects the page's errors and every request to anywhere but `url`'s
/// origin (nothing may come from elsewhere).
export async function openPage(browser, url) {
  const page = await browser.newPage({ viewport: { width: 1500, height: 1100 } });
  page.setDefaultTimeout(30_000);
  const pageErrors = [];
  page.on('pageerror', (e) => pageErrors.push(String(e)));
  page.on('console', (m) => { if (m.type() === 'error') pageErrors.push(m.text()); });
  const origin = new URL(url).origin;
  const foreign = [];
  page.on('request', (r) => { if (!r.url().startsWith(origin)) foreign.push(r.url()); });
  return { page, pageErrors, foreign };
}

/// The drawn buildings ({id, fieryness, fill}) whose colour or fieryness is not the record's.
export const wrongBuildings = (drawn, fieryness) => drawn.filter((b) => {
  const f = fieryness.get(b.id) ?? 0;
  return b.fill !== rgb(FIERYNESS_COLOURS[f]) || b.fieryness !== f;
}).map((b) => `${b.id}: record ${fieryness.get(b.id) ?? 0}, page ${b.fieryness} ${b.fill}`);

/// The drawn brigades ({id, x, y, water}) whose position or water is not the record's.
export const wrongAgents = (drawn, agents) => drawn.filter((a) => {
  const e = agents.get(a.id);
  return !e || e.x !== a.x || e.y !== a.y || e.water_l !== a.water;
}).map((a) => `${a.id}: page ${a.x},${a.y} ${a.water} l, record ${JSON.stringify(agents.get(a.id))}`);
