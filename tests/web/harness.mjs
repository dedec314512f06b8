// What the browser tests share: a real curio-server on a free loopback port
// with its own data directory, Debian's Chromium driven by playwright-core
// (never a downloaded browser), console-error capture, blank-canvas checks
// and screenshots saved as artifacts.
import {spawn, execFileSync} from 'node:child_process';
import fs from 'node:fs';
import net from 'node:net';
import os from 'node:os';
import path from 'node:path';
import {fileURLToPath} from 'node:url';

export const SOURCE = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');
export const BUILD = process.env.CURIO_BUILD_DIR || path.join(SOURCE, 'build');
export const ARTIFACTS = process.env.CURIO_ARTIFACTS || path.join(BUILD, 'web-artifacts');
export const CHROMIUM = process.env.CURIO_CHROMIUM || '/usr/bin/chromium';

export async function loadPlaywright() {
  try {
    return await import('playwright-core');
  } catch {
    throw new Error('playwright-core is missing: run `npm ci` at the repository root (scripts/run-tests.sh does)');
  }
}

export function freePort() {
  return new Promise((resolve, reject) => {
    const s = net.createServer();
    s.listen(0, '127.0.0.1', () => {
      const {port} = s.address();
      s.close(() => resolve(port));
    });
    s.on('error', reject);
  });
}

export function tempDir(name) {
  return fs.mkdtempSync(path.join(os.tmpdir(), `curio-web-${name}-`));
}

// A real, labelled map: a mosaic of texture photographs (gimp-data, fetched by
// scripts/fetch-data.sh) laid out by the paper's generative process.
export function makeMosaic(dir, {cols = 32, rows = 32, seed = 5} = {}) {
  const textures = path.join(SOURCE, 'var/data/textures');
  const pick = ['Plant_leaves.pat', 'Water_ice.pat', 'Stone_granite1.pat', 'Animal_leather.pat'].map(f => path.join(textures, f));
  for (const f of pick) if (!fs.existsSync(f)) throw new Error(`${f} is missing: run scripts/fetch-data.sh`);
  execFileSync(path.join(BUILD, 'tools/curio/curio'), ['mosaic', '--cols', String(cols), '--rows', String(rows),
    '--world-topics', '4', '--seed', String(seed), '--textures', ...pick, '--out', dir], {stdio: 'pipe'});
  return {image: path.join(dir, 'mosaic.png'), labels: path.join(dir, 'labels.png')};
}

export class Server {
  constructor({port, data}) {
    this.port = port;
    this.data = data;
    this.base = `http://127.0.0.1:${port}`;
    this.log = path.join(data, 'server.log');
  }

  async start() {
    const exe = path.join(BUILD, 'server/curio-server');
    if (!fs.existsSync(exe)) throw new Error(`${exe} is missing: build first (scripts/build.sh)`);
    const out = fs.openSync(this.log, 'a');
    this.proc = spawn(exe, ['--port', String(this.port), '--data', this.data, '--static', path.join(SOURCE, 'web'),
      '--vocab', path.join(SOURCE, 'data/vocab'), '--workers', '2'], {stdio: ['ignore', out, out]});
    this.exited = new Promise(resolve => this.proc.on('exit', code => resolve(code)));
    for (let i = 0; i < 300; ++i) {
      try {
        const r = await fetch(`${this.base}/api/health`);
        if (r.ok) return;
      } catch { /* not up yet */ }
      await sleep(100);
    }
    throw new Error(`curio-server did not come up on ${this.base}; see ${this.log}`);
  }

  async stop() {
    if (!this.proc || this.proc.exitCode !== null) return;
    this.proc.kill('SIGTERM');
    const code = await Promise.race([this.exited, sleep(20000).then(() => 'timeout')]);
    if (code === 'timeout') {
      this.proc.kill('SIGKILL');
      throw new Error('curio-server did not stop within 20 s of SIGTERM');
    }
  }

  async api(p, init) {
    const r = await fetch(`${this.base}${p}`, init);
    if (!r.ok) throw new Error(`${init?.method || 'GET'} ${p}: ${r.status} ${await r.text()}`);
    return r.status === 204 ? null : r.json();
  }
}

export async function launch() {
  const {chromium} = await loadPlaywright();
  if (!fs.existsSync(CHROMIUM)) throw new Error(`${CHROMIUM} is missing: apt-get install chromium (scripts/install-deps.sh --test does)`);
  // Debian's Chromium, as root in a closed network: no sandbox, no background
  // networking (its connections would be refused), a fresh profile each run.
  const profile = tempDir('profile');
  const context = await chromium.launchPersistentContext(profile, {
    executablePath: CHROMIUM, headless: true, acceptDownloads: true,
    args: ['--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run', '--disable-background-networking',
      '--disable-component-update', '--disable-sync'],
    viewport: {width: 1440, height: 900},
  });
  return {context, profile};
}

// Every console error and uncaught exception of a page, each with the time
// it happened; every console message and failed response goes to `transcript`
// too, for the report of a failing test.
export const transcript = [];
export function watchConsole(page, sink) {
  const note = text => { transcript.push(`${new Date().toISOString()} ${text}`); if (transcript.length > 400) transcript.shift(); };
  page.on('console', m => {
    note(`console.${m.type()} ${m.text()}`);
    if (m.type() === 'error') sink.push({at: Date.now(), text: m.text(), url: page.url()});
  });
  page.on('pageerror', e => { note(`uncaught ${e.message}`); sink.push({at: Date.now(), text: `uncaught: ${e.message}`, url: page.url()}); });
  page.on('response', r => { if (r.status() >= 400) note(`HTTP ${r.status()} ${r.request().method()} ${r.url()}`); });
  page.on('requestfailed', r => note(`request failed ${r.method()} ${r.url()} ${r.failure()?.errorText}`));
}

// Runs a test body; if it fails, leaves a screenshot of the page, the page's
// recent console and failed requests, and the server log's tail beside the artifacts.
export async function reportingFailure(name, page, server, fn) {
  try {
    await fn();
  } catch (e) {
    fs.mkdirSync(ARTIFACTS, {recursive: true});
    await page?.screenshot({path: path.join(ARTIFACTS, `FAILED-${name}.png`), fullPage: true}).catch(() => {});
    let serverLog = '';
    try { serverLog = fs.readFileSync(server.log, 'utf8').split('\n').slice(-40).join('\n'); } catch { /* none */ }
    fs.writeFileSync(path.join(ARTIFACTS, `FAILED-${name}.txt`),
      `${e.stack || e}\n\n--- page (last ${Math.min(80, transcript.length)})\n${transcript.slice(-80).join('\n')}\n\n--- server log\n${serverLog}\n`);
    throw e;
  }
}

// Pixel statistics of each canvas matching `selector`: blank ones have no spread.
export function canvasStats(page, selector = 'canvas') {
  return page.$$eval(selector, canvases => canvases.map(c => {
    const ctx = c.getContext('2d');
    const {data} = ctx.getImageData(0, 0, c.width, c.height);
    let sum = 0, sum2 = 0, n = 0, distinct = new Set();
    const stride = Math.max(4, Math.floor(data.length / 4 / 20000) * 4);
    for (let i = 0; i < data.length; i += stride) {
      const v = data[i] * 0.3 + data[i + 1] * 0.59 + data[i + 2] * 0.11 + data[i + 3];
      sum += v; sum2 += v * v; ++n;
      if (distinct.size < 64) distinct.add(`${data[i]},${data[i + 1]},${data[i + 2]},${data[i + 3]}`);
    }
    const mean = sum / n;
    return {width: c.width, height: c.height, std: Math.sqrt(Math.max(0, sum2 / n - mean * mean)), colours: distinct.size,
      label: c.getAttribute('aria-label') || c.className};
  }));
}

export async function assertNoBlankCanvases(assert, page, selector = 'canvas') {
  const stats = await canvasStats(page, selector);
  assert.ok(stats.length > 0, `no canvas matches ${selector}`);
  for (const s of stats) {
    assert.ok(s.width > 10 && s.height > 10, `canvas ${s.label} is ${s.width}x${s.height}`);
    assert.ok(s.std > 2 && s.colours > 3, `canvas ${s.label} looks blank (std ${s.std.toFixed(2)}, ${s.colours} colours)`);
  }
  return stats;
}

export async function screenshot(page, name) {
  fs.mkdirSync(ARTIFACTS, {recursive: true});
  const file = path.join(ARTIFACTS, `${name}.png`);
  await page.screenshot({path: file, fullPage: true});
  return file;
}

// A digest of a canvas's pixels: two pages drawing the same run at the same size agree.
export function canvasDigest(page, selector) {
  return page.$eval(selector, c => {
    const {data} = c.getContext('2d').getImageData(0, 0, c.width, c.height);
    let h = 2166136261;
    for (let i = 0; i < data.length; i += 4) { h ^= data[i] ^ (data[i + 1] << 8) ^ (data[i + 2] << 16); h = Math.imul(h, 16777619) >>> 0; }
    return `${c.width}x${c.height}:${h}`;
  });
}

export const sleep = ms => new Promise(r => setTimeout(r, ms));

// Polls fn until it returns a truthy value (bounded); returns that value.
export async function until(fn, what, timeoutMs = 30000, everyMs = 100) {
  const end = Date.now() + timeoutMs;
  let last;
  while (Date.now() < end) {
    try {
      last = await fn();
      if (last) return last;
    } catch (e) { last = e; }
    await sleep(everyMs);
  }
  throw new Error(`timed out after ${timeoutMs} ms waiting for ${what} (last: ${last instanceof Error ? last.message : JSON.stringify(last)})`);
}
