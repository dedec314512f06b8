// The client's self-healing stream (web/js/stream.js) against a fake
// WebSocket and fake timers: reconnection with backoff, resync on lost
// frames, no reconnection after a deletion, and the silent-socket watchdog.
import {test, beforeEach, afterEach, mock} from 'node:test';
import assert from 'node:assert/strict';

class FakeSocket {
  static all = [];
  static CONNECTING = 0;
  static OPEN = 1;
  constructor(url) {
    this.url = url;
    this.sent = [];
    this.readyState = 0;
    FakeSocket.all.push(this);
  }
  open() { this.readyState = 1; this.onopen?.(); }
  message(data) { this.onmessage?.({data: typeof data === 'string' ? data : data}); }
  send(text) { this.sent.push(JSON.parse(text)); }
  close() { this.readyState = 3; this.onclose?.(); }
}

let now = 0;
beforeEach(() => {
  FakeSocket.all = [];
  globalThis.WebSocket = FakeSocket;
  globalThis.location = {protocol: 'http:', host: '127.0.0.1:8080', search: ''};
  const store = new Map();
  globalThis.sessionStorage = {getItem: k => store.get(k) ?? null, setItem: (k, v) => store.set(k, v)};
  now = 0;
  performance.now = () => now;
  mock.timers.enable({apis: ['setTimeout', 'setInterval']});
});
afterEach(() => mock.timers.reset());

const {SessionStream} = await import('../../web/js/stream.js');
const advance = ms => { now += ms; mock.timers.tick(ms); };
const frame = (type, data, extra = {}) => JSON.stringify({type, session: 3, seq: 1, sent_us: now * 1000, data, ...extra});

test('connects to the session\'s stream and hands frames to their handlers', () => {
  const seen = [];
  new SessionStream(3, {hello: d => seen.push(['hello', d.id]), state: s => seen.push(['state', s]),
    status: s => seen.push(['status', s.connected])});
  const ws = FakeSocket.all[0];
  assert.equal(ws.url, 'ws://127.0.0.1:8080/api/sessions/3/stream');
  ws.open();
  ws.message(frame('hello', {id: 3}));
  ws.message(frame('state', {state: 'paused'}));
  assert.deepEqual(seen.filter(s => s[0] !== 'status'), [['hello', 3], ['state', 'paused']]);
  assert.ok(seen.some(s => s[0] === 'status' && s[1] === true));
});

test('reconnects with growing delays until the server is back, then starts over', () => {
  const statuses = [];
  new SessionStream(3, {status: s => statuses.push(s.connected)});
  FakeSocket.all[0].open();
  FakeSocket.all[0].close();  // the server went away
  assert.equal(statuses.at(-1), false);
  advance(249);
  assert.equal(FakeSocket.all.length, 1);
  advance(1);
  assert.equal(FakeSocket.all.length, 2);  // after 250 ms
  FakeSocket.all[1].close();  // refused
  advance(499);
  assert.equal(FakeSocket.all.length, 2);
  advance(1);
  assert.equal(FakeSocket.all.length, 3);  // after 500 ms more
  FakeSocket.all[2].open();  // back
  assert.equal(statuses.at(-1), true);
  FakeSocket.all[2].close();
  advance(250);
  assert.equal(FakeSocket.all.length, 4);  // the backoff started over
});

test('lost frames ask the server for a fresh snapshot', () => {
  let dropped = 0;
  new SessionStream(3, {step: s => (s.step === 5 ? 'gap' : 'applied'), dropped: n => { dropped = n; }});
  const ws = FakeSocket.all[0];
  ws.open();
  ws.message(frame('step', {step: 4}));
  assert.deepEqual(ws.sent, []);
  ws.message(frame('step', {step: 5}));
  assert.deepEqual(ws.sent, [{type: 'resync'}]);
  ws.message(frame('step', {step: 5}));  // more gaps before the snapshot comes: no second request
  ws.message(JSON.stringify({type: 'dropped', count: 3}));
  assert.equal(dropped, 3);
  assert.deepEqual(ws.sent, [{type: 'resync'}]);
  ws.message(frame('hello', {id: 3}));
  ws.message(JSON.stringify({type: 'dropped', count: 1}));
  assert.equal(dropped, 4);
  assert.deepEqual(ws.sent, [{type: 'resync'}, {type: 'resync'}]);
});

test('a snapshot asked for that never comes is asked for again at the next gap, not waited for for ever', () => {
  new SessionStream(3, {step: () => 'gap'});
  const ws = FakeSocket.all[0];
  ws.open();
  ws.message(frame('step', {step: 5}));
  ws.message(frame('step', {step: 6}));
  assert.deepEqual(ws.sent, [{type: 'resync'}]);
  advance(2500);  // no hello: lost, or refused
  ws.message(frame('step', {step: 7}));
  assert.deepEqual(ws.sent, [{type: 'resync'}, {type: 'resync'}]);
});

test('a session the restored server does not know is given up after repeated refusals', async () => {
  const asked = [];
  globalThis.fetch = async url => {
    asked.push(url);
    return url === '/api/health'
      ? {ok: true, status: 200, json: async () => ({status: 'ok', sessions_restored: true})}
      : {ok: false, status: 404, statusText: 'Not Found', json: async () => ({title: 'Unknown session'})};
  };
  const reasons = [];
  new SessionStream(3, {goodbye: r => reasons.push(r)});
  FakeSocket.all[0].close();  // refused
  advance(250); FakeSocket.all[1].close();
  advance(500); FakeSocket.all[2].close();  // the third: ask
  await new Promise(r => setImmediate(r));
  assert.deepEqual(asked.sort(), ['/api/health', '/api/sessions/3']);
  assert.deepEqual(reasons, ['the session no longer exists']);
  advance(10000);
  assert.equal(FakeSocket.all.length, 3);
});

test('while stored sessions are still being rebuilt, a missing one is waited for', async () => {
  globalThis.fetch = async url => (url === '/api/health'
    ? {ok: true, status: 200, json: async () => ({status: 'ok', sessions_restored: false})}
    : {ok: false, status: 404, statusText: 'Not Found', json: async () => ({title: 'Unknown session'})});
  const stream = new SessionStream(3, {});
  for (let i = 0; i < 3; ++i) { FakeSocket.all[i].close(); advance(2000); }
  await new Promise(r => setImmediate(r));
  assert.equal(stream.closed, false);  // still trying
  FakeSocket.all.at(-1).close();
  advance(3000);
  assert.equal(FakeSocket.all.length, 5);
  stream.close();
});

test('closing while still connecting waits for the connection, then closes it', () => {
  const stream = new SessionStream(3, {});
  const ws = FakeSocket.all[0];
  let closed = false;
  ws.close = () => { closed = true; };
  stream.close();
  assert.equal(closed, false);  // closing a connecting socket would log an error in a browser
  ws.readyState = 1;
  ws.onopen();
  assert.equal(closed, true);
  advance(10000);
  assert.equal(FakeSocket.all.length, 1);
});

test('a deleted session is not reconnected to; another goodbye (shutdown) is', () => {
  const reasons = [];
  new SessionStream(3, {goodbye: r => reasons.push(r)});
  FakeSocket.all[0].open();
  FakeSocket.all[0].message(JSON.stringify({type: 'goodbye', reason: 'the server is shutting down'}));
  FakeSocket.all[0].close();
  advance(250);
  assert.equal(FakeSocket.all.length, 2);
  FakeSocket.all[1].open();
  FakeSocket.all[1].message(JSON.stringify({type: 'goodbye', reason: 'the session was deleted'}));
  advance(10000);
  assert.equal(FakeSocket.all.length, 2);
  assert.deepEqual(reasons, ['the server is shutting down', 'the session was deleted']);
});

test('a session that has ended (its results sent, then a normal close) is not reconnected to', () => {
  const got = [];
  new SessionStream(3, {results: r => got.push(r.steps), goodbye: r => got.push(r)});
  FakeSocket.all[0].open();
  FakeSocket.all[0].message(JSON.stringify({type: 'results', session: 3, seq: 9, data: {steps: 4}}));
  FakeSocket.all[0].message(JSON.stringify({type: 'goodbye', session: 3, reason: 'the session has ended'}));
  FakeSocket.all[0].close();
  advance(10000);
  assert.equal(FakeSocket.all.length, 1);  // before: reconnected, got the same results and close, forever
  assert.deepEqual(got, [4, 'the session has ended']);
});

test('a socket that goes silent while frames are due is abandoned and replaced', () => {
  const stream = new SessionStream(3, {});
  const ws = FakeSocket.all[0];
  ws.open();
  stream.expectFramesWithin(2000);
  advance(1500);
  ws.message(frame('step', {step: 0}));
  advance(1500);
  assert.equal(FakeSocket.all.length, 1);  // frames came in time
  advance(1000);  // 2.5 s of silence
  advance(250);
  assert.equal(FakeSocket.all.length, 2);
  stream.expectFramesWithin(null);  // paused: silence is fine
  FakeSocket.all[1].open();
  advance(60000);
  assert.equal(FakeSocket.all.length, 2);
  stream.close();
});

test('lag is how much later than its best this viewer hears frames', () => {
  let lag = -1;
  new SessionStream(3, {status: s => { lag = s.lagMs; }});
  const ws = FakeSocket.all[0];
  ws.open();
  now = 1000;
  ws.message(JSON.stringify({type: 'state', sent_us: 900 * 1000, data: {state: 'running'}}));  // 100 ms in flight
  assert.equal(lag, 0);
  now = 2000;
  ws.message(JSON.stringify({type: 'state', sent_us: 1700 * 1000, data: {state: 'running'}}));  // 300 ms
  assert.equal(lag, 200);
});
