// The results table of sessions on one map (GET /api/maps/{id}/comparison):
// planner, seed, state, steps, and MI/NMI against the truth and the batch labelling.

import {h, fmt} from '../dom.js';

const figure = (a, key) => (a ? fmt(a[key]) : '–');

export function comparisonTable(rows) {
  return h('div', {class: 'table-wrap'}, h('table', {class: 'results-table'},
    h('caption', {class: 'sr-only'}, 'Sessions and their results'),
    h('thead', {}, h('tr', {},
      ['session', 'planner', 'seed', 'state', 'steps', 'MI truth (bits)', 'NMI truth', 'MI batch (bits)', 'NMI batch']
        .map(t => h('th', {scope: 'col'}, t)))),
    h('tbody', {}, rows.map(r => h('tr', {dataset: {session: r.id}},
      h('td', {}, h('a', {href: `#/sessions/${r.id}`}, `#${r.id}`)),
      h('td', {}, r.params.planner),
      h('td', {}, r.params.seed),
      h('td', {}, h('span', {class: `badge state-${r.state}`}, r.state)),
      h('td', {}, `${r.steps_done}/${r.params.steps}`),
      h('td', {class: 'num'}, figure(r.vs_truth?.words, 'mi_bits')),
      h('td', {class: 'num'}, figure(r.vs_truth?.words, 'nmi')),
      h('td', {class: 'num'}, figure(r.vs_batch?.words, 'mi_bits')),
      h('td', {class: 'num'}, figure(r.vs_batch?.words, 'nmi')))))));
}
