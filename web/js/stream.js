// A session's WebSocket stream that keeps itself connected: it reconnects
// with backoff after a network drop or a server restart, and the server's
// hello on every (re)connection resyncs the viewer. Lost frames (a "dropped"
// notice, or a step that skips ahead) trigger an explicit resync.

import * as API from './api.js';

import {accessToken} from './api.js';
import {parseLabelGrid} from './run_state.js';

const RESYNC_WAIT_MS = 2000;  // the server allows 2 resyncs a second after a burst of 4

export class SessionStream {
  // handlers: hello(snapshot), step(step), grid(grid), state(state, {state, error}),
  // results(summary), dropped(count), goodbye(reason), status({connected, attempt, lagMs})
  constructor(sessionId, handlers) {
    this.id = sessionId;
    this.handlers = handlers;
    this.attempt = 0;
    this.closed = false;
    this.dropped = 0;
    this.minDelay = Infinity;  // smallest (arrival − publication): the baseline for lag
    this.lagMs = 0;
    this.resyncPending = false;  // one snapshot asked for at a time, however many gaps follow
    this.failures = 0;           // connections refused in a row
    this.staleAfterMs = null;
    this.lastFrameAt = performance.now();
    // A connection can die without a close (a laptop's sleep, a dropped
    // route): while frames are expected, silence for too long means reconnect.
    this.watchdog = setInterval(() => {
      if (this.staleAfterMs && this.ws?.readyState === WebSocket.OPEN &&
          performance.now() - this.lastFrameAt > this.staleAfterMs) this.abandon();
    }, 1000);
    this.connect();
  }

  // Frames should arrive at least this often (ms), or null when none are due (paused, finished).
  expectFramesWithin(ms) {
    this.staleAfterMs = ms;
    this.lastFrameAt = performance.now();
  }

  url() {
    const proto = location.protocol === 'https:' ? 'wss' : 'ws';
    const token = accessToken();
    return `${proto}://${location.host}/api/sessions/${this.id}/stream${token ? `?token=${encodeURIComponent(token)}` : ''}`;
  }

  connect() {
    if (this.closed) return;
    const ws = new WebSocket(this.url());
    ws.binaryType = 'arraybuffer';
    this.ws = ws;
    ws.onopen = () => {
      ws.wasOpen = true;
      this.attempt = 0;
      this.failures = 0;
      this.lastFrameAt = performance.now();  // the watchdog counts from here
      this.minDelay = Infinity;  // the server may have restarted: a new clock
      this.resyncPending = false;  // the server sends a hello on every connection
      this.status(true);
    };
    ws.onmessage = e => this.receive(e.data);
    ws.onclose = () => {
      if (this.ws !== ws) return;
      this.ws = null;
      if (!ws.wasOpen && ++this.failures % 3 === 0) this.checkGone();
      this.reconnectLater();
    };
  }

  // Refused again and again: if the server is up, has rebuilt its stored
  // sessions and still does not know this one, it is gone; stop trying.
  async checkGone() {
    try {
      const health = await API.health();
      const known = await API.session(this.id).then(() => true, e => (e.status === 404 ? false : true));
      if (!known && health.sessions_restored !== false && !this.closed) {
        this.handlers.goodbye?.('the session no longer exists');
        this.close();
      }
    } catch { /* the server is down: keep trying */ }
  }

  reconnectLater() {
    if (this.closed) return;
    this.status(false);
    // 0.25 s, 0.5 s, 1 s, 2 s, then every 3 s: quick after a blip, gentle during an outage.
    const delay = Math.min(3000, 250 * 2 ** this.attempt++);
    clearTimeout(this.retry);
    this.retry = setTimeout(() => this.connect(), delay);
  }

  // Gives up on a silent socket without waiting for its close handshake.
  abandon() {
    const ws = this.ws;
    this.ws = null;
    if (ws) {
      ws.onclose = ws.onmessage = null;
      ws.close();
    }
    this.reconnectLater();
  }

  status(connected) {
    this.handlers.status?.({connected, attempt: this.attempt, lagMs: this.lagMs, dropped: this.dropped});
  }

  receive(data) {
    this.lastFrameAt = performance.now();
    if (data instanceof ArrayBuffer) {
      try {
        this.handlers.grid?.(parseLabelGrid(data));
      } catch (e) {
        console.warn(e.message);
      }
      return;
    }
    const frame = JSON.parse(data);
    if (frame.sent_us !== undefined) this.measureLag(frame.sent_us);
    switch (frame.type) {
      case 'hello': this.resyncPending = false; this.handlers.hello?.(frame.data); break;
      case 'step': if (this.handlers.step?.(frame.data) === 'gap') this.resync(); break;
      case 'state': this.handlers.state?.(frame.data.state, frame.data); break;
      case 'results': this.handlers.results?.(frame.data); break;
      case 'dropped':
        this.dropped += frame.count;
        this.handlers.dropped?.(this.dropped);
        this.resync();
        break;
      case 'goodbye':
        this.handlers.goodbye?.(frame.reason);
        // Deleted, or ended after its results (a normal close): nothing to reconnect to.
        if (/deleted|has ended/.test(frame.reason)) this.close();
        break;
    }
  }

  // The publication time is the server's steady clock, so only differences
  // mean anything: lag is how much later than its best this viewer hears.
  measureLag(sentUs) {
    const delay = performance.now() - sentUs / 1000;
    this.minDelay = Math.min(this.minDelay, delay);
    this.lagMs = delay - this.minDelay;
    this.status(true);
  }

  resync() {
    // One snapshot asked for at a time — but not waited for for ever: an
    // answer that does not come within RESYNC_WAIT_MS (lost, or refused by the
    // server's resync limit) may be asked for again at the next gap.
    const waiting = this.resyncPending && performance.now() - this.resyncAskedAt < RESYNC_WAIT_MS;
    if (waiting || this.ws?.readyState !== WebSocket.OPEN) return;
    this.resyncPending = true;
    this.resyncAskedAt = performance.now();
    this.ws.send(JSON.stringify({type: 'resync'}));
  }

  close() {
    this.closed = true;
    clearTimeout(this.retry);
    clearInterval(this.watchdog);
    const ws = this.ws;
    this.ws = null;
    if (!ws) return;
    ws.onclose = ws.onmessage = null;
    // Closing while still connecting makes the browser log an error: finish connecting first.
    if (ws.readyState === WebSocket.CONNECTING) ws.onopen = () => ws.close();
    else ws.close();
  }
}
