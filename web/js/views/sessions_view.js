// Every session on the server, newest first, with links to watch each.

import * as API from '../api.js';
import {h, fill} from '../dom.js';

export function mountSessions(main) {
  let alive = true, timer = 0;
  const box = h('div', {});
  fill(main, h('h1', {}, 'Sessions'), box);
  async function refresh() {
    clearTimeout(timer);
    try {
      const [{sessions}, {maps}] = await Promise.all([API.sessions(), API.maps()]);
      if (!alive) return;
      const names = new Map(maps.map(m => [m.id, m.name]));
      fill(box, sessions.length ? h('div', {class: 'table-wrap'}, h('table', {class: 'results-table'},
        h('thead', {}, h('tr', {}, ['session', 'map', 'planner', 'state', 'steps'].map(t => h('th', {scope: 'col'}, t)))),
        h('tbody', {}, [...sessions].reverse().map(s => h('tr', {},
          h('td', {}, h('a', {href: `#/sessions/${s.id}`}, `#${s.id}`)),
          h('td', {}, h('a', {href: `#/maps/${s.map_id}`}, names.get(s.map_id) ?? `map ${s.map_id}`)),
          h('td', {}, s.params.planner),
          h('td', {}, h('span', {class: `badge state-${s.state}`}, s.state)),
          h('td', {}, `${s.steps_done}/${s.params.steps}`))))))
        : h('p', {class: 'muted'}, 'No sessions yet: open a map and start one.'));
      if (sessions.some(s => s.state === 'running')) timer = setTimeout(refresh, 2000);
    } catch (e) {
      fill(box, h('p', {class: 'muted'}, e.message));
    }
  }
  refresh();
  return () => { alive = false; clearTimeout(timer); };
}
