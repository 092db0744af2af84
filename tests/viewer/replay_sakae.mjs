// Issue 15's acceptance for the viewer: record a sakae run, serve it with `fais_view --port 0`,
// open the page in headless Chromium at cycle 50 (by URL and by the slider), and check what is
// drawn against the record, read independently with the sqlite3 CLI and the agents' reports:
// every building's colour, the plotted score series, brigade positions and mission lines.
// Saves a screenshot to $FAIS_ARTEFACTS/viewer-sakae-50.png.
// (Environment and shared helpers: support.mjs.)
import assert from 'node:assert/strict';
import { execFileSync, spawn, spawnSync } from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';

import { ARTEFACTS, BIN, ROOT, agentsAt, chromium, env, exited, fierynessAt, openPage, sql, waitForOutput, wrongAgents, wrongBuildings } from './support.mjs';

const CYCLE = 50;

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
  const expectedFieryness = fierynessAt(db, CYCLE);
  const burning = [...expectedFieryness.values()].filter((f) => f > 0).length;
  assert.ok(burning > 0, 'the record has no fire by cycle 50: the colour check would prove nothing');
  const expectedScores = sql(db, 'SELECT cycle, building_damage_score AS score FROM cycle ORDER BY cycle');
  assert.ok(expectedScores.length >= CYCLE, `the record has ${expectedScores.length} cycles`);
  const expectedAgents = agentsAt(db, CYCLE);
  // Mission lines: each FAIS brigade's last plan with a target at or before the cycle.
  const expectedLines = [];
  for (const file of fs.readdirSync(runDir).filter((f) => /^agent_\d+\.json$/.test(f))) {
    const report = JSON.parse(fs.readFileSync(path.join(runDir, file), 'utf8'));
    const last = (report.targets ?? []).filter((t) => t.cycle <= CYCLE).at(-1);
    if (last && last.target >= 0) expectedLines.push(`${report.agent} ${last.plan} ${last.target}`);
  }
  expectedLines.sort();
  // Spread is counted in the readout, not marked on the map.
  const expectedIgnitions = sql(db, `SELECT cycle, building, cause FROM ignition WHERE cycle <= ${CYCLE} AND cause != 'spread'`)
    .map((r) => `${r.cycle} ${r.building} ${r.cause}`).sort();

  view = spawn(path.join(BIN, 'fais_view'), ['--root', ROOT, runDir, '--port', '0'], { stdio: ['ignore', 'pipe', 'pipe'] });
  const url = (await waitForOutput(view, 'fais_view', /fais view: (http:\/\/127\.0\.0\.1:\d+\/)/, 30_000))[1];
  console.log(`fais_view serves ${url}`);

  browser = await chromium.launch({ executablePath: env('FAIS_CHROMIUM'), headless: true, args: ['--no-sandbox'] });
  const { page, pageErrors, foreign } = await openPage(browser, url);

  async function checkCycle(how) {
    await page.waitForFunction((c) => window.faisView?.ready && window.faisView.cycle === c, CYCLE);
    const drawn = await page.$$eval('#buildings path', (els) => els.map((el) => ({
      id: Number(el.dataset.id), fieryness: Number(el.dataset.fieryness), fill: getComputedStyle(el).fill,
    })));
    assert.equal(drawn.length, runJson.map.buildings, `${how}: buildings drawn`);
    assert.deepEqual(wrongBuildings(drawn, expectedFieryness), [], `${how}: buildings coloured unlike the record at cycle ${CYCLE}`);

    const agents = await page.$$eval('#agents circle', (els) => els.map((el) => ({
      id: Number(el.dataset.id), x: Number(el.getAttribute('cx')), y: Number(el.getAttribute('cy')), water: Number(el.dataset.water),
    })));
    assert.ok(agents.length > 0, `${how}: no brigades drawn`);
    assert.deepEqual(wrongAgents(agents, expectedAgents), [], `${how}: brigades drawn unlike the record`);

    const lines = (await page.$$eval('#missions line', (els) => els.map((el) => `${el.dataset.agent} ${el.dataset.plan} ${el.dataset.target}`))).sort();
    assert.deepEqual(lines, expectedLines, `${how}: mission lines unlike the brigades' reports`);

    const marked = (await page.$$eval('#ignitions polygon', (els) => els.map((el) => `${el.dataset.cycle} ${el.dataset.building} ${el.dataset.cause}`))).sort();
    assert.ok(marked.length > 0, `${how}: no fire marked where it started (the scenario's at least)`);
    assert.deepEqual(marked, expectedIgnitions, `${how}: fire starts unlike the record's ignition table`);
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
