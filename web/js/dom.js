// A few DOM helpers, so views read as the markup they build.

// h("button", {class: "x", onclick: fn}, "text", child...) → element.
// Attributes starting with "on" become listeners; null/false children are skipped.
export function h(tag, attrs = {}, ...children) {
  const el = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs || {})) {
    if (v === null || v === undefined || v === false) continue;
    if (k.startsWith('on') && typeof v === 'function') el.addEventListener(k.slice(2), v);
    else if (k === 'class') el.className = v;
    else if (k === 'dataset') Object.assign(el.dataset, v);
    else if (k in el && typeof v !== 'string') el[k] = v;
    else el.setAttribute(k, v === true ? '' : String(v));
  }
  append(el, children);
  return el;
}

function append(el, children) {
  for (const c of children.flat(Infinity)) {
    if (c === null || c === undefined || c === false) continue;
    el.append(c instanceof Node ? c : document.createTextNode(String(c)));
  }
}

// Replaces an element's children.
export function fill(el, ...children) {
  el.replaceChildren();
  append(el, children);
  return el;
}

// A number to `digits` significant digits, without the zeros that precision
// pads after a decimal point (0.500 → 0.5, 1.00e+7 → 1e+7); an integer's own
// zeros are digits and stay (100 → 100), and integers below a million are
// shown whole (1000, not 1e+3: axis ticks and counts).
export function fmt(x, digits = 3) {
  if (x === null || x === undefined || Number.isNaN(x)) return '–';
  if (!Number.isFinite(x)) return x > 0 ? '∞' : '−∞';
  if (Number.isInteger(x) && Math.abs(x) < 1e6) return String(x);
  const [mantissa, exponent] = Number(x).toPrecision(digits).split('e');
  const trimmed = mantissa.includes('.') ? mantissa.replace(/\.?0+$/, '') : mantissa;
  return exponent === undefined ? trimmed : `${trimmed}e${exponent}`;
}

export function bytes(n) {
  if (n < 1024) return `${n} B`;
  if (n < 1024 * 1024) return `${(n / 1024).toFixed(1)} KiB`;
  return `${(n / 1024 / 1024).toFixed(1)} MiB`;
}

// Shows a message in the page's alert region (errors from the server say what to fix).
export function alertError(title, detail) {
  const box = document.getElementById('alerts');
  const item = h('div', {class: 'alert'},
    h('strong', {}, title), detail ? h('span', {}, ' ', detail) : null,
    h('button', {class: 'link', 'aria-label': 'Dismiss', onclick: () => item.remove()}, '×'));
  box.append(item);
  setTimeout(() => item.remove(), 15000);
}
