// How long the web client takes to draw a run and to take in a step, in
// Debian's Chromium: the map view of a Blue-Marble-sized grid (2700×1350 px at
// 16 px cells: 169×85 = 14,365 cells) with a 320-step path, every visited cell
// labelled and 1,000 cells in the heat map, against a baseline drawn in the
// same run (the map picture alone, every layer off). Medians and p95 of 200
// draws; machines are noisy, so read the ratio.
//
//   node bench/web_client_bench.mjs        (after scripts/build.sh and npm ci)
import {Server, freePort, launch, tempDir} from '../tests/web/harness.mjs';

const server = new Server({port: await freePort(), data: tempDir('bench')});
await server.start();
const browser = await launch();
try {
  const page = await browser.context.newPage();
  await page.setViewportSize({width: 1600, height: 1000});
  await page.goto(`${server.base}/#/sessions`);
  const results = await page.evaluate(async () => {
    const {MapView} = await import('/js/map_view.js');
    const {RunState, parseLabelGrid} = await import('/js/run_state.js');
    const W = 2700, H = 1350, px = 16, cols = Math.ceil(W / px), rows = Math.ceil(H / px), K = 16;
    // A picture to draw under the run.
    const picture = document.createElement('canvas');
    picture.width = 2048; picture.height = 1024;
    const pc = picture.getContext('2d');
    for (let i = 0; i < 400; ++i) {
      pc.fillStyle = `hsl(${(i * 37) % 360},50%,50%)`;
      pc.fillRect((i * 97) % 2048, (i * 61) % 1024, 120, 90);
    }
    const box = document.createElement('div');
    box.style.width = '1200px';
    document.body.append(box);
    const view = new MapView(box, {mapWidth: W, mapHeight: H, imageUrl: picture.toDataURL('image/jpeg')});
    await new Promise(r => { view.image.onload = r; });
    const run = new RunState();
    const path = [[80, 40]];
    let seed = 7;
    const rand = n => { seed = (seed * 1103515245 + 12345) % 2147483648; return seed % n; };
    for (let i = 1; i < 320; ++i) {
      const [c, r] = path[i - 1], d = [[1, 0], [-1, 0], [0, 1], [0, -1]][rand(4)];
      path.push([Math.max(0, Math.min(cols - 1, c + d[0])), Math.max(0, Math.min(rows - 1, r + d[1]))]);
    }
    run.applyHello({id: 1, state: 'running', params: {steps: 320}, grid: {cols, rows, cell_px: px}, path,
      history: [], seen: Array.from({length: 1000}, (_, i) => [i % cols, Math.floor(i / cols) % rows, 0, 1 + i % 50, 1 + i % 50, 1 + i % 30]),
      topic_colours: Array.from({length: K}, (_, k) => `hsl(${k * 22},70%,50%)`), last_step: {}});
    const frame = new ArrayBuffer(16 + 2 * cols * rows);
    const dv = new DataView(frame);
    [67, 76, 71, 49].forEach((c, i) => dv.setUint8(i, c));
    dv.setUint32(8, 320, true); dv.setUint16(12, cols, true); dv.setUint16(14, rows, true);
    for (let i = 0; i < cols * rows; ++i) dv.setUint16(16 + 2 * i, 0xFFFF, true);
    for (const [c, r] of path) dv.setUint16(16 + 2 * (r * cols + c), rand(K), true);
    run.applyGrid(parseLabelGrid(frame));
    run.lastStep = {step: 319, cell: path[319], next: path[319],
      candidates: [[1, 0], [-1, 0], [0, 1], [0, -1]].map(([dc, dr], i) => ({cell: [path[319][0] + dc, path[319][1] + dr], weight: i + 1, perplexity: 2}))};
    view.setRun(run);
    const time = (n, fn) => {
      const t = [];
      for (let i = 0; i < n; ++i) { const t0 = performance.now(); fn(); t.push(performance.now() - t0); }
      t.sort((a, b) => a - b);
      return {median: t[Math.floor(n / 2)], p95: t[Math.floor(n * 0.95)]};
    };
    // Each draw is followed by a readback so the GPU-less raster work is counted, not just queued.
    const draw = () => { view.draw(); view.canvas.getContext('2d').getImageData(0, 0, 1, 1); };
    for (const k of Object.keys(view.layers)) view.layers[k].on = true;
    const all = time(200, draw);
    for (const k of Object.keys(view.layers)) view.layers[k].on = false;
    const baseline = time(200, draw);
    const parse = time(200, () => parseLabelGrid(frame));
    return {cells: cols * rows, canvas: `${view.canvas.width}x${view.canvas.height}`, all, baseline, parse};
  });
  const ms = x => `${x.toFixed(2)} ms`;
  console.log(`map view ${results.canvas} px, ${results.cells} cells, 320-step path`);
  console.log(`| draw | median | p95 |\n|---|---|---|`);
  console.log(`| baseline: picture only | ${ms(results.baseline.median)} | ${ms(results.baseline.p95)} |`);
  console.log(`| every layer on | ${ms(results.all.median)} | ${ms(results.all.p95)} |`);
  console.log(`| ratio | ${(results.all.median / results.baseline.median).toFixed(2)}× | |`);
  console.log(`| parse one label-grid frame (${results.cells} cells) | ${ms(results.parse.median)} | ${ms(results.parse.p95)} |`);
} finally {
  await browser.context.close();
  await server.stop();
}
