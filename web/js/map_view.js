// A map with a run drawn over it in layers — the online topic labels of
// visited cells, a perplexity heat map, the path from blue (start) to red
// (now), the candidates' weights and the robot — each of which can be toggled
// and faded. Drawn on one canvas, redrawn on the next animation frame after
// anything changes. Hover (or the arrow keys, once focused) picks a cell.

import {NOT_VISITED} from './run_state.js';
import {CanvasWidget} from './canvas_widget.js';

export const LAYERS = [
  {key: 'labels', name: 'Topic labels', alpha: 0.55},
  {key: 'heat', name: 'Perplexity heat map', alpha: 0.6, on: false},
  {key: 'path', name: 'Path', alpha: 0.9},
  {key: 'candidates', name: 'Candidate weights', alpha: 1},
  {key: 'robot', name: 'Robot', alpha: 1},
];

// Viridis at five stops: perceptually even, readable by the colour-blind.
const VIRIDIS = [[68, 1, 84], [59, 82, 139], [33, 145, 140], [94, 201, 98], [253, 231, 37]];
export function heatColour(t) {
  const x = Math.max(0, Math.min(1, t)) * (VIRIDIS.length - 1);
  const i = Math.min(VIRIDIS.length - 2, Math.floor(x)), f = x - i;
  const c = VIRIDIS[i].map((v, k) => Math.round(v + (VIRIDIS[i + 1][k] - v) * f));
  return `rgb(${c[0]},${c[1]},${c[2]})`;
}

// Blue at the start of the path, red at its end.
export function pathColour(t) {
  return `hsl(${Math.round(240 * (1 - t))}, 90%, 48%)`;
}

export class MapView extends CanvasWidget {
  constructor(container, {mapWidth, mapHeight, imageUrl, label = 'Map', compact = false}) {
    super(container, 'map-canvas');
    this.mapWidth = mapWidth;
    this.mapHeight = mapHeight;
    this.compact = compact;
    this.layers = Object.fromEntries(LAYERS.map(l => [l.key, {on: l.on !== false, alpha: l.alpha}]));
    if (compact) this.layers.candidates.on = false;
    this.run = null;
    this.heatKind = 'word';  // which perplexity the heat map shows: 'word', 'topic' or 'planner'
    this.cursor = null;  // the highlighted cell [col, row]
    this.onPick = null;  // (cell or null) → void
    // The whole map stays in view: on a tall monitor a square map would otherwise outgrow the screen.
    if (!compact) container.style.maxWidth = `calc(86vh * ${mapWidth / mapHeight})`;
    this.canvas.tabIndex = compact ? -1 : 0;
    this.canvas.setAttribute('aria-label', label);
    this.image = new Image();
    this.image.onload = () => this.invalidate();
    this.image.src = imageUrl;
    if (!compact) this.bindPointer();
  }

  setRun(run) {
    this.run = run;
    this.invalidate();
  }

  setLayer(key, changes) {
    Object.assign(this.layers[key], changes);
    this.invalidate();
  }

  // Canvas pixels per map pixel.
  get scale() { return this.canvas.width / this.mapWidth; }

  bindPointer() {
    const pick = cell => {
      this.cursor = cell;
      this.invalidate();
      this.onPick?.(cell);
    };
    this.canvas.addEventListener('mousemove', e => {
      const cell = this.cellAt(e);
      if (!cell || (this.cursor && cell[0] === this.cursor[0] && cell[1] === this.cursor[1])) return;
      pick(cell);
    });
    this.canvas.addEventListener('mouseleave', () => pick(null));
    this.canvas.addEventListener('keydown', e => {
      const moves = {ArrowLeft: [-1, 0], ArrowRight: [1, 0], ArrowUp: [0, -1], ArrowDown: [0, 1]};
      if (!moves[e.key] || !this.run?.grid) return;
      e.preventDefault();
      const [dc, dr] = moves[e.key];
      const start = this.cursor || this.run.robot() || [0, 0];
      const g = this.run.grid;
      pick([Math.max(0, Math.min(g.cols - 1, start[0] + dc)), Math.max(0, Math.min(g.rows - 1, start[1] + dr))]);
    });
    this.canvas.addEventListener('blur', () => pick(null));
  }

  cellAt(event) {
    if (!this.run?.grid) return null;
    const rect = this.canvas.getBoundingClientRect();
    const x = (event.clientX - rect.left) / rect.width * this.mapWidth;
    const y = (event.clientY - rect.top) / rect.height * this.mapHeight;
    const g = this.run.grid;
    const col = Math.floor(x / g.cell_px), row = Math.floor(y / g.cell_px);
    return col >= 0 && row >= 0 && col < g.cols && row < g.rows ? [col, row] : null;
  }

  // The canvas rectangle of a cell (cells at the right and bottom edges may be partial).
  cellRect(col, row) {
    const s = this.scale, px = this.run.grid.cell_px;
    const x = col * px * s, y = row * px * s;
    return [x, y, Math.min(px * s, this.canvas.width - x), Math.min(px * s, this.canvas.height - y)];
  }

  cellCentre(col, row) {
    const [x, y, w, hgt] = this.cellRect(col, row);
    return [x + w / 2, y + hgt / 2];
  }

  draw() {
    const width = Math.max(1, Math.round(this.container.clientWidth * devicePixelRatio));
    const height = Math.max(1, Math.round(width * this.mapHeight / this.mapWidth));
    if (this.canvas.width !== width || this.canvas.height !== height) {
      this.canvas.width = width;
      this.canvas.height = height;
    }
    const ctx = this.canvas.getContext('2d');
    ctx.globalAlpha = 1;
    ctx.fillStyle = '#222';
    ctx.fillRect(0, 0, width, height);
    if (this.image.complete && this.image.naturalWidth) ctx.drawImage(this.image, 0, 0, width, height);
    const run = this.run;
    if (!run?.grid) return;
    if (this.layers.labels.on) this.drawLabels(ctx);
    if (this.layers.heat.on) this.drawHeat(ctx);
    if (this.layers.path.on) this.drawPath(ctx);
    if (this.layers.candidates.on) this.drawCandidates(ctx);
    if (this.layers.robot.on) this.drawRobot(ctx);
    if (this.cursor) {
      const [x, y, w, hgt] = this.cellRect(...this.cursor);
      ctx.globalAlpha = 1;
      ctx.lineWidth = Math.max(1.5, 2 * devicePixelRatio);
      ctx.strokeStyle = '#fff';
      ctx.strokeRect(x, y, w, hgt);
    }
  }

  drawLabels(ctx) {
    const run = this.run;
    if (!run.labels) return;
    ctx.globalAlpha = this.layers.labels.alpha;
    const {cols} = run.grid;
    for (let i = 0; i < run.labels.length; ++i) {
      const label = run.labels[i];
      if (label === NOT_VISITED) continue;
      ctx.fillStyle = run.topicColours[label] || '#888';
      ctx.fillRect(...this.cellRect(i % cols, Math.floor(i / cols)));
    }
  }

  setHeatKind(kind) {
    this.heatKind = kind;
    this.invalidate();
  }

  drawHeat(ctx) {
    const run = this.run;
    const value = s => s[this.heatKind];
    let min = Infinity, max = -Infinity;  // (a loop: spreading a huge array into Math.min overflows the stack)
    for (const seen of run.seen.values()) {
      const p = value(seen);
      if (Number.isFinite(p)) { min = Math.min(min, p); max = Math.max(max, p); }
    }
    if (min > max) return;
    // Log scale: perplexities span orders of magnitude between known and new terrain.
    const lo = Math.log(Math.max(1e-9, min)), hi = Math.log(Math.max(1e-9, max));
    ctx.globalAlpha = this.layers.heat.alpha;
    const {cols} = run.grid;
    for (const [i, seen] of run.seen) {
      const p = value(seen);
      if (!Number.isFinite(p)) continue;
      ctx.fillStyle = heatColour(hi > lo ? (Math.log(Math.max(1e-9, p)) - lo) / (hi - lo) : 1);
      ctx.fillRect(...this.cellRect(i % cols, Math.floor(i / cols)));
    }
  }

  drawPath(ctx) {
    const path = this.run.path;
    if (!path.length) return;
    ctx.globalAlpha = this.layers.path.alpha;
    ctx.lineWidth = Math.max(1.5, Math.min(6, this.run.grid.cell_px * this.scale * 0.18));
    ctx.lineCap = 'round';
    const n = path.length;
    for (let i = 1; i < n; ++i) {
      ctx.strokeStyle = pathColour(i / Math.max(1, n - 1));
      ctx.beginPath();
      ctx.moveTo(...this.cellCentre(...path[i - 1]));
      ctx.lineTo(...this.cellCentre(...path[i]));
      ctx.stroke();
    }
    ctx.fillStyle = pathColour(0);
    const [sx, sy] = this.cellCentre(...path[0]);
    ctx.beginPath();
    ctx.arc(sx, sy, ctx.lineWidth * 1.4, 0, 2 * Math.PI);
    ctx.fill();
  }

  drawCandidates(ctx) {
    const step = this.run.lastStep;
    if (!step?.candidates?.length) return;
    const total = step.candidates.reduce((a, c) => a + c.weight, 0) || 1;
    const cellPx = this.run.grid.cell_px * this.scale;
    ctx.globalAlpha = this.layers.candidates.alpha;
    for (const c of step.candidates) {
      const share = c.weight / total;
      const chosen = step.next && c.cell[0] === step.next[0] && c.cell[1] === step.next[1];
      const [x, y] = this.cellCentre(...c.cell);
      const r = Math.max(2, cellPx * 0.45 * Math.sqrt(share));
      ctx.fillStyle = 'rgba(255,255,255,0.85)';
      ctx.strokeStyle = chosen ? pathColour(1) : '#111';
      ctx.lineWidth = chosen ? Math.max(2, 2 * devicePixelRatio) : 1;
      ctx.beginPath();
      ctx.arc(x, y, r, 0, 2 * Math.PI);
      ctx.fill();
      ctx.stroke();
      if (cellPx >= 28) {
        ctx.fillStyle = '#111';
        ctx.font = `${Math.round(Math.min(14, cellPx / 3.2))}px system-ui, sans-serif`;
        ctx.textAlign = 'center';
        ctx.textBaseline = 'top';
        ctx.fillText(`${Math.round(share * 100)}%`, x, y + r + 1);
      }
    }
  }

  drawRobot(ctx) {
    const at = this.run.robot();
    if (!at) return;
    const [x, y] = this.cellCentre(...at);
    const r = Math.max(4, Math.min(12, this.run.grid.cell_px * this.scale * 0.3));
    ctx.globalAlpha = this.layers.robot.alpha;
    ctx.lineWidth = Math.max(2, r / 3);
    ctx.strokeStyle = '#fff';
    ctx.fillStyle = pathColour(1);
    ctx.beginPath();
    ctx.arc(x, y, r, 0, 2 * Math.PI);
    ctx.fill();
    ctx.stroke();
  }
}
