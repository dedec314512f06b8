// A finished session's results: Z_p beside the ground truth, the MI/NMI
// figures, MI of the model along the path, and the downloads.

import * as API from '../api.js';
import {h, fmt} from '../dom.js';
import {LineChart} from '../chart.js';

export function resultsPanel(id, summary) {
  // The results were measured against the map's labels as they were at the end.
  const hasTruth = Boolean(summary.vs_truth?.words);
  const url = f => API.resultUrl(id, f);
  const row = (name, a) => h('tr', {}, h('th', {scope: 'row'}, name),
    h('td', {class: 'num'}, a ? fmt(a.mi_bits, 4) : '–'), h('td', {class: 'num'}, a ? fmt(a.nmi, 4) : '–'));
  const t = summary.vs_truth || {}, b = summary.vs_batch || {};
  const chartBox = h('div', {class: 'chart-box'});
  const panel = h('div', {class: 'results'},
    h('h2', {id: 'results-title'}, `Results after ${summary.steps} steps`),
    h('div', {class: 'pictures'},
      h('figure', {}, h('img', {src: url('labelling.png'), alt: 'The terrain labelling Z_p of the whole map', id: 'labelling'}),
        h('figcaption', {}, 'Z_p: the whole map labelled by the model learned on the path')),
      hasTruth ? h('figure', {}, h('img', {src: url('truth.png'), alt: 'The ground-truth labels', id: 'truth'}),
        h('figcaption', {}, 'Ground truth, matched colours')) : null,
      h('figure', {}, h('img', {src: url('path.png'), alt: 'The path over the map'}), h('figcaption', {}, 'The path'))),
    h('div', {class: 'two-col'},
      h('table', {class: 'results-table', id: 'mi-table'},
        h('caption', {}, 'Agreement of Z_p (mutual information in bits, NMI)'),
        h('thead', {}, h('tr', {}, h('th', {}, ''), h('th', {scope: 'col'}, 'MI (bits)'), h('th', {scope: 'col'}, 'NMI'))),
        h('tbody', {},
          row('vs truth, per word', t.words), row('vs truth, per cell', t.cells),
          row('random labels vs truth', t.random_labels_words),
          row('vs batch Z_b, per word', b.words), row('vs batch Z_b, per cell', b.cells))),
      chartBox),
    h('div', {class: 'downloads'}, h('h3', {}, 'Downloads'),
      h('ul', {},
        [['labelling.png', 'Labelled map (PNG)'], ['path.csv', 'Path (CSV)'], ['summary.json', 'Summary (JSON)'],
         ['model.curio', 'Model (model.curio)'], ['path.png', 'Path picture (PNG)']].map(([f, label]) =>
          h('li', {}, h('a', {href: url(f), download: `session-${id}-${f}`, dataset: {file: f}}, label))))));
  const chart = new LineChart(chartBox, {title: 'MI of Z_p along the path', yLabel: 'bits', height: 220});
  const steps = summary.over_steps || [];
  chart.setSeries([
    {name: 'vs truth', colour: '#e6194b', points: steps.map(s => [s.steps, s.vs_truth?.words?.mi_bits ?? NaN])},
    {name: 'vs batch', colour: '#4363d8', dashed: true, points: steps.map(s => [s.steps, s.vs_batch?.words?.mi_bits ?? NaN])},
  ].filter(s => s.points.some(p => Number.isFinite(p[1]))));
  return panel;
}
