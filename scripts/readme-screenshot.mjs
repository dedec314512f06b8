// The README's picture of the live view: a session of topic-perplexity
// exploration on a labelled texture mosaic (gimp-data textures, as the demo's),
// caught half-way, in Debian's Chromium. Regenerate after a change to the
// session page:
//   node scripts/readme-screenshot.mjs [out.png]     (default docs/figures/live-view.jpg)
// Needs a build (build/) and scripts/fetch-data.sh, as the browser tests do.
import path from 'node:path';
import {SOURCE, Server, freePort, launch, makeMosaic, sleep, tempDir, until} from '../tests/web/harness.mjs';

const out = process.argv[2] || path.join(SOURCE, 'docs/figures/live-view.jpg');
const data = tempDir('readme');
const server = new Server({port: await freePort(), data});
await server.start();
const {context} = await launch();
try {
  const map = makeMosaic(data, {cols: 36, rows: 28, seed: 11});
  const fs = await import('node:fs');
  const upload = (p, file, method) => server.api(p, {method, body: fs.readFileSync(file)});
  const {id: mapId} = await upload('/api/maps?name=mosaic.png', map.image, 'POST');
  await upload(`/api/maps/${mapId}/labels`, map.labels, 'PUT');
  await until(async () => (await server.api(`/api/maps/${mapId}`)).status === 'ready', 'the map\'s words', 120000, 250);
  const session = await server.api('/api/sessions', {
    method: 'POST', headers: {'Content-Type': 'application/json'},
    body: JSON.stringify({map_id: mapId, planner: 'topic-perplexity', steps: 120, K: 6, budget: 200000, period_ms: 150, seed: 3,
      start: [18, 14]}),
  });
  const page = await context.newPage();
  await page.setViewportSize({width: 1440, height: 1000});
  await page.goto(`${server.base}/#/sessions/${session.id}`);
  await until(async () => (await server.api(`/api/sessions/${session.id}`)).steps_done >= 60, 'sixty steps', 120000, 200);
  await page.check('#layer-heat');
  await page.selectOption('#heat-kind', {index: 0});
  await sleep(400);
  const picture = out.endsWith('.png') ? {type: 'png'} : {type: 'jpeg', quality: 82};
  await page.screenshot({path: out, fullPage: true, ...picture});
  console.log(`wrote ${out}`);
} finally {
  await context.close();
  await server.stop();
}
