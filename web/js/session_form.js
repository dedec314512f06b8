// The form for a new session, generated from what the server declares:
// GET /api/session-parameters (every field a session takes, with its type,
// default and range, and each planner's own parameters) and GET /api/planners
// (what each planner does). The browser checks the ranges as the user types;
// the server's 422 is shown beside the field it names, since it has the last word.

import * as API from './api.js';
import {h, fill} from './dom.js';

const BASIC = ['steps', 'period_ms', 'K', 'seed'];
// Declared fields the form sets itself (the map, the planner and its parameters)
// or leaves to their defaults (start: drawn from the seed; autostart: yes).
const NOT_FIELDS = new Set(['map_id', 'autostart', 'planner', 'planner_params', 'start']);

export function numberField(spec, prefix) {
  const id = `${prefix}-${spec.name}`;
  const integer = spec.type === 'integer';
  const input = h('input', {
    id, name: spec.name, type: 'number', inputmode: integer ? 'numeric' : 'decimal',
    step: integer ? 1 : 'any', value: spec.default,
    min: spec.exclusive_min ? null : spec.min, max: spec.max ?? null,
    'aria-describedby': `${id}-help ${id}-error`,
  });
  const range = spec.max === null || spec.max === undefined
    ? `${spec.exclusive_min ? '>' : '≥'} ${spec.min}`
    : `${spec.min}–${spec.max}`;
  const error = h('span', {class: 'field-error', id: `${id}-error`, 'aria-live': 'polite'});
  input.addEventListener('input', () => {
    const v = Number(input.value);
    let why = '';
    if (input.value === '' || !Number.isFinite(v)) why = 'a number, please';
    else if (integer && !Number.isInteger(v)) why = 'a whole number, please';
    else if (spec.exclusive_min ? v <= spec.min : v < spec.min) why = `must be ${spec.exclusive_min ? 'more than' : 'at least'} ${spec.min}`;
    else if (spec.max !== null && spec.max !== undefined && v > spec.max) why = `must be at most ${spec.max}`;
    error.textContent = why;
    input.setAttribute('aria-invalid', why ? 'true' : 'false');
  });
  return {
    el: h('div', {class: 'field'},
      h('label', {for: id}, spec.name), input,
      h('small', {id: `${id}-help`, class: 'muted'}, `${spec.description} (${range}, default ${spec.default})`), error),
    input, error,
    value: () => (integer ? parseInt(input.value, 10) : parseFloat(input.value)),
  };
}

export function choiceField(spec, prefix) {
  const id = `${prefix}-${spec.name}`;
  const select = h('select', {id, name: spec.name}, spec.enum.map(v => h('option', {value: v, selected: v === spec.default}, v)));
  const error = h('span', {class: 'field-error', id: `${id}-error`});
  return {
    el: h('div', {class: 'field'}, h('label', {for: id}, spec.name), select, h('small', {class: 'muted'}, spec.description), error),
    input: select, error, value: () => select.value,
  };
}

// Builds the form into `container`; onSubmit(params) resolves or throws an ApiError.
// Returns {params()} for callers that create several sessions from one form.
export async function sessionForm(container, mapId, {onSubmit, onCompare}) {
  const [{planners}, {parameters}] = await Promise.all([API.planners(), API.sessionParameters()]);
  const prefix = `map${mapId}`;
  const byPlanner = parameters.find(spec => spec.name === 'planner_params')?.by_planner ?? {};
  const fields = new Map(parameters.filter(spec => !NOT_FIELDS.has(spec.name))
    .map(spec => [spec.name, spec.enum ? choiceField(spec, prefix) : numberField(spec, prefix)]));
  const plannerSelect = h('select', {id: `${prefix}-planner`, name: 'planner'},
    planners.map(p => h('option', {value: p.name, selected: p.name === 'topic-perplexity'}, p.name)));
  const plannerHelp = h('small', {class: 'muted'});
  const plannerParams = h('div', {class: 'field-grid'});
  let plannerFields = new Map();
  const showPlanner = () => {
    const p = planners.find(x => x.name === plannerSelect.value);
    plannerHelp.textContent = p.description;
    const specs = byPlanner[p.name] ?? p.params;
    plannerFields = new Map(specs.map(spec => [spec.name, numberField(spec, `${prefix}-pp`)]));
    fill(plannerParams, [...plannerFields.values()].map(f => f.el));
    if (!specs.length) plannerParams.append(h('p', {class: 'muted'}, 'This planner has no parameters.'));
  };
  plannerSelect.addEventListener('change', showPlanner);
  showPlanner();
  const formError = h('p', {class: 'form-error', role: 'alert'});
  const submit = h('button', {type: 'submit', class: 'primary'}, 'Start session');
  const compare = h('button', {type: 'button', onclick: () => run(onCompare)},
    'Compare the four planners');

  const params = () => {
    const out = {map_id: mapId, planner: plannerSelect.value, planner_params: {}};
    for (const [name, f] of fields) out[name] = f.value();
    for (const [name, f] of plannerFields) out.planner_params[name] = f.value();
    return out;
  };

  // The server names the field it refused ("steps", "planner_params.min_d2"): mark that one.
  const showProblem = err => {
    for (const f of [...fields.values(), ...plannerFields.values()]) { f.error.textContent = ''; f.input.removeAttribute('aria-invalid'); }
    formError.textContent = err.detail ? `${err.title}: ${err.detail}` : err.message;
    const named = err.field || '';
    const field = fields.get(named) || plannerFields.get(named.replace(/^planner_params\./, ''));
    if (field) {
      field.error.textContent = err.detail;
      field.input.setAttribute('aria-invalid', 'true');
      const folded = field.input.closest('details');
      if (folded) folded.open = true;  // a field inside closed "Model and refinement" cannot take focus
      field.input.focus();
    }
  };

  async function run(action) {
    formError.textContent = '';
    submit.disabled = compare.disabled = true;
    try {
      await action(params());
    } catch (err) {
      showProblem(err);
    } finally {
      submit.disabled = compare.disabled = false;
    }
  }

  const basic = BASIC.filter(n => fields.has(n)).map(n => fields.get(n).el);
  const advanced = [...fields.keys()].filter(n => !BASIC.includes(n)).map(n => fields.get(n).el);
  fill(container, h('form', {class: 'session-form', novalidate: true, onsubmit: e => { e.preventDefault(); run(onSubmit); }},
    h('div', {class: 'field'}, h('label', {for: `${prefix}-planner`}, 'planner'), plannerSelect, plannerHelp),
    plannerParams,
    h('div', {class: 'field-grid'}, basic),
    h('details', {}, h('summary', {}, 'Model and refinement'), h('div', {class: 'field-grid'}, advanced)),
    formError,
    h('div', {class: 'form-row'}, submit, onCompare ? compare : null)));
  return {params};
}
