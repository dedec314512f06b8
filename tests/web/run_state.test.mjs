// The client's stream bookkeeping (web/js/run_state.js), without a browser:
// the binary label-grid format, and steps applied strictly in order.
import {test} from 'node:test';
import assert from 'node:assert/strict';
import {parseLabelGrid, RunState, NOT_VISITED} from '../../web/js/run_state.js';

function gridFrame(session, steps, cols, rows, labels) {
  const buf = new ArrayBuffer(16 + 2 * cols * rows);
  const v = new DataView(buf);
  'CLG1'.split('').forEach((c, i) => v.setUint8(i, c.charCodeAt(0)));
  v.setUint32(4, session, true);
  v.setUint32(8, steps, true);
  v.setUint16(12, cols, true);
  v.setUint16(14, rows, true);
  labels.forEach((l, i) => v.setUint16(16 + 2 * i, l, true));
  return buf;
}

const hello = (path = [[0, 0]]) => ({
  id: 7, state: 'running', params: {steps: 10, planner: 'random-walk'}, grid: {cols: 3, rows: 2, cell_px: 16},
  path, history: path.map((cell, step) => ({step, cell, path_word_perplexity: 2 + step, online_vs_truth: null})),
  seen: [[1, 0, 0, 5.5, 3.5, 2.5]], topic_colours: ['#ff0000', '#00ff00'], last_step: {},
});
const step = (n, cell, candidates = []) => ({step: n, cell, next: [0, 0], candidates, path_word_perplexity: 3, late_steps: 2,
  online_vs_truth: {mi_bits: 0.5, nmi: 0.4}, topic_colours: ['#111111', '#222222']});

test('label grid frames parse, little endian, and bad ones are refused', () => {
  const g = parseLabelGrid(gridFrame(7, 4, 3, 2, [0, 1, NOT_VISITED, 2, 0x1234, NOT_VISITED]));
  assert.deepEqual({session: g.session, steps: g.steps, cols: g.cols, rows: g.rows}, {session: 7, steps: 4, cols: 3, rows: 2});
  assert.deepEqual([...g.labels], [0, 1, NOT_VISITED, 2, 0x1234, NOT_VISITED]);
  const bad = gridFrame(7, 4, 3, 2, [0, 0, 0, 0, 0, 0]);
  new Uint8Array(bad)[0] = 'X'.charCodeAt(0);
  assert.throws(() => parseLabelGrid(bad), /CLG1/);
  assert.throws(() => parseLabelGrid(gridFrame(7, 4, 3, 2, [0, 0, 0, 0, 0, 0]).slice(0, 20)), /bytes/);
});

test('a hello replaces what the viewer knew', () => {
  const run = new RunState();
  run.applyHello(hello([[0, 0], [1, 0]]));
  assert.equal(run.stepsDone, 2);
  assert.equal(run.history.length, 2);
  assert.deepEqual(run.seen.get(1), {step: 0, planner: 5.5, word: 3.5, topic: 2.5});
  assert.equal(run.lastStep, null);  // an empty last_step means none
  assert.deepEqual(run.robot(), [1, 0]);
  run.applyHello(hello([[2, 1]]));
  assert.equal(run.stepsDone, 1);
  assert.deepEqual(run.path, [[2, 1]]);
});

test('steps apply in order; repeats are ignored and gaps reported', () => {
  const run = new RunState();
  assert.equal(run.applyStep(step(0, [0, 0])), 'gap');  // nothing to apply it to before a hello
  run.applyHello(hello([[0, 0]]));
  assert.equal(run.applyStep(step(0, [0, 0])), 'duplicate');  // already in the snapshot
  assert.equal(run.applyStep(step(2, [2, 0])), 'gap');
  assert.equal(run.stepsDone, 1);
  assert.equal(run.applyStep(step(1, [1, 0], [{cell: [2, 1], weight: 1, perplexity: 9, word_perplexity: 7, topic_perplexity: 4}])), 'applied');
  assert.equal(run.stepsDone, 2);
  assert.equal(run.session.steps_done, 2);
  assert.equal(run.session.late_steps, 2);
  assert.deepEqual(run.seen.get(run.index(2, 1)), {step: 1, planner: 9, word: 7, topic: 4});
  assert.deepEqual(run.topicColours, ['#111111', '#222222']);
  assert.deepEqual(run.history.at(-1).online_vs_truth, {mi_bits: 0.5, nmi: 0.4});
});

test('label grids: only the grid of this session\'s size, never an older one', () => {
  const run = new RunState();
  run.applyHello(hello());
  assert.equal(run.applyGrid(parseLabelGrid(gridFrame(7, 3, 3, 2, [0, 1, 1, NOT_VISITED, 0, 0]))), true);
  assert.equal(run.applyGrid(parseLabelGrid(gridFrame(7, 2, 3, 2, [1, 1, 1, 1, 1, 1]))), false);
  assert.equal(run.applyGrid(parseLabelGrid(gridFrame(7, 9, 2, 2, [1, 1, 1, 1]))), false);
  assert.deepEqual([...run.labelCounts()].sort(), [[0, 3], [1, 2]]);
});
