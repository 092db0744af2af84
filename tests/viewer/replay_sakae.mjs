// Issue 15's acceptance for the viewer: record a sakae run, serve it with `fais_view --port 0`,
// open the page in headless Chromium at cycle 50 (by URL and by the slider), and check what is
// drawn against the record, read independently with the sqlite3 CLI and the agents' reports:
// every building's colour, the plotted score series, brigade positions and mission lines.
// Saves a screenshot to $FAIS_ARTEFACTS/viewer-sakae-50.png.
//
// Environment (set by viewer/CMakeLists.txt): FAIS_ROOT, FAIS_BIN, FAIS_NODE_MODULES,
// FAIS_CHROMIUM, FAIS_SQLITE3, FAIS_ARTEFACTS.
import assert from 'node:assert/strict';
import { execFileSync, spawn, spawnSync } from 'node:child_process';
import fs from 'node:fs';
import { createRequire } from 'node:module';
import os from 'node:os';
import path from 'node:path';

const env = (name) => {
  const v = process.env[name];
  if (!v) throw new Error(`${name} is not set (run this through ctest)`);
  if (v.endsWith('-NOTFOUND')) throw new Error(`${name}: not found when CMake ran (launch/bootstrap.sh installs chromium and sqlite3)`);
  return v;
};
const ROOT = env('FAIS_ROOT');
const BIN = env('FAIS_BIN');
const ARTEFACTS = env('FAIS_ARTEFACTS');
const SQLITE3 = env('FAIS_SQLITE3');
const { chromium } = createRequire(path.join(env('FAIS_NODE_MODULES'), 'noop.js'))('playwright-core');

const CYCLE = 50;
// The test's own copy of the legend (viewer/web/palette.js): a wrong mapping on the page fails here.
const FIERYNESS_COLOURS = ['#d8d2c4', '#ffd54f', '#fb8c00', '#d50000', '#4fc3f7', '#a5d6a7', '#43a047', '#1b5e20', '#263238'];
const rgb = (hex) => `rgb(${parseInt(hex.slice(1, 3), 16)}, ${parseInt(hex.slice(3, 5), 16)}, ${parseInt(hex.slice(5, 7), 16)})`;

const sql = (db, query) => {
  const out = execFileSync(SQLITE3, ['-readonly', '-json', db, query], { encoding: 'utf8' });
  return out.trim() ? JSON.parse(out) : [];
};

// Resolves with the URL fais_view prints, or rejects at the deadline or if it exits first.
function waitForUrl(child, ms) {
  return new Promise((resolve, reject) => {
    let seen = '';
    const timer = setTimeout(() => reject(new Error(`fais_view printed no URL within ${ms} ms:\n${seen}`)), ms);
    child.stdout.on('data', (chunk) => {
      seen += chunk;
      const m = seen.match(/fais view: (http:\/\/127\.0\.0\.1:\d+\/)/);
      if (m) { clearTimeout(timer); resolve(m[1]); }
    });
    child.stderr.on('data', (chunk) => { seen += chunk; });
    child.on('exit', (code) => { clearTimeout(timer); reject(new Error(`fais_view exited ${code}:\n${seen}`)); });
  });
}

function exited(child, ms) {
  return new Promise((resolve, reject) => {
    if (child.exitCode !== null || child.signalCode !== null) return resolve(child.exitCode);
    const timer = setTimeout(() => reject(new Error(`fais_view did not stop within ${ms} ms of SIGTERM`)), ms);
    child.on('exit', (code) => { clearTimeout(timer); resolve(code); });
  });
}

const tmp = fs.mkdtempSync(path.join(os.tmpdir(), 'fais-viewer-'));
let view = null;
let browser = null;
let passed = false;
try {
  // Bad input first: one line naming the place, exit 2, no crash.
  const bad = spawnSync(path.join(BIN, 'fais_view'), ['--root', ROOT, path.join(tmp, 'no-such-run'), '--port', '0'], { encoding: 'utf8' });
  assert.equal(bad.status, 2, `fais_view on a missing folder: exit ${bad.status}, ${bad.stderr}`);
  assert.match(bad.stderr, /no-such-run: no such run folder/);

  console.log(`recording sakae (60 cycles, seed 1) into ${tmp}`);
  const runLog = execFileSync(path.join(BIN, 'fais_run'),
    ['--root', ROOT, '--runs', tmp, '--map', path.join(ROOT, 'maps', 'sakae'), '--agents', '10', '--cycles', '60', '--seed', '1'],
    { encoding: 'utf8', timeout: 120_000, stdio: ['ignore', 'pipe', 'inherit'] });
  const runDir = runLog.match(/record (\S+)\s*$/m)?.[1];
  assert.ok(runDir && fs.existsSync(path.join(runDir, 'run.sqlite')), `no record in fais_run's output:\n${runLog}`);
  const db = path.join(runDir, 'run.sqlite');
  const runJson = JSON.parse(fs.readFileSync(path.join(runDir, 'run.json'), 'utf8'));

  // The record's answer, independently of fais_view.
  const expectedFieryness = new Map();
  for (const r of sql(db, `SELECT building, fieryness FROM building_change WHERE cycle <= ${CYCLE} ORDER BY cycle, rowid`)) {
    expectedFieryness.set(r.building, r.fieryness);
  }
  const burning = [...expectedFieryness.values()].filter((f) => f > 0).length;
  assert.ok(burning > 0, 'the record has no fire by cycle 50: the colour check would prove nothing');
  const expectedScores = sql(db, 'SELECT cycle, building_damage_score AS score FROM cycle ORDER BY cycle');
  assert.ok(expectedScores.length >= CYCLE, `the record has ${expectedScores.length} cycles`);
  const expectedAgents = new Map(sql(db, `SELECT agent, x, y, water_l FROM agent_state WHERE cycle = ${CYCLE}`).map((r) => [r.agent, r]));
  // Mission lines: each FAIS brigade's last plan with a target at or before the cycle.
  const expectedLines = [];
  for (const file of fs.readdirSync(runDir).filter((f) => /^agent_\d+\.json$/.test(f))) {
    const report = JSON.parse(fs.readFileSync(path.join(runDir, file), 'utf8'));
    const last = (report.targets ?? []).filter((t) => t.cycle <= CYCLE).at(-1);
    if (last && last.target >= 0) expectedLines.push(`${report.agent} ${last.plan} ${last.target}`);
  }
  expectedLines.sort();

  view = spawn(path.join(BIN, 'fais_view'), ['--root', ROOT, runDir, '--port', '0'], { stdio: ['ignore', 'pipe', 'pipe'] });
  const url = await waitForUrl(view, 30_000);
  console.log(`fais_view serves ${url}`);

  browser = await chromium.launch({ executablePath: env('FAIS_CHROMIUM'), headless: true, args: ['--no-sandbox'] });
  const page = await browser.newPage({ viewport: { width: 1500, height: 1100 } });
  page.setDefaultTimeout(30_000);
  const pageErrors = [];
  page.on('pageerror', (e) => pageErrors.push(String(e)));
  page.on('console', (m) => { if (m.type() === 'error') pageErrors.push(m.text()); });
  // Nothing may come from anywhere but fais_view.
  const origin = new URL(url).origin;
  const foreign = [];
  page.on('request', (r) => { if (!r.url().startsWith(origin)) foreign.push(r.url()); });

  async function checkCycle(how) {
    await page.waitForFunction((c) => window.faisView?.ready && window.faisView.cycle === c, CYCLE);
    const drawn = await page.$$eval('#buildings path', (els) => els.map((el) => ({
      id: Number(el.dataset.id), fieryness: Number(el.dataset.fieryness), fill: getComputedStyle(el).fill,
    })));
    assert.equal(drawn.length, runJson.map.buildings, `${how}: buildings drawn`);
    let wrong = [];
    for (const b of drawn) {
      const f = expectedFieryness.get(b.id) ?? 0;
      if (b.fill !== rgb(FIERYNESS_COLOURS[f]) || b.fieryness !== f) wrong.push(`${b.id}: record ${f}, page ${b.fieryness} ${b.fill}`);
    }
    assert.deepEqual(wrong, [], `${how}: buildings coloured unlike the record at cycle ${CYCLE}`);

    const agents = await page.$$eval('#agents circle', (els) => els.map((el) => ({
      id: Number(el.dataset.id), x: Number(el.getAttribute('cx')), y: Number(el.getAttribute('cy')), water: Number(el.dataset.water),
    })));
    assert.ok(agents.length > 0, `${how}: no brigades drawn`);
    wrong = agents.filter((a) => {
      const e = expectedAgents.get(a.id);
      return !e || e.x !== a.x || e.y !== a.y || e.water_l !== a.water;
    }).map((a) => `${a.id}: page ${a.x},${a.y} ${a.water} l, record ${JSON.stringify(expectedAgents.get(a.id))}`);
    assert.deepEqual(wrong, [], `${how}: brigades drawn unlike the record`);

    const lines = (await page.$$eval('#missions line', (els) => els.map((el) => `${el.dataset.agent} ${el.dataset.plan} ${el.dataset.target}`))).sort();
    assert.deepEqual(lines, expectedLines, `${how}: mission lines unlike the brigades' reports`);
    return { burning, brigades: agents.length, lines: lines.length, missions: lines.filter((l) => l.includes(' mission ')).length };
  }

  // 1. By URL parameter.
  await page.goto(`${url}?cycle=${CYCLE}`);
  const seen = await checkCycle('?cycle=50');

  // The plotted series is the record's building_damage_score, cycle by cycle.
  const [plotCycles, plotScores] = await page.evaluate(() => window.faisView.plotted());
  assert.deepEqual(plotCycles, expectedScores.map((r) => r.cycle), 'plotted cycles');
  assert.equal(plotScores.length, expectedScores.length);
  plotScores.forEach((s, i) => assert.ok(Math.abs(s - expectedScores[i].score) < 1e-12, `score at cycle ${plotCycles[i]}: page ${s}, record ${expectedScores[i].score}`));
  const attrScores = JSON.parse(await page.getAttribute('#score', 'data-scores'));
  assert.deepEqual(attrScores, expectedScores.map((r) => r.score), 'data-scores');
  assert.equal(await page.inputValue('#cycle'), String(CYCLE));

  const artefact = path.join(ARTEFACTS, 'viewer-sakae-50.png');
  fs.mkdirSync(ARTEFACTS, { recursive: true });
  await page.screenshot({ path: artefact, fullPage: true });

  // 2. By the slider, from the first cycle.
  await page.goto(url);
  await page.waitForFunction(() => window.faisView?.ready && window.faisView.cycle === window.faisView.cycles[0]);
  await page.locator('#cycle').fill(String(CYCLE));
  await checkCycle('slider');
  assert.equal(new URL(page.url()).searchParams.get('cycle'), String(CYCLE), 'the URL follows the slider');

  // Play moves on by itself; Pause stops it.
  await page.click('#play');
  await page.waitForFunction((c) => window.faisView.cycle > c, CYCLE);
  await page.click('#play');
  assert.equal(await page.textContent('#play'), 'Play');
  const pausedAt = await page.evaluate(() => window.faisView.cycle);
  assert.equal(await page.inputValue('#cycle'), String(pausedAt), 'the slider follows play');

  assert.deepEqual(pageErrors, [], 'errors on the page');
  assert.deepEqual(foreign, [], 'requests to anywhere but fais_view');

  await browser.close();
  browser = null;
  view.kill('SIGTERM');
  assert.equal(await exited(view, 10_000), 0, 'fais_view stops cleanly on SIGTERM');
  view = null;
  console.log(`cycle ${CYCLE}: ${runJson.map.buildings} buildings match the record (${seen.burning} changed), ` +
              `${seen.brigades} brigades, ${seen.lines} target lines (${seen.missions} missions), ${plotScores.length} scores`);
  console.log(`screenshot: ${artefact}`);
  passed = true;
} finally {
  if (browser) await browser.close().catch(() => {});
  if (view && view.exitCode === null) view.kill('SIGKILL');
  if (passed) fs.rmSync(tmp, { recursive: true, force: true });
  else console.log(`kept ${tmp} for a look`);
}
