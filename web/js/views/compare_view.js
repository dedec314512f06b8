// Several sessions on one map side by side, live — each panel its own stream
// and map — with shared controls, MI of each along the way, and the results
// table that fills in as they finish.

import * as API from '../api.js';
import {h, fill, fmt, alertError} from '../dom.js';
import {RunState} from '../run_state.js';
import {SessionStream} from '../stream.js';
import {MapView} from '../map_view.js';
import {LineChart} from '../chart.js';
import {comparisonTable} from './comparison_table.js';

const SERIES_COLOURS = ['#e6194b', '#3cb44b', '#4363d8', '#f58231', '#911eb4', '#42d4f4', '#f032e6', '#9a6324'];

export function mountCompare(main, mapIdText, idsText = '') {
  const mapId = Number(mapIdText);
  const ids = idsText.split(',').filter(Boolean).map(Number).slice(0, 8);
  let alive = true, timer = 0;
  const panels = [];
  const grid = h('div', {class: 'compare-grid'});
  const tableBox = h('div', {});
  const chartsBox = h('div', {class: 'charts'});
  // Each session gets the first of the actions that the server says it allows now
  // (Play: start a created session, resume a paused one).
  const all = (...actions) => async () => {
    for (const p of panels) {
      const action = actions.find(a => p.run.allows(a));
      if (!action) continue;
      try {
        const s = await API.control(p.id, action);
        p.run.applyState(s.state, s.error, s.actions);
      } catch (e) {
        alertError(e.title, e.detail);
      }
    }
  };
  fill(main,
    h('p', {class: 'crumbs'}, h('a', {href: '#/'}, 'Maps'), ' / ', h('a', {href: `#/maps/${mapId}`, id: 'map-link'}, `map ${mapId}`), ' / compare'),
    h('h1', {}, 'Compare sessions'),
    h('div', {class: 'controls', role: 'toolbar', 'aria-label': 'Controls for every session'},
      h('button', {type: 'button', onclick: all('start', 'resume')}, 'Play all'),
      h('button', {type: 'button', onclick: all('pause')}, 'Pause all'),
      h('button', {type: 'button', onclick: all('step')}, 'Step all')),
    ids.length ? grid : h('p', {}, 'No sessions chosen: start some from the map\'s page.'),
    chartsBox,
    h('h2', {}, 'Results'), tableBox);
  const miChart = new LineChart(chartsBox, {title: 'MI of the online labels with the truth (visited cells)', yLabel: 'bits'});
  const pxChart = new LineChart(chartsBox, {title: 'Word perplexity of the path', yLabel: 'perplexity'});

  function refreshCharts() {
    const series = key => panels.map((p, i) => ({
      name: `#${p.id} ${p.run.session?.params?.planner ?? ''}`, colour: SERIES_COLOURS[i % SERIES_COLOURS.length],
      points: p.run.history.map(s => [s.step + 1, key(s)]),
    }));
    miChart.setSeries(series(s => (s.online_vs_truth ? s.online_vs_truth.mi_bits : NaN)));
    pxChart.setSeries(series(s => s.path_word_perplexity));
  }

  API.map(mapId).then(map => {
    if (!alive) return;
    document.getElementById('map-link').textContent = map.name;
    for (const id of ids) {
      const run = new RunState();
      const box = h('div', {class: 'map-box'});
      const heading = h('h2', {}, h('a', {href: `#/sessions/${id}`}, `#${id}`));
      const status = h('p', {class: 'muted', role: 'status'}, 'connecting…');
      const panel = {id, run, view: null};
      grid.append(h('section', {class: 'panel compare-panel', dataset: {session: id}}, heading, box, status));
      panel.view = new MapView(box, {mapWidth: map.width, mapHeight: map.height, imageUrl: `/api/maps/${mapId}/preview`,
        label: `Session ${id}`, compact: true});
      panel.view.setRun(run);
      const show = () => {
        const online = run.history[run.history.length - 1]?.online_vs_truth;
        status.textContent = `${run.state} · ${run.stepsDone}/${run.totalSteps} steps${online ? ` · online MI ${fmt(online.mi_bits)} bits` : ''}`;
      };
      panel.stream = new SessionStream(id, {
        hello: s => {
          run.applyHello(s);
          heading.replaceChildren(h('a', {href: `#/sessions/${id}`}, `#${id}`), ` ${s.params.planner} · seed ${s.params.seed}`);
          panel.view.invalidate(); show(); refreshCharts();
        },
        step: st => {
          const r = run.applyStep(st);
          if (r === 'applied') { panel.view.invalidate(); show(); refreshCharts(); }
          return r;
        },
        grid: g => { if (run.applyGrid(g)) panel.view.invalidate(); },
        state: (st, data) => { run.applyState(st, data?.error, data?.actions); show(); refreshTable(); },
        results: () => refreshTable(),
        goodbye: reason => { status.textContent = `closed: ${reason}`; },
        status: ({connected}) => { if (!connected) status.textContent = 'reconnecting…'; },
      });
      panels.push(panel);
    }
  }).catch(e => alertError(e.title || 'Map unavailable', e.detail || e.message));

  async function refreshTable() {
    clearTimeout(timer);
    if (!alive) return;
    try {
      const cmp = await API.comparison(mapId);
      if (!alive) return;
      const rows = cmp.sessions.filter(r => ids.includes(r.id));
      fill(tableBox, rows.length ? comparisonTable(rows) : h('p', {class: 'muted'}, 'None of these sessions exists any more.'));
      if (rows.some(r => r.state !== 'failed' && !(r.vs_truth || r.vs_batch))) timer = setTimeout(refreshTable, 2000);
    } catch {
      timer = setTimeout(refreshTable, 3000);
    }
  }
  refreshTable();

  return () => {
    alive = false;
    clearTimeout(timer);
    for (const p of panels) { p.stream.close(); p.view.destroy(); }
    miChart.destroy();
    pxChart.destroy();
  };
}
