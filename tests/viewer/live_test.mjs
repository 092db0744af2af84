// Issue 15's live mode: `fais_view --live` follows a running system over DDS. Starts
// `fais_view --live --domain D --port 0` and a realtime run of maps/test on the same private
// domain (26 cycles of 1 s, one scripted brigade), opens the page in headless Chromium, and checks
// what it draws against the run's record (run.sqlite, read with the sqlite3 CLI while the kernel
// writes it: each cycle is committed before the kernel sends that cycle's delta):
//   1. once the page shows MIN_CYCLES cycles: it follows the newest, every building's colour at
//      that cycle, the brigade's position and water, and the plotted score series are the record's;
//   2. the user moves the slider back: new cycles extend the slider and the curve, the page
//      stays at the chosen cycle, whose colours are the record's; back at the end, it follows again;
//   3. the run ends: the page says so and holds every cycle, with the record's scores.
// Also: no gis on a domain -> one line and exit 2; nothing requested from elsewhere; fais_view
// stops cleanly on SIGTERM. Screenshot: $FAIS_ARTEFACTS/viewer-live.png.
//
// fais_view starts first so that its kernel/* readers exist before the kernel's first cycle: the
// per-cycle topics are volatile, and a viewer that joins later shows the run from the cycle it
// joined at (the page says so), which could not be compared building by building.
// (Environment and shared helpers: support.mjs.)
import assert from 'node:assert/strict';
import { spawn } from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';

import { ARTEFACTS, BIN, ROOT, agentsAt, chromium, env, exited, fierynessAt, openPage, sql, waitForOutput, wrongAgents, wrongBuildings } from './support.mjs';

const CYCLES = 26;  // 8 to follow, 2 more moved back, 1 more followed again, and room for the checks
const MIN_CYCLES = 8;

// A private DDS domain, as tests/support/e2e.hpp leases them (the same lock files, so C++ e2e
// tests and this one never share a domain): 230 and 231 first, which fais run's default
// (1 + pid % 200) and fais bench kernel (200-229) never use, then from the pid on. The lock is
// held by `flock ... cat` until its stdin closes (release(), or this process dying).
async function leaseDomain(taken = []) {
  const order = [230, 231];
  for (let i = 0; i < 232; ++i) order.push(1 + ((process.pid - 1 + i) % 232));
  for (const domain of order) {
    if (taken.includes(domain)) continue;
    const file = path.join(os.tmpdir(), `fais_e2e_domain_${domain}.lock`);
    const holder = spawn('flock', ['-n', '-E', '75', file, '-c', 'echo held; exec cat'], { stdio: ['pipe', 'pipe', 'inherit'] });
    const held = await new Promise((resolve) => {
      holder.stdout.once('data', () => resolve(true));
      holder.on('exit', () => resolve(false));
      holder.on('error', (e) => { console.log(`flock: ${e.message}`); resolve(false); });
    });
    if (held) return { domain, release: () => holder.stdin.end() };
  }
  throw new Error('no DDS domain free for this test');
}

const alive = (child) => child && child.exitCode === null && child.signalCode === null;

// Everything the page shows at its current cycle, read in one go (the page cannot change between).
const shown = () => ({
  cycle: window.faisView.cycle,
  last: window.faisView.last,
  following: window.faisView.following(),
  cycles: Array.from(window.faisView.cycles),
  plotted: window.faisView.plotted(),
  sliderMax: Number(document.getElementById('cycle').max),
  sliderValue: Number(document.getElementById('cycle').value),
  buildings: Array.from(document.querySelectorAll('#buildings path'), (el) => ({
    id: Number(el.dataset.id), fieryness: Number(el.dataset.fieryness), fill: getComputedStyle(el).fill,
  })),
  agents: Array.from(document.querySelectorAll('#agents circle'), (el) => ({
    id: Number(el.dataset.id), x: Number(el.getAttribute('cx')), y: Number(el.getAttribute('cy')),
    water: Number(el.dataset.water), visible: el.getAttribute('visibility') !== 'hidden',
    uncontrolled: el.classList.contains('uncontrolled'),
  })),
  live: document.getElementById('live').textContent,
});

const tmp = fs.mkdtempSync(path.join(os.tmpdir(), 'fais-viewer-live-'));
const leases = [];
let view = null;
let run = null;
let browser = null;
let passed = false;
// fais_run runs in a process group of its own, so that a failure here kills it with its children.
const killRun = (signal) => { if (alive(run)) { try { process.kill(-run.pid, signal); } catch { /* gone */ } } };
process.on('exit', () => { killRun('SIGKILL'); if (alive(view)) view.kill('SIGKILL'); });
try {
  const lease = await leaseDomain();
  leases.push(lease);
  const empty = await leaseDomain([lease.domain]);
  leases.push(empty);
  const D = lease.domain;

  // Bad input: no system on the domain -> one line naming the fault, exit 2.
  const bad = spawn(path.join(BIN, 'fais_view'), ['--live', '--domain', String(empty.domain), '--start-timeout', '2', '--port', '0'],
    { stdio: ['ignore', 'pipe', 'pipe'] });
  let badErr = '';
  bad.stderr.on('data', (c) => { badErr += c; });
  assert.equal(await exited(bad, 30_000), 2, `fais_view --live on an empty domain: ${badErr}`);
  assert.equal(badErr, `fais view --live: no gis on domain ${empty.domain} within 2 s (is a run going? fais run prints its domain)\n`);
  empty.release();

  view = spawn(path.join(BIN, 'fais_view'), ['--live', '--domain', String(D), '--port', '0', '--start-timeout', '90'],
    { stdio: ['ignore', 'pipe', 'pipe'] });
  const urlSeen = waitForOutput(view, 'fais_view', /fais view: (http:\/\/127\.0\.0\.1:\d+\/)/, 120_000);
  console.log(`realtime run of maps/test, ${CYCLES} cycles, on domain ${D}, into ${tmp}`);
  run = spawn(path.join(BIN, 'fais_run'),
    ['--root', ROOT, '--runs', tmp, '--map', path.join(ROOT, 'maps', 'test'), '--cycles', String(CYCLES), '--domain', String(D),
      '--mode', 'realtime', '--agents', '1', '--team', 'scripted', '--seed', '1'],
    { stdio: ['ignore', 'pipe', 'inherit'], detached: true });
  let runLog = '';
  run.stdout.on('data', (c) => { runLog += c; });
  const runEnded = new Promise((resolve) => run.on('exit', (code, signal) => resolve(code ?? signal)));
  const runDir = (await waitForOutput(run, 'fais_run', /run folder (\S+) \(DDS domain (\d+)\)/, 60_000))[1];
  const db = path.join(runDir, 'run.sqlite');
  const url = (await urlSeen)[1];
  console.log(`fais_view serves ${url}; the record is ${db}`);

  browser = await chromium.launch({ executablePath: env('FAIS_CHROMIUM'), headless: true, args: ['--no-sandbox'] });
  const { page, pageErrors, foreign } = await openPage(browser, url);

  // What the record says, for the cycles the page shows.
  const recordAt = (cycle) => ({ fieryness: fierynessAt(db, cycle), agents: agentsAt(db, cycle) });
  const checkShown = (s, how) => {
    const record = recordAt(s.cycle);
    assert.ok(s.buildings.length > 0, `${how}: no buildings drawn`);
    assert.deepEqual(wrongBuildings(s.buildings, record.fieryness), [], `${how}: buildings coloured unlike the record at cycle ${s.cycle}`);
    const brigades = s.agents.filter((a) => a.visible);
    assert.ok(brigades.length > 0, `${how}: no brigades drawn`);
    assert.deepEqual(wrongAgents(brigades, record.agents), [], `${how}: brigades drawn unlike the record at cycle ${s.cycle}`);
    return [...record.fieryness.values()].filter((f) => f > 0).length;
  };
  const checkScores = (s, how) => {
    const rows = new Map(sql(db, `SELECT cycle, building_damage_score AS score FROM cycle WHERE cycle <= ${s.last}`).map((r) => [r.cycle, r.score]));
    const [plotCycles, plotScores] = s.plotted;
    assert.deepEqual(plotCycles, s.cycles, `${how}: plotted cycles are the cycles shown`);
    assert.deepEqual(s.cycles, [...rows.keys()].sort((a, b) => a - b), `${how}: the cycles shown are the record's`);
    plotScores.forEach((v, i) => assert.ok(Math.abs(v - rows.get(plotCycles[i])) < 1e-12,
      `${how}: score at cycle ${plotCycles[i]}: page ${v}, record ${rows.get(plotCycles[i])}`));
  };

  await page.goto(url);
  // 1. The page follows the run: at least MIN_CYCLES cycles, at the newest.
  await page.waitForFunction((n) => window.faisView?.ready && window.faisView.live && window.faisView.cycles.length >= n,
    MIN_CYCLES, { timeout: 120_000 });
  const s1 = await page.evaluate(shown);
  assert.equal(s1.cycles[0], 1, 'the viewer joined before the first cycle, so it shows the run from cycle 1');
  assert.deepEqual(s1.cycles, Array.from({ length: s1.cycles.length }, (_, i) => i + 1), 'no cycle missing');
  assert.ok(s1.following, `the page follows the newest cycle: ${s1.live}`);
  assert.equal(s1.cycle, s1.last, 'at the newest cycle');
  assert.equal(s1.sliderMax, s1.last, 'the slider ends at the newest cycle');
  assert.match(s1.live, /\(following\)/);
  const burning = checkShown(s1, `following, cycle ${s1.cycle}`);
  assert.ok(burning > 0, `the record has no fire by cycle ${s1.cycle}: the colour check would prove nothing`);
  checkScores(s1, 'following');
  assert.ok(s1.agents.some((a) => !a.uncontrolled), 'the scripted brigade is drawn as played by an agent process');
  console.log(`following at cycle ${s1.cycle}: ${s1.buildings.length} buildings match the record (${burning} on fire or after), ` +
              `${s1.agents.length} brigade(s), ${s1.cycles.length} scores`);

  // 2. Back by the slider: new cycles come, the page stays.
  const back = s1.cycle - 3;
  await page.locator('#cycle').fill(String(back));
  await page.waitForFunction((c) => window.faisView.cycle === c && !window.faisView.following(), back);
  await page.waitForFunction((l) => window.faisView.last >= l + 2, s1.last, { timeout: 60_000 });
  const s2 = await page.evaluate(shown);
  assert.equal(s2.cycle, back, 'the page stays at the cycle the user chose while new cycles come');
  assert.equal(s2.sliderValue, back);
  assert.equal(s2.sliderMax, s2.last, 'the slider extends with each new cycle');
  assert.equal(s2.plotted[0].at(-1), s2.last, 'the score curve grows with each new cycle');
  assert.match(s2.live, /moved back/);
  checkShown(s2, `moved back to cycle ${back}`);
  checkScores(s2, 'moved back');

  // Back at the end: it follows again.
  await page.locator('#cycle').fill(String(s2.last));
  await page.waitForFunction((l) => window.faisView.following() && window.faisView.last > l && window.faisView.cycle === window.faisView.last,
    s2.last, { timeout: 60_000 });

  // 3. The run ends; the page says so and has every cycle.
  let timer;
  const runExit = await Promise.race([runEnded, new Promise((r) => { timer = setTimeout(() => r('still running'), 120_000); })]);
  clearTimeout(timer);
  assert.equal(runExit, 0, `fais_run's exit:\n${runLog}`);
  await page.waitForFunction(() => window.faisView.liveState()?.state === 'ended', null, { timeout: 30_000 });
  const s3 = await page.evaluate(shown);
  assert.equal(s3.cycles.length, CYCLES, 'every cycle of the run');
  assert.equal(s3.cycle, CYCLES, 'following to the last cycle');
  assert.match(s3.live, /the run ended/);
  checkShown(s3, 'after the run');
  checkScores(s3, 'after the run');

  const artefact = path.join(ARTEFACTS, 'viewer-live.png');
  fs.mkdirSync(ARTEFACTS, { recursive: true });
  await page.screenshot({ path: artefact, fullPage: true });

  assert.deepEqual(pageErrors, [], 'errors on the page');
  assert.deepEqual(foreign, [], 'requests to anywhere but fais_view');
  await browser.close();
  browser = null;
  view.kill('SIGTERM');
  assert.equal(await exited(view, 10_000), 0, 'fais_view stops cleanly on SIGTERM');
  view = null;
  console.log(`after the run: ${s3.cycles.length} cycles shown, scores and cycle ${s3.cycle}'s colours match the record`);
  console.log(`screenshot: ${artefact}`);
  passed = true;
} finally {
  if (browser) await browser.close().catch(() => {});
  if (alive(view)) view.kill('SIGKILL');
  if (alive(run)) {
    killRun('SIGTERM');
    await exited(run, 10_000).catch(() => killRun('SIGKILL'));
  }
  for (const l of leases) l.release();
  if (passed) fs.rmSync(tmp, { recursive: true, force: true });
  else console.log(`kept ${tmp} for a look`);
}
