// An experiment's WebSocket stream (/api/experiments/{id}/stream), kept
// connected: it reconnects with backoff (to 3 s) after a drop or a server
// restart, and the hello on every connection carries the whole state (the
// experiment and its aggregate table), so nothing needs replaying.

import {accessToken} from './api.js';

export class ExperimentStream {
  // handlers: frame({type, experiment, aggregate, job}), goodbye(reason), status(connected)
  constructor(id, handlers) {
    this.id = id;
    this.handlers = handlers;
    this.attempt = 0;
    this.closed = false;
    this.connect();
  }

  url() {
    const proto = location.protocol === 'https:' ? 'wss' : 'ws';
    const token = accessToken();
    return `${proto}://${location.host}/api/experiments/${this.id}/stream${token ? `?token=${encodeURIComponent(token)}` : ''}`;
  }

  connect() {
    if (this.closed) return;
    const ws = new WebSocket(this.url());
    this.ws = ws;
    ws.onopen = () => {
      this.attempt = 0;
      this.handlers.status?.(true);
    };
    ws.onmessage = e => {
      if (typeof e.data !== 'string') return;
      let f;
      try { f = JSON.parse(e.data); } catch { return; }
      if (f.type === 'goodbye') {
        this.closed = true;
        this.handlers.goodbye?.(f.reason);
        return;
      }
      if (f.data?.experiment) this.handlers.frame?.({type: f.type, ...f.data});
    };
    ws.onclose = () => {
      this.handlers.status?.(false);
      if (this.closed) return;
      const delay = Math.min(3000, 250 * 2 ** this.attempt++);
      this.timer = setTimeout(() => this.connect(), delay);
    };
  }

  close() {
    this.closed = true;
    clearTimeout(this.timer);
    this.ws?.close();
  }
}
