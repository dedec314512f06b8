// End to end, experiments: the web client served by a real curio-server,
// driven in Debian's Chromium. A researcher uploads a labelled map (through the
// API: the maps page has its own test), opens Experiments, is told by the
// server which field is wrong, starts the experiment from the form, watches it
// finish on its live page — MI-vs-length curves with bands, the aggregate
// table, downloads — and finds it again in the list.
import {after, before, test} from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import {Server, assertNoBlankCanvases, freePort, launch, makeMosaic, reportingFailure, screenshot, tempDir, until,
  watchConsole} from './harness.mjs';

let server, browser, page, mapId;
const errors = [];

before(async () => {
  server = new Server({port: await freePort(), data: tempDir('data')});
  await server.start();
  const mosaic = makeMosaic(tempDir('mosaic'), {cols: 16, rows: 16});
  const map = await server.api('/api/maps?name=mosaic.png', {method: 'POST', body: fs.readFileSync(mosaic.image)});
  mapId = map.id;
  await server.api(`/api/maps/${mapId}/labels`, {method: 'PUT', body: fs.readFileSync(mosaic.labels)});
  await until(async () => (await server.api(`/api/maps/${mapId}`)).status === 'ready', 'the map to be ready', 60000, 200);
  browser = await launch();
  page = await browser.context.newPage();
  watchConsole(page, errors);
});

after(async () => {
  await browser?.context.close();
  await server?.stop();
  if (browser) fs.rmSync(browser.profile, {recursive: true, force: true});
});

test('the experiment form shows the server\'s refusal beside the field it names', {timeout: 30000}, () => reportingFailure('e01', page, server, async () => {
  await page.goto(`${server.base}/#/experiments`);
  await page.waitForSelector('#exp-lengths');
  assert.ok(await page.isChecked(`#exp-map_ids input[value="${mapId}"]`));
  for (const p of ['stochastic-coverage', 'word-perplexity']) await page.uncheck(`#exp-planners input[value="${p}"]`);
  await page.fill('#exp-lengths', '3, 6.5');
  await page.click('button:has-text("Start experiment")');
  await page.waitForSelector('.form-error:has-text("lengths[1]")');
  assert.match(await page.textContent('#exp-lengths ~ .field-error'), /integer/);
  assert.match(page.url(), /#\/experiments$/);
}));

test('an experiment starts from the form and its live page fills in until it has finished', {timeout: 240000}, () => reportingFailure('e02', page, server, async () => {
  await page.fill('#exp-lengths', '3, 6');
  await page.fill('#exp-restarts', '2');
  await page.fill('#exp-K', '4');
  await page.fill('#exp-budget', '3000');
  await page.click('button:has-text("Start experiment")');
  await page.waitForURL(/#\/experiments\/\d+$/);
  const id = Number(page.url().match(/(\d+)$/)[1]);
  await until(async () => (await page.textContent('[data-testid="experiment-state"]').catch(() => '')) === 'finished',
    'the experiment to finish', 200000, 250);
  assert.equal(await page.textContent('[data-testid="experiment-progress"]'), '4 / 4 jobs');
  // 2 planners × 2 lengths on one map.
  assert.equal(await page.locator('[data-testid="aggregate-table"] tbody tr').count(), 4);
  assert.match(await page.textContent('[data-testid="aggregate-table"]'), /random-walk.*±.*\(2\)/s);
  // One panel for the map, its two charts drawn.
  assert.equal(await page.locator('.compare-panel h2').first().textContent(), 'mosaic');
  await assertNoBlankCanvases(assert, page, '.compare-panel canvas');
  const csvHref = await page.getAttribute('.downloads a:text-is("runs.csv")', 'href');
  const csv = await (await fetch(`${server.base}${csvHref}`)).text();
  assert.equal(csv.trim().split('\n').length, 1 + 8);
  assert.equal(csv, await (await fetch(`${server.base}/api/experiments/${id}/runs?format=csv`)).text());
  await until(() => page.$eval('.downloads img', img => img.complete && img.naturalWidth > 0), 'the server\'s plot');
  await page.click('summary:has-text("Jobs")');
  await page.waitForSelector('details[open] td:has-text("topic-perplexity")');
  await screenshot(page, 'e02-experiment');
  // A finished job replays as a session, on the session's own page.
  await page.click('details[open] button:has-text("Replay") >> nth=0');
  await page.waitForURL(/#\/sessions\/\d+$/);
  const replayed = Number(page.url().match(/(\d+)$/)[1]);
  const session = await (await fetch(`${server.base}/api/sessions/${replayed}`)).json();
  assert.equal(session.params.steps, 6);
  assert.equal(session.params.period_ms, 200);
  await page.click('a:has-text("Experiments") >> nth=0');
  await page.waitForSelector(`a[href="#/experiments/${id}"]`);
}));

test('no console errors beyond the deliberate 422', () => {
  const unexpected = errors.filter(e => !/422/.test(e.text));
  assert.deepEqual(unexpected, []);
});
