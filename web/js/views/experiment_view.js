// One experiment, live: its state, progress and ETA, cancel/resume/delete
// (the actions the server allows now), one panel per map whose MI-vs-length
// curves (mean ± sd over restarts, per planner) fill in as jobs finish, the
// aggregate table, the downloads, and its jobs (seed and start of each run).

import * as API from '../api.js';
import {h, fill, fmt, alertError} from '../dom.js';
import {BandChart, PLANNER_COLOURS} from '../band_chart.js';
import {ExperimentStream} from '../experiment_stream.js';

const CHARTS = [
  ['mi_truth_words', 'MI with ground truth (bits)'],
  ['mi_batch_words', 'MI with batch labels (bits)'],
];
const TABLE_METRICS = [
  ['mi_truth_words', 'MI vs truth'], ['nmi_truth_words', 'NMI vs truth'],
  ['mi_batch_words', 'MI vs batch'], ['nmi_batch_words', 'NMI vs batch'],
];

function seconds(s) {
  if (s === null || s === undefined) return '–';
  if (s < 90) return `${Math.round(s)} s`;
  if (s < 5400) return `${Math.round(s / 60)} min`;
  return `${(s / 3600).toFixed(1)} h`;
}

function summary(m) {
  if (!m || m.mean === null) return '–';
  return `${fmt(m.mean)} ± ${fmt(m.sd ?? 0)} (${m.n})`;
}

export function mountExperiment(main, idText) {
  const id = Number(idText);
  const head = h('div', {});
  const panels = h('div', {class: 'experiment-panels'});
  const tableBox = h('section', {class: 'panel', 'aria-labelledby': 'exp-aggregate'});
  const downloads = h('section', {class: 'panel downloads', 'aria-labelledby': 'exp-downloads'});
  const jobsBox = h('div', {});
  const jobs = h('details', {class: 'panel', ontoggle: () => jobs.open && loadJobs()}, h('summary', {}, 'Jobs'), jobsBox);
  fill(main, head, panels,
    h('h2', {id: 'exp-aggregate'}, 'Aggregate over restarts'), tableBox,
    h('h2', {id: 'exp-downloads'}, 'Downloads'), downloads, jobs);
  const charts = new Map();  // map name → [BandChart per CHARTS entry]
  let last = null;

  function chartsFor(map) {
    if (!charts.has(map)) {
      const panel = h('section', {class: 'panel compare-panel'}, h('h2', {}, map));
      panels.append(panel);
      charts.set(map, CHARTS.map(([, label]) => new BandChart(panel, {title: label, yLabel: 'bits'})));
    }
    return charts.get(map);
  }

  async function act(action) {
    try {
      if (action === 'delete') {
        if (!confirm(`Delete experiment #${id} and its results?`)) return;
        await API.deleteExperiment(id);
        location.hash = '#/experiments';
        return;
      }
      render({experiment: await API.experimentAction(id, action), aggregate: last?.aggregate ?? []});
    } catch (e) {
      alertError(e.title, e.detail);
    }
  }

  function render({experiment: e, aggregate}) {
    last = {experiment: e, aggregate};
    const p = e.progress;
    fill(head,
      h('p', {class: 'crumbs'}, h('a', {href: '#/experiments'}, 'Experiments'), ' / ', `#${e.id}`),
      h('h1', {}, `Experiment #${e.id}`),
      h('div', {class: 'controls'},
        h('span', {class: `badge state-${e.state}`, 'data-testid': 'experiment-state'}, e.state),
        h('progress', {max: p.jobs_total || 1, value: p.jobs_done, 'aria-label': 'jobs done'}),
        h('span', {'data-testid': 'experiment-progress'}, `${p.jobs_done} / ${p.jobs_total} jobs`),
        e.state === 'running' ? h('span', {class: 'muted'}, `about ${seconds(e.eta_s)} left`) : null,
        e.actions.map(a => h('button', {type: 'button', onclick: () => act(a)}, a[0].toUpperCase() + a.slice(1))),
        h('button', {type: 'button', class: 'danger', onclick: () => act('delete')}, 'Delete')),
      e.error ? h('p', {class: 'form-error'}, e.error) : null,
      h('p', {class: 'muted'}, `${e.maps.map(m => m.name).join(', ')} · ${e.planners.join(', ')} · lengths ${e.lengths.join(', ')} · ${e.restarts} restarts · seed ${e.seed} · K ${e.parameters.K} · budget ${e.parameters.budget}`));

    const colour = new Map(e.planners.map((name, i) => [name, PLANNER_COLOURS[i % PLANNER_COLOURS.length]]));
    for (const m of e.maps) {
      const rows = aggregate.filter(r => r.map === m.name);
      chartsFor(m.name).forEach((chart, c) => chart.setSeries(e.planners.map(planner => ({
        name: planner, colour: colour.get(planner),
        points: rows.filter(r => r.planner === planner && r.metrics[CHARTS[c][0]].mean !== null)
          .map(r => ({x: r.length, ...r.metrics[CHARTS[c][0]]})),
      }))));
    }

    fill(tableBox, aggregate.length ? h('div', {class: 'table-wrap'}, h('table', {class: 'results-table', 'data-testid': 'aggregate-table'},
      h('caption', {}, 'mean ± sd (n) over restarts, per word'),
      h('thead', {}, h('tr', {}, ['map', 'planner', 'length', ...TABLE_METRICS.map(([, t]) => t)].map(t => h('th', {scope: 'col'}, t)))),
      h('tbody', {}, aggregate.map(r => h('tr', {},
        h('td', {}, r.map), h('td', {}, r.planner), h('td', {class: 'num'}, r.length),
        TABLE_METRICS.map(([k]) => h('td', {class: 'num'}, summary(r.metrics[k])))))))) : h('p', {class: 'muted'}, 'No job has finished yet.'));

    const base = `/api/experiments/${e.id}`;
    const files = Object.entries(e.links.results);
    fill(downloads, h('ul', {},
      h('li', {}, h('a', {href: `${base}/runs?format=csv`, download: `experiment-${e.id}-runs.csv`}, 'runs so far (CSV)')),
      h('li', {}, h('a', {href: `${base}/aggregate?format=csv`, download: `experiment-${e.id}-aggregate.csv`}, 'aggregate so far (CSV)')),
      files.map(([name, href]) => h('li', {}, h('a', {href, download: `experiment-${e.id}-${name}`}, name)))),
    files.length ? h('div', {class: 'pictures'}, h('img', {src: e.links.results['mi_vs_truth.png'], alt: 'MI with ground truth against path length, as the server drew it', loading: 'lazy'})) : null);
    if (jobs.open) loadJobs();
  }

  // At the paper's pace, to be watched: the path does not depend on it (budget mode).
  async function replay(job) {
    try {
      const s = await API.createSession({...job.replay, period_ms: 200});
      location.hash = `#/sessions/${s.id}`;
    } catch (e) {
      alertError('Replay failed', e.message);
    }
  }

  async function loadJobs() {
    try {
      const {jobs: list} = await API.experimentJobs(id);
      fill(jobsBox, h('p', {class: 'muted'}, 'Each job is one run to the longest length. Restart r starts every planner at the same cell with the same seed. ',
        'Replay runs a finished job again as a session you can watch: the same path and the same agreement with the truth at its last step.'),
      h('div', {class: 'table-wrap'}, h('table', {class: 'results-table'},
        h('thead', {}, h('tr', {}, ['job', 'map', 'planner', 'restart', 'start', 'seed', 'done', ''].map(t => h('th', {scope: 'col'}, t)))),
        h('tbody', {}, list.map(j => h('tr', {},
          h('td', {class: 'num'}, j.index), h('td', {}, j.map), h('td', {}, j.planner), h('td', {class: 'num'}, j.restart),
          h('td', {}, j.start ? `(${j.start[0]}, ${j.start[1]})` : '–'), h('td', {}, j.done ? j.seed_text : '–'),
          h('td', {}, j.done ? 'yes' : 'no'),
          h('td', {}, j.replay ? h('button', {class: 'link', onclick: () => replay(j)}, 'Replay') : null)))))));
    } catch (e) {
      fill(jobsBox, h('p', {class: 'muted'}, e.message));
    }
  }

  const stream = new ExperimentStream(id, {
    frame: render,
    goodbye: reason => fill(head, h('h1', {}, `Experiment #${id}`), h('p', {}, reason, ' ', h('a', {href: '#/experiments'}, 'Back to the experiments'))),
  });
  API.experiment(id).catch(e => {
    if (e.status === 404) {
      stream.close();
      fill(head, h('h1', {}, 'Experiment not found'), h('p', {}, e.detail, ' ', h('a', {href: '#/experiments'}, 'Back to the experiments')));
    }
  });
  return () => {
    stream.close();
    for (const list of charts.values()) list.forEach(c => c.destroy());
  };
}
