// The client's entry point: a hash router over the views, and the server's
// health in the header. Each view is mount(main, params) → cleanup.

import {api} from './api.js';
import {h, fill} from './dom.js';
import {mountMaps} from './views/maps_view.js';
import {mountMap} from './views/map_view.js';
import {mountSessions} from './views/sessions_view.js';
import {mountSession} from './views/session_view.js';
import {mountCompare} from './views/compare_view.js';
import {mountExperiments} from './views/experiments_view.js';
import {mountExperiment} from './views/experiment_view.js';

const routes = [
  [/^#?\/?$/, mountMaps],
  [/^#\/maps\/(\d+)$/, mountMap],
  [/^#\/sessions$/, mountSessions],
  [/^#\/sessions\/(\d+)$/, mountSession],
  [/^#\/compare\/(\d+)(?:\?ids=([\d,]*))?$/, mountCompare],
  [/^#\/experiments$/, mountExperiments],
  [/^#\/experiments\/(\d+)$/, mountExperiment],
];

let cleanup = null;

function route() {
  cleanup?.();
  cleanup = null;
  const main = document.getElementById('main');
  main.replaceChildren();
  // One document for every page: a new page starts at its top, not where the last one was scrolled.
  window.scrollTo(0, 0);
  for (const [pattern, mount] of routes) {
    const m = location.hash.match(pattern);
    if (m) {
      cleanup = mount(main, ...m.slice(1)) || null;
      for (const a of document.querySelectorAll('header nav a'))
        a.toggleAttribute('aria-current', a.getAttribute('href') === (location.hash.replace(/\/\d+.*$/, '') || '#/'));
      return;
    }
  }
  fill(main, h('h1', {}, 'Not found'), h('p', {}, 'No page at ', h('code', {}, location.hash), '. ', h('a', {href: '#/'}, 'Back to the maps')));
}

// The header's server indicator: a quiet "ok" checked every 5 s, a loud
// "unreachable" checked every second, so recovery shows as soon as it happens.
let healthTimer = 0;
async function health() {
  clearTimeout(healthTimer);
  const el = document.getElementById('server-status');
  let up = false;
  try {
    const r = await api('/api/health');
    el.textContent = `server ok · ${r.maps} map${r.maps === 1 ? '' : 's'}`;
    up = true;
  } catch {
    el.textContent = 'server unreachable — retrying';
  }
  el.className = `server-status ${up ? 'ok' : 'down'}`;
  healthTimer = setTimeout(health, up ? 5000 : 1000);
}

window.addEventListener('hashchange', () => { route(); health(); });
route();
health();
