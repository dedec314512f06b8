// Number formatting (web/js/dom.js fmt), used by every chart axis and table.
import {test} from 'node:test';
import assert from 'node:assert/strict';
import {fmt} from '../../web/js/dom.js';

test("an integer keeps its own zeros (the perplexity axis read 0, 50, 1, 15 for 0, 50, 100, 150)", () => {
  assert.deepEqual([0, 50, 100, 150, 1000, 200].map((x) => fmt(x)), ['0', '50', '100', '150', '1000', '200']);
  assert.equal(fmt(10), '10');
  assert.equal(fmt(-300), '-300');
  assert.equal(fmt(123456), '123456');
});

test('zeros padded after a decimal point are dropped', () => {
  assert.equal(fmt(0.5), '0.5');
  assert.equal(fmt(1.5), '1.5');
  assert.equal(fmt(2), '2');
  assert.equal(fmt(0.1234), '0.123');
  assert.equal(fmt(12.0), '12');
  assert.equal(fmt(1.10, 3), '1.1');
  assert.equal(fmt(0.000120), '0.00012');
});

test('exponent forms keep their exponent and lose only mantissa padding', () => {
  assert.equal(fmt(10000000), '1e+7');
  assert.equal(fmt(123456.7), '1.23e+5');
  assert.equal(fmt(12345678), '1.23e+7');
  assert.equal(fmt(1e-7), '1e-7');
});

test('missing and infinite values', () => {
  assert.equal(fmt(null), '–');
  assert.equal(fmt(undefined), '–');
  assert.equal(fmt(NaN), '–');
  assert.equal(fmt(Infinity), '∞');
  assert.equal(fmt(-Infinity), '−∞');
});
