// What every canvas of the client shares: it redraws at most once per
// animation frame however many changes arrive (a burst of step frames costs
// one draw), and again whenever its container changes size.
export class CanvasWidget {
  // The canvas gets a box of its own inside `parent`, whose width it takes:
  // sharing the parent's width would stretch it wherever the parent lays out
  // several widgets side by side.
  constructor(parent, className) {
    this.container = document.createElement('div');
    this.container.className = `${className}-box`;
    this.canvas = document.createElement('canvas');
    this.canvas.className = className;
    this.canvas.setAttribute('role', 'img');
    this.container.append(this.canvas);
    parent.append(this.container);
    this.pending = 0;
    this.resizer = new ResizeObserver(() => this.invalidate());
    this.resizer.observe(this.container);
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
    this.container.remove();
  }
}
