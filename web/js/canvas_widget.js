// What every canvas of the client shares: it redraws at most once per
// animation frame however many changes arrive (a burst of step frames costs
// one draw), and again whenever its container changes size.
export class CanvasWidget {
  constructor(container, className) {
    this.container = container;
    this.canvas = document.createElement('canvas');
    this.canvas.className = className;
    this.canvas.setAttribute('role', 'img');
    container.append(this.canvas);
    this.pending = 0;
    this.resizer = new ResizeObserver(() => this.invalidate());
    this.resizer.observe(container);
  }

  invalidate() {
    if (this.pending) return;
    this.pending = requestAnimationFrame(() => {
      this.pending = 0;
      this.draw();
    });
  }

  destroy() {
    this.resizer.disconnect();
    cancelAnimationFrame(this.pending);
    this.canvas.remove();
  }
}
