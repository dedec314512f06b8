// Experiments: the form that starts one — maps, planners, path lengths,
// restarts, the seed and the shared run parameters, generated from
// GET /api/experiment-parameters like the session form — and every experiment
// on the server with its state and progress.

import * as API from '../api.js';
import {h, fill} from '../dom.js';
import {numberField, choiceField} from '../session_form.js';
import {PAPER_PLANNERS} from './map_view.js';

const BASIC = ['restarts', 'seed', 'K', 'budget'];

function checkboxes(name, items, checked) {
  return items.map(({value, label}) => h('label', {class: 'layer-option'},
    h('input', {type: 'checkbox', name, value, checked: checked(value)}), ' ', label));
}

async function experimentForm(container) {
  const [{maps}, {planners}, listing] = await Promise.all([API.maps(), API.planners(), API.experimentParameters()]);
  const ready = maps.filter(m => m.status === 'ready');
  if (!ready.length) return fill(container, h('p', {class: 'muted'}, 'No map is ready yet: upload one on the ', h('a', {href: '#/'}, 'maps page'), '.'));
  const fields = new Map(listing.parameters.map(spec => [spec.name, spec.enum ? choiceField(spec, 'exp') : numberField(spec, 'exp')]));
  const mapBox = h('fieldset', {id: 'exp-map_ids'}, h('legend', {}, 'maps'),
    checkboxes('map', ready.map(m => ({value: m.id, label: `${m.name}${m.has_labels ? '' : ' (no labels)'}`})), v => v === ready[0].id));
  const plannerBox = h('fieldset', {id: 'exp-planners'}, h('legend', {}, 'planners'),
    checkboxes('planner', planners.map(p => ({value: p.name, label: p.name})), v => PAPER_PLANNERS.includes(v)));
  const lengths = h('input', {id: 'exp-lengths', name: 'lengths', value: '20, 40, 80, 160, 320', 'aria-describedby': 'exp-lengths-help'});
  const lengthsError = h('span', {class: 'field-error', 'aria-live': 'polite'});
  const formError = h('p', {class: 'form-error', role: 'alert'});
  const submit = h('button', {type: 'submit', class: 'primary'}, 'Start experiment');

  const spec = () => {
    const out = {
      map_ids: [...mapBox.querySelectorAll('input:checked')].map(i => Number(i.value)),
      planners: [...plannerBox.querySelectorAll('input:checked')].map(i => i.value),
      lengths: lengths.value.split(/[\s,]+/).filter(Boolean).map(Number),
    };
    for (const [name, f] of fields) out[name] = f.value();
    return out;
  };
  // The server names the field it refused ("lengths[2]", "K", "map_ids[0]"): mark that one.
  const showProblem = err => {
    for (const f of fields.values()) { f.error.textContent = ''; f.input.removeAttribute('aria-invalid'); }
    lengthsError.textContent = '';
    formError.textContent = err.detail ? `${err.title}: ${err.detail}` : err.message;
    const named = (err.field || '').replace(/\[\d+\].*$/, '');
    const field = fields.get(named);
    if (field) {
      field.error.textContent = err.detail;
      field.input.setAttribute('aria-invalid', 'true');
      const folded = field.input.closest('details');
      if (folded) folded.open = true;
      field.input.focus();
    } else if (named === 'lengths') {
      lengthsError.textContent = err.detail;
      lengths.focus();
    }
  };
  const basic = BASIC.filter(n => fields.has(n)).map(n => fields.get(n).el);
  const advanced = [...fields.keys()].filter(n => !BASIC.includes(n)).map(n => fields.get(n).el);
  fill(container, h('form', {class: 'session-form', novalidate: true, onsubmit: async e => {
    e.preventDefault();
    formError.textContent = '';
    submit.disabled = true;
    try {
      const created = await API.createExperiment(spec());
      location.hash = `#/experiments/${created.id}`;
    } catch (err) {
      showProblem(err);
    } finally {
      submit.disabled = false;
    }
  }},
  mapBox, plannerBox,
  h('div', {class: 'field'}, h('label', {for: 'exp-lengths'}, 'path lengths'), lengths,
    h('small', {id: 'exp-lengths-help', class: 'muted'}, 'steps, comma-separated; every run goes to the longest and is evaluated at each'), lengthsError),
  h('div', {class: 'field-grid'}, basic),
  h('details', {}, h('summary', {}, 'Model and refinement'), h('div', {class: 'field-grid'}, advanced)),
  formError,
  h('div', {class: 'form-row'}, submit)));
}

export function experimentTable(list) {
  return h('div', {class: 'table-wrap'}, h('table', {class: 'results-table'},
    h('thead', {}, h('tr', {}, ['experiment', 'maps', 'planners', 'lengths', 'restarts', 'state', 'jobs'].map(t => h('th', {scope: 'col'}, t)))),
    h('tbody', {}, [...list].reverse().map(e => h('tr', {},
      h('td', {}, h('a', {href: `#/experiments/${e.id}`}, `#${e.id}`)),
      h('td', {}, e.maps.map(m => m.name).join(', ')),
      h('td', {}, e.planners.join(', ')),
      h('td', {}, e.lengths.join(', ')),
      h('td', {class: 'num'}, e.restarts),
      h('td', {}, h('span', {class: `badge state-${e.state}`}, e.state)),
      h('td', {class: 'num'}, `${e.progress.jobs_done}/${e.progress.jobs_total}`))))));
}

export function mountExperiments(main) {
  let alive = true, timer = 0;
  const formBox = h('section', {class: 'panel', 'aria-labelledby': 'new-experiment'});
  const listBox = h('section', {class: 'panel', 'aria-labelledby': 'all-experiments'});
  fill(main, h('h1', {}, 'Experiments'),
    h('p', {class: 'lede'}, 'The paper\'s experiment: every planner from the same random starts, evaluated against the ground truth and the batch labels at every path length.'),
    h('div', {class: 'two-col'},
      h('div', {}, h('h2', {id: 'new-experiment'}, 'New experiment'), formBox),
      h('div', {}, h('h2', {id: 'all-experiments'}, 'All experiments'), listBox)));
  experimentForm(formBox).catch(e => fill(formBox, h('p', {class: 'form-error'}, e.message)));
  async function refresh() {
    clearTimeout(timer);
    try {
      const {experiments} = await API.experiments();
      if (!alive) return;
      fill(listBox, experiments.length ? experimentTable(experiments) : h('p', {class: 'muted'}, 'No experiments yet.'));
      if (experiments.some(e => e.state === 'running' || e.state === 'queued')) timer = setTimeout(refresh, 2000);
    } catch (e) {
      fill(listBox, h('p', {class: 'muted'}, e.message));
    }
  }
  refresh();
  return () => { alive = false; clearTimeout(timer); };
}
