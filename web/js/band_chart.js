// MI against path length, the paper's Fig. 4: one curve per planner through
// the means over restarts, with a shaded band of ± one standard deviation, on
// a log x axis (lengths double: 20, 40, ..., 320). Drawn on a canvas like the
// other charts; the canvas gets a text summary for screen readers.

import {fmt} from './dom.js';
import {CanvasWidget} from './canvas_widget.js';

// Distinct under colour-blindness (Okabe–Ito).
export const PLANNER_COLOURS = ['#0072b2', '#e69f00', '#009e73', '#cc79a7', '#d55e00', '#56b4e9', '#f0e442', '#000000'];

export class BandChart extends CanvasWidget {
  constructor(container, {title, yLabel, height = 260}) {
    super(container, 'chart');
    this.title = title;
    this.yLabel = yLabel;
    this.height = height;
    this.series = [];
  }

  // series: [{name, colour, points: [{x, mean, sd, n}]}] (sd null when n < 2)
  setSeries(series) {
    this.series = series;
    const parts = series.map(s => s.points.map(p => `${s.name} at ${p.x}: ${fmt(p.mean)} ± ${fmt(p.sd ?? 0)} (n=${p.n})`).join(', '));
    this.canvas.setAttribute('aria-label', `${this.title}. ${parts.join('; ') || 'no jobs finished yet'}`);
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
    const ink = getComputedStyle(this.canvas).color || '#222';
    ctx.fillStyle = ink;
    ctx.font = '600 14px system-ui, sans-serif';
    ctx.textAlign = 'left';
    ctx.textBaseline = 'top';
    ctx.fillText(this.title, 8, 4);
    ctx.font = '12px system-ui, sans-serif';
    let lx = 52, ly = 24;
    const legend = [];
    for (const s of this.series) {
      const width = ctx.measureText(s.name).width + 26;
      if (lx + width > w - 8 && lx > 52) { lx = 52; ly += 16; }
      legend.push({s, x: lx, y: ly});
      lx += width;
    }
    const points = this.series.flatMap(s => s.points).filter(p => Number.isFinite(p.mean));
    const left = 52, right = 12, top = legend.length ? ly + 22 : 26, bottom = 34;
    const pw = w - left - right, ph = h - top - bottom;
    if (!points.length || pw < 20 || ph < 20) {
      ctx.fillText('no jobs finished yet', left, top + ph / 2);
      return;
    }
    const xsAll = [...new Set(points.map(p => p.x))].sort((a, b) => a - b);
    const lx0 = Math.log(xsAll[0]), lx1 = Math.log(xsAll[xsAll.length - 1]);
    const X = x => left + (lx1 === lx0 ? 0.5 : (Math.log(x) - lx0) / (lx1 - lx0)) * pw;
    const lo = points.map(p => p.mean - (p.sd ?? 0)), hi = points.map(p => p.mean + (p.sd ?? 0));
    const y0 = Math.min(0, ...lo);
    let y1 = Math.max(...hi);
    if (y1 <= y0) y1 = y0 + 1;
    y1 += (y1 - y0) * 0.05;
    const Y = y => top + ph - (y - y0) / (y1 - y0) * ph;

    ctx.strokeStyle = 'rgba(128,128,128,0.35)';
    ctx.lineWidth = 1;
    ctx.textAlign = 'right';
    ctx.textBaseline = 'middle';
    const step = niceStep(y1 - y0, 4);
    for (let y = Math.ceil(y0 / step) * step; y <= y1; y += step) {
      ctx.beginPath();
      ctx.moveTo(left, Y(y));
      ctx.lineTo(left + pw, Y(y));
      ctx.stroke();
      ctx.fillText(fmt(y, 3), left - 4, Y(y));
    }
    ctx.textAlign = 'center';
    ctx.textBaseline = 'top';
    for (const x of xsAll) ctx.fillText(String(x), X(x), top + ph + 4);
    ctx.fillText('path length (steps)', left + pw / 2, top + ph + 18);
    ctx.save();
    ctx.translate(10, top + ph / 2);
    ctx.rotate(-Math.PI / 2);
    ctx.fillText(this.yLabel, 0, -2);
    ctx.restore();

    for (const s of this.series) {
      const pts = s.points.filter(p => Number.isFinite(p.mean)).sort((a, b) => a.x - b.x);
      if (!pts.length) continue;
      // The band: mean + sd along the top, mean − sd back along the bottom.
      ctx.fillStyle = s.colour;
      ctx.globalAlpha = 0.15;
      ctx.beginPath();
      pts.forEach((p, i) => (i ? ctx.lineTo : ctx.moveTo).call(ctx, X(p.x), Y(p.mean + (p.sd ?? 0))));
      [...pts].reverse().forEach(p => ctx.lineTo(X(p.x), Y(p.mean - (p.sd ?? 0))));
      ctx.closePath();
      ctx.fill();
      ctx.globalAlpha = 1;
      ctx.strokeStyle = s.colour;
      ctx.lineWidth = 2;
      ctx.beginPath();
      pts.forEach((p, i) => (i ? ctx.lineTo : ctx.moveTo).call(ctx, X(p.x), Y(p.mean)));
      ctx.stroke();
      for (const p of pts) {
        ctx.beginPath();
        ctx.arc(X(p.x), Y(p.mean), 3, 0, 2 * Math.PI);
        ctx.fill();
      }
    }
    ctx.textAlign = 'left';
    ctx.textBaseline = 'top';
    for (const {s, x, y} of legend) {
      ctx.fillStyle = s.colour;
      ctx.fillRect(x, y + 5, 16, 3);
      ctx.fillStyle = ink;
      ctx.fillText(s.name, x + 20, y);
    }
  }
}

function niceStep(range, target) {
  const raw = range / Math.max(1, target);
  const mag = 10 ** Math.floor(Math.log10(raw || 1));
  for (const m of [1, 2, 5, 10]) if (m * mag >= raw) return m * mag;
  return 10 * mag;
}
