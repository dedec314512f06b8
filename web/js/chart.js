// A small line chart on a canvas: several series over a shared x axis, with
// ticks, axis titles and a legend. Enough for MI and perplexity over the steps
// without a charting library. The canvas also gets a text summary for screen
// readers (aria-label).

import {fmt} from './dom.js';
import {CanvasWidget} from './canvas_widget.js';

function niceStep(range, target) {
  const raw = range / Math.max(1, target);
  const mag = 10 ** Math.floor(Math.log10(raw || 1));
  for (const m of [1, 2, 5, 10]) if (m * mag >= raw) return m * mag;
  return 10 * mag;
}

export class LineChart extends CanvasWidget {
  constructor(container, {title, xLabel = 'step', yLabel = '', height = 200}) {
    super(container, 'chart');
    this.title = title;
    this.xLabel = xLabel;
    this.yLabel = yLabel;
    this.height = height;
    this.series = [];
  }

  // series: [{name, colour, points: [[x, y], ...], dashed}]
  setSeries(series) {
    this.series = series;
    const parts = series.map(s => {
      const last = s.points[s.points.length - 1];
      return last ? `${s.name}: ${fmt(last[1])} at ${this.xLabel} ${last[0]}` : `${s.name}: no data`;
    });
    this.canvas.setAttribute('aria-label', `${this.title}. ${parts.join('; ')}`);
    this.invalidate();
  }

  draw() {
    const dpr = devicePixelRatio, W = Math.max(1, Math.round(this.container.clientWidth * dpr));
    const H = Math.round(this.height * dpr);
    if (this.canvas.width !== W || this.canvas.height !== H) {
      this.canvas.width = W;
      this.canvas.height = H;
      this.canvas.style.height = `${this.height}px`;
    }
    const ctx = this.canvas.getContext('2d');
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    const w = W / dpr, h = H / dpr;
    ctx.clearRect(0, 0, w, h);
    ctx.fillStyle = getComputedStyle(this.canvas).color || '#222';
    const ink = ctx.fillStyle;
    ctx.font = '600 14px system-ui, sans-serif';
    ctx.textAlign = 'left';
    ctx.textBaseline = 'top';
    ctx.fillText(this.title, 8, 4);

    const points = this.series.flatMap(s => s.points).filter(p => Number.isFinite(p[1]));
    // The legend: a wrapping row under the title, so it never covers the lines.
    ctx.font = '12px system-ui, sans-serif';
    const legend = [];
    let lx = 52, ly = 24;
    for (const s of this.series) {
      const width = ctx.measureText(s.name).width + 26;
      if (lx + width > w - 8 && lx > 52) { lx = 52; ly += 16; }
      legend.push({s, x: lx, y: ly});
      lx += width;
    }
    const left = 52, right = 10, top = (legend.length ? ly + 22 : 26), bottom = 34;
    const pw = w - left - right, ph = h - top - bottom;
    if (!points.length || pw < 20 || ph < 20) {
      ctx.font = '12px system-ui, sans-serif';
      ctx.fillText('no data yet', left, top + ph / 2);
      return;
    }
    let x0 = Math.min(...points.map(p => p[0])), x1 = Math.max(...points.map(p => p[0]));
    let y0 = Math.min(0, ...points.map(p => p[1])), y1 = Math.max(...points.map(p => p[1]));
    if (x1 === x0) x1 = x0 + 1;
    if (y1 === y0) y1 = y0 + 1;
    y1 += (y1 - y0) * 0.05;
    const X = x => left + (x - x0) / (x1 - x0) * pw, Y = y => top + ph - (y - y0) / (y1 - y0) * ph;

    ctx.strokeStyle = 'rgba(128,128,128,0.35)';
    ctx.lineWidth = 1;
    ctx.font = '12px system-ui, sans-serif';
    ctx.fillStyle = ink;
    const ys = niceStep(y1 - y0, 4);
    ctx.textAlign = 'right';
    ctx.textBaseline = 'middle';
    for (let y = Math.ceil(y0 / ys) * ys; y <= y1; y += ys) {
      ctx.beginPath();
      ctx.moveTo(left, Y(y));
      ctx.lineTo(left + pw, Y(y));
      ctx.stroke();
      ctx.fillText(fmt(y, 3), left - 4, Y(y));
    }
    const xs = Math.max(1, niceStep(x1 - x0, 6));
    ctx.textAlign = 'center';
    ctx.textBaseline = 'top';
    for (let x = Math.ceil(x0 / xs) * xs; x <= x1; x += xs) ctx.fillText(fmt(x, 4), X(x), top + ph + 4);
    ctx.fillText(this.xLabel, left + pw / 2, top + ph + 18);
    ctx.save();
    ctx.translate(10, top + ph / 2);
    ctx.rotate(-Math.PI / 2);
    ctx.fillText(this.yLabel, 0, -2);
    ctx.restore();

    ctx.textAlign = 'left';
    ctx.textBaseline = 'top';
    for (const {s, x, y} of legend) {
      ctx.fillStyle = s.colour;
      ctx.fillRect(x, y + 5, 16, 3);
      ctx.fillStyle = ink;
      ctx.fillText(s.name, x + 20, y);
    }
    for (const s of [...this.series].reverse()) {
      ctx.lineWidth = 2;
      ctx.strokeStyle = s.colour;
      ctx.setLineDash(s.dashed ? [5, 4] : []);
      ctx.beginPath();
      let started = false;
      for (const [x, y] of s.points) {
        if (!Number.isFinite(y)) { started = false; continue; }
        if (started) ctx.lineTo(X(x), Y(y)); else ctx.moveTo(X(x), Y(y));
        started = true;
      }
      ctx.stroke();
      if (s.points.length === 1 && Number.isFinite(s.points[0][1])) {
        ctx.fillStyle = s.colour;
        ctx.beginPath();
        ctx.arc(X(s.points[0][0]), Y(s.points[0][1]), 3, 0, 2 * Math.PI);
        ctx.fill();
      }
      ctx.setLineDash([]);
    }
  }
}
