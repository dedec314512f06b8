// One map: its picture and facts, its ground-truth labels, a form for a new
// session, and every session on it with its results (the comparison table).

import * as API from '../api.js';
import {h, fill, alertError} from '../dom.js';
import {sessionForm} from '../session_form.js';
import {comparisonTable} from './comparison_table.js';

export const PAPER_PLANNERS = ['random-walk', 'stochastic-coverage', 'word-perplexity', 'topic-perplexity'];

export function mountMap(main, idText) {
  const id = Number(idText);
  let alive = true, timer = 0;
  const head = h('div', {class: 'map-head'});
  const formBox = h('section', {class: 'panel', 'aria-labelledby': 'new-session'});
  const sessionsBox = h('section', {class: 'panel', 'aria-labelledby': 'map-sessions'});
  fill(main, head, h('div', {class: 'two-col'},
    h('div', {}, h('h2', {id: 'new-session'}, 'New session'), formBox),
    h('div', {}, h('h2', {id: 'map-sessions'}, 'Sessions on this map'), sessionsBox)));

  async function load() {
    clearTimeout(timer);
    let m;
    try {
      m = await API.map(id);
    } catch (e) {
      if (!alive) return;
      fill(head, h('h1', {}, e.status === 404 ? 'Map not found' : e.title),
        h('p', {}, e.detail || e.message, ' ', h('a', {href: '#/'}, 'Back to the maps')));
      return;
    }
    if (!alive) return;
    renderHead(m);
    if (m.status === 'extracting') {
      fill(formBox, h('p', {}, 'Extracting words… ', h('progress', {max: 1, value: m.progress || 0, 'aria-label': 'extraction progress'})));
      timer = setTimeout(load, 700);
      return;
    }
    if (m.status !== 'ready') {
      fill(formBox, h('p', {class: 'form-error'}, `Word extraction failed: ${m.error}. Upload the map again.`));
      return;
    }
    await sessionForm(formBox, id, {
      onSubmit: async params => {
        const s = await API.createSession(params);
        location.hash = `#/sessions/${s.id}`;
      },
      onCompare: async params => {
        const ids = [];
        for (const planner of PAPER_PLANNERS) {
          const s = await API.createSession({...params, planner, planner_params: planner === params.planner ? params.planner_params : {}});
          ids.push(s.id);
        }
        location.hash = `#/compare/${id}?ids=${ids.join(',')}`;
      },
    });
    refreshSessions();
  }

  function renderHead(m) {
    const labelInput = h('input', {type: 'file', accept: 'image/png,image/tiff,.png,.tif,.tiff', id: 'labels-file'});
    const labelButton = h('button', {type: 'button', onclick: async () => {
      if (!labelInput.files[0]) return alertError('No label image', 'choose the label image first (the map\'s size, one grey or RGB value per class)');
      try {
        await API.upload(`/api/maps/${id}/labels`, labelInput.files[0], 'PUT');
        load();
      } catch (e) {
        alertError(e.title, e.detail);
      }
    }}, m.has_labels ? 'Replace labels' : 'Upload labels');
    fill(head,
      h('p', {class: 'crumbs'}, h('a', {href: '#/'}, 'Maps'), ' / ', m.name),
      h('h1', {}, m.name),
      h('div', {class: 'map-facts'},
        m.status === 'ready'
          ? h('img', {class: 'map-preview', src: `/api/maps/${id}/preview`, alt: `The map ${m.name}`})
          : null,
        h('dl', {class: 'facts'},
          h('dt', {}, 'size'), h('dd', {}, `${m.width} × ${m.height} px, ${m.format}`),
          h('dt', {}, 'words'), h('dd', {}, m.words ? m.words.toLocaleString() : '–'),
          h('dt', {}, 'cells'), h('dd', {}, m.words_summary?.cells ? `${m.words_summary.cells} of ${m.words_summary.cell_px} px` : '–'),
          h('dt', {}, 'ground truth'), h('dd', {}, m.has_labels ? 'labelled: results report MI against it' : 'none'),
          h('dt', {}, 'labels'), h('dd', {}, h('label', {for: 'labels-file', class: 'sr-only'}, 'Label image'), labelInput, labelButton))));
  }

  async function refreshSessions() {
    clearTimeout(timer);
    if (!alive) return;
    try {
      const cmp = await API.comparison(id);
      if (!alive) return;
      const rows = cmp.sessions;
      const compareLink = rows.length > 1
        ? h('p', {}, h('a', {class: 'button', href: `#/compare/${id}?ids=${rows.slice(-8).map(r => r.id).join(',')}`},
          `Compare ${Math.min(8, rows.length)} most recent side by side`))
        : null;
      fill(sessionsBox, rows.length ? [comparisonTable(rows), compareLink] : h('p', {class: 'muted'}, 'No sessions yet.'));
      if (rows.some(r => r.state === 'running' || (r.state === 'finished' && !r.vs_truth && !r.vs_batch)))
        timer = setTimeout(refreshSessions, 2000);
    } catch (e) {
      fill(sessionsBox, h('p', {class: 'muted'}, e.message));
    }
  }

  load();
  return () => { alive = false; clearTimeout(timer); };
}
