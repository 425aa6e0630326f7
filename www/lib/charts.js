// Small canvas charts for the lab panels and the watch panel: the Pareto front (with earlier
// generations fading), line charts (hypervolume, outcome rates, capture error) and the
// heat map of an actor surface. Sharp on high-DPI screens; every function draws the
// whole chart from its data, so a redraw after a resize is one call.
//
// Colours: www/lib/palette.js, shared with the field and the legends.

import { PALETTE } from './palette.js';
import { invades } from './core.js';

// 1234567 -> "1,234,567" (rounded). Not toLocaleString: its first call loads locale data,
// a 20-30 ms task on the main thread.
export function grouped(x) {
  return String(Math.round(x)).replace(/\B(?=(\d{3})+(?!\d))/g, ',');
}

const FONT = '12px system-ui, -apple-system, "Segoe UI", Roboto, sans-serif';

// Size the backing store to the element's CSS size times the device pixel ratio and
// return a context that draws in CSS pixels.
export function prepare(canvas) {
  const dpr = window.devicePixelRatio || 1;
  const rect = canvas.getBoundingClientRect();
  const w = Math.max(1, Math.round(rect.width));
  const h = Math.max(1, Math.round(rect.height));
  const bw = Math.round(w * dpr);
  const bh = Math.round(h * dpr);
  if (canvas.width !== bw || canvas.height !== bh) {
    canvas.width = bw;
    canvas.height = bh;
  }
  const ctx = canvas.getContext('2d');
  ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
  ctx.clearRect(0, 0, w, h);
  ctx.font = FONT;
  return { ctx, w, h };
}

// About `count` round tick values covering [lo, hi].
export function ticks(lo, hi, count) {
  if (!(hi > lo)) return [lo];
  const raw = (hi - lo) / Math.max(1, count);
  const mag = 10 ** Math.floor(Math.log10(raw));
  const step = [1, 2, 2.5, 5, 10].map((f) => f * mag).find((s) => s >= raw) || raw;
  const out = [];
  for (let v = Math.ceil(lo / step) * step; v <= hi + step * 1e-9; v += step) out.push(+v.toFixed(10));
  return out;
}

function fmt(v) {
  if (v === 0) return '0';
  const a = Math.abs(v);
  if (a >= 1000) return `${+(v / 1000).toPrecision(3)}k`;
  if (a < 0.01) return v.toExponential(0);
  return String(+v.toPrecision(3));
}

// Axes, grid and labels in a box; returns the mapping from data to CSS pixels.
export function axes(ctx, w, h, xr, yr, opts) {
  const pad = { l: 50, r: 16, t: 10, b: 34 };
  const box = { x: pad.l, y: pad.t, w: Math.max(10, w - pad.l - pad.r), h: Math.max(10, h - pad.t - pad.b) };
  const X = (v) => box.x + ((v - xr[0]) / (xr[1] - xr[0])) * box.w;
  const Y = (v) => box.y + box.h - ((v - yr[0]) / (yr[1] - yr[0])) * box.h;
  ctx.lineWidth = 1;
  ctx.strokeStyle = PALETTE.grid;
  ctx.fillStyle = PALETTE.muted;
  ctx.textBaseline = 'top';
  ctx.textAlign = 'center';
  const xt = opts.xTicks || ticks(xr[0], xr[1], Math.max(2, Math.floor(box.w / 70)));
  for (const v of xt) {
    const x = Math.round(X(v)) + 0.5;
    ctx.beginPath();
    ctx.moveTo(x, box.y);
    ctx.lineTo(x, box.y + box.h);
    ctx.stroke();
    ctx.fillText(opts.xFormat ? opts.xFormat(v) : fmt(v), x, box.y + box.h + 3);
  }
  ctx.textAlign = 'right';
  ctx.textBaseline = 'middle';
  for (const v of ticks(yr[0], yr[1], Math.max(2, Math.floor(box.h / 40)))) {
    const y = Math.round(Y(v)) + 0.5;
    ctx.beginPath();
    ctx.moveTo(box.x, y);
    ctx.lineTo(box.x + box.w, y);
    ctx.stroke();
    ctx.fillText(opts.yFormat ? opts.yFormat(v) : fmt(v), box.x - 4, y);
  }
  ctx.strokeStyle = PALETTE.muted;
  ctx.strokeRect(box.x + 0.5, box.y + 0.5, box.w, box.h);
  ctx.fillStyle = PALETTE.ink;
  ctx.textAlign = 'center';
  ctx.textBaseline = 'bottom';
  ctx.fillText(opts.xLabel || '', box.x + box.w / 2, h - 1);
  ctx.save();
  ctx.translate(11, box.y + box.h / 2);
  ctx.rotate(-Math.PI / 2);
  ctx.textBaseline = 'middle';
  ctx.fillText(opts.yLabel || '', 0, 0);
  ctx.restore();
  return { X, Y, box };
}

// A message in the middle of the plot box (not of the canvas, where it would cross the
// tick labels), or at its top (`top`, over data), on a backing so grid lines do not run
// through it.
export function message(ctx, box, text, top = false) {
  const cx = box.x + box.w / 2;
  const cy = top ? box.y + 14 : box.y + box.h / 2;
  const width = Math.min(ctx.measureText(text).width, box.w - 12);
  ctx.fillStyle = 'rgba(255, 255, 255, 0.9)';
  ctx.fillRect(cx - width / 2 - 4, cy - 9, width + 8, 18);
  ctx.fillStyle = PALETTE.muted;
  ctx.textAlign = 'center';
  ctx.textBaseline = 'middle';
  ctx.fillText(text, cx, cy, box.w - 12);
}

// The Pareto front: `fronts` oldest first, the last one current, each [{f1, f2}];
// members with the penalty objectives (no invasion: www/lib/core.js invades) are not drawn.
// Returns the current front's points on the canvas, [{x, y, index}], for hit testing.
//
// `opts` (all optional): `emptyText`, said when no member invades; `colours`, one colour
// per front, drawn alike instead of the current front over fading earlier ones (the
// watch panel's three input sets); `mark` {f1, f2}, one more point drawn as a star (a
// visitor's game), with `markMissing`, said when there is no mark to draw.
export function drawFront(canvas, fronts, selected, opts = {}) {
  const { ctx, w, h } = prepare(canvas);
  const invading = (m) => invades(m.f1);
  const mark = opts.mark && invading(opts.mark) ? opts.mark : null;
  const all = fronts.flat().filter(invading).concat(mark ? [mark] : []);
  if (all.length === 0) {
    const { box } = axes(ctx, w, h, [0, 10], [0, 0.2], { xLabel: 'f1: goal changes m', yLabel: 'f2: 1 / terminal distance' });
    message(ctx, box, opts.emptyText || 'No member invades yet.');
    return [];
  }
  const xmax = Math.max(4, ...all.map((m) => m.f1)) * 1.08;
  // f2 tightly around the points (fronts differ in the second or third decimal).
  const lo = Math.min(...all.map((m) => m.f2));
  const hi = Math.max(...all.map((m) => m.f2));
  const pad = 0.2 * Math.max(hi - lo, 0.05);
  const { X, Y, box } = axes(ctx, w, h, [0, xmax], [Math.max(0, lo - pad), hi + pad], {
    xLabel: 'f1: goal changes m',
    yLabel: 'f2: 1 / terminal distance',
    xFormat: (v) => (Number.isInteger(v) ? String(v) : ''),
  });
  const n = fronts.length;
  fronts.forEach((front, k) => {
    const current = k === n - 1 || !!opts.colours;
    const pts = front.filter(invading);
    if (pts.length === 0) return;
    const colour = opts.colours ? opts.colours[k] : current ? PALETTE.invader : PALETTE.old;
    // Older fronts fade: the most recent earlier front at 45 % opacity, then less.
    ctx.globalAlpha = current ? 1 : 0.1 + 0.35 * ((k + 1) / n);
    ctx.strokeStyle = colour;
    ctx.fillStyle = colour;
    ctx.lineWidth = current ? 1.5 : 1;
    // The attainment staircase of a minimisation front.
    ctx.beginPath();
    pts.forEach((m, i) => {
      const x = X(m.f1);
      const y = Y(m.f2);
      if (i === 0) ctx.moveTo(x, y);
      else {
        ctx.lineTo(x, Y(pts[i - 1].f2));
        ctx.lineTo(x, y);
      }
    });
    ctx.stroke();
    for (const m of pts) {
      ctx.beginPath();
      ctx.arc(X(m.f1), Y(m.f2), current ? 4 : 2.5, 0, 2 * Math.PI);
      ctx.fill();
    }
  });
  ctx.globalAlpha = 1;
  if (mark) {
    ctx.fillStyle = PALETTE.ink;
    ctx.font = '18px system-ui, sans-serif';
    ctx.textAlign = 'center';
    ctx.textBaseline = 'middle';
    ctx.fillText('★', X(mark.f1), Y(mark.f2));
    ctx.font = FONT;
  } else if (opts.markMissing) {
    message(ctx, box, opts.markMissing, true);
  }
  const current = fronts[n - 1] || [];
  const hits = [];
  current.forEach((m, index) => {
    if (!invading(m)) return;
    const p = { x: X(m.f1), y: Y(m.f2), index };
    hits.push(p);
    if (index === selected) {
      ctx.strokeStyle = PALETTE.ink;
      ctx.lineWidth = 2;
      ctx.beginPath();
      ctx.arc(p.x, p.y, 7, 0, 2 * Math.PI);
      ctx.stroke();
    }
  });
  return hits;
}

// The nearest point within `radius` CSS pixels of (x, y), or null.
export function hit(points, x, y, radius) {
  let best = null;
  let bestD = radius * radius;
  for (const p of points) {
    const d = (p.x - x) ** 2 + (p.y - y) ** 2;
    if (d <= bestD) {
      best = p;
      bestD = d;
    }
  }
  return best;
}

// Line charts: series [{label, color, points: [[x, y], ...], dots}] over xr and yr.
export function drawLines(canvas, series, xr, yr, opts) {
  const { ctx, w, h } = prepare(canvas);
  const any = series.some((s) => s.points.length > 0);
  const { X, Y, box } = axes(ctx, w, h, xr, yr, opts);
  if (!any) {
    message(ctx, box, opts.emptyText || 'No data yet.');
    return;
  }
  ctx.save();
  ctx.beginPath();
  ctx.rect(box.x, box.y, box.w, box.h);
  ctx.clip();
  for (const s of series) {
    ctx.strokeStyle = s.color;
    ctx.fillStyle = s.color;
    ctx.lineWidth = 2;
    ctx.setLineDash(s.dash || []);
    ctx.beginPath();
    s.points.forEach(([x, y], i) => (i === 0 ? ctx.moveTo(X(x), Y(y)) : ctx.lineTo(X(x), Y(y))));
    ctx.stroke();
    if (s.dots) {
      for (const [x, y] of s.points) {
        ctx.beginPath();
        ctx.arc(X(x), Y(y), 3, 0, 2 * Math.PI);
        ctx.fill();
      }
    }
  }
  ctx.restore();
  ctx.setLineDash([]);
  // Legend, top right inside the box.
  const labelled = series.filter((s) => s.label);
  ctx.textAlign = 'right';
  ctx.textBaseline = 'middle';
  labelled.forEach((s, i) => {
    const y = box.y + 10 + i * 15;
    ctx.fillStyle = PALETTE.ink;
    ctx.fillText(s.label, box.x + box.w - 26, y);
    ctx.strokeStyle = s.color;
    ctx.lineWidth = 2;
    ctx.setLineDash(s.dash || []);
    ctx.beginPath();
    ctx.moveTo(box.x + box.w - 22, y);
    ctx.lineTo(box.x + box.w - 6, y);
    ctx.stroke();
    ctx.setLineDash([]);
  });
}

// A diverging colour-blind-safe map (PuOr): -1 purple, 0 near white, +1 orange.
function diverging(t) {
  const stops = [
    [-1, [84, 39, 136]],
    [-0.5, [153, 142, 195]],
    [0, [247, 247, 247]],
    [0.5, [241, 163, 64]],
    [1, [179, 88, 6]],
  ];
  t = Math.max(-1, Math.min(1, t));
  for (let k = 1; k < stops.length; k++) {
    if (t <= stops[k][0]) {
      const [a, ca] = stops[k - 1];
      const [b, cb] = stops[k];
      const u = (t - a) / (b - a);
      return ca.map((c, i) => Math.round(c + u * (cb[i] - c)));
    }
  }
  return stops[stops.length - 1][1];
}

// A heat map of `values` (ny rows from the smallest y up, nx each) over xr and yr,
// coloured on [-vmax, vmax].
export function drawHeatmap(canvas, values, nx, ny, xr, yr, vmax, opts) {
  const { ctx, w, h } = prepare(canvas);
  const { X, Y, box } = axes(ctx, w, h, xr, yr, opts);
  if (!values) {
    message(ctx, box, opts.emptyText || 'No rule base yet.');
    return;
  }
  const img = new ImageData(nx, ny);
  for (let j = 0; j < ny; j++) {
    for (let i = 0; i < nx; i++) {
      const c = diverging(values[j * nx + i] / vmax);
      const o = 4 * ((ny - 1 - j) * nx + i); // image rows run top-down
      img.data[o] = c[0];
      img.data[o + 1] = c[1];
      img.data[o + 2] = c[2];
      img.data[o + 3] = 255;
    }
  }
  const tmp = document.createElement('canvas');
  tmp.width = nx;
  tmp.height = ny;
  tmp.getContext('2d').putImageData(img, 0, 0);
  ctx.imageSmoothingEnabled = false;
  ctx.drawImage(tmp, X(xr[0]), Y(yr[1]), box.w, box.h);
  ctx.strokeStyle = PALETTE.muted;
  ctx.strokeRect(box.x + 0.5, box.y + 0.5, box.w, box.h);
}

// The colour bar of drawHeatmap, horizontal, into its own small canvas.
export function drawColorBar(canvas, vmax, leftLabel, rightLabel) {
  const { ctx, w, h } = prepare(canvas);
  const bh = Math.max(6, h - 16);
  for (let x = 0; x < w; x++) {
    const c = diverging((x / (w - 1)) * 2 - 1);
    ctx.fillStyle = `rgb(${c[0]}, ${c[1]}, ${c[2]})`;
    ctx.fillRect(x, 0, 1, bh);
  }
  ctx.fillStyle = PALETTE.ink;
  ctx.textBaseline = 'top';
  ctx.textAlign = 'left';
  ctx.fillText(leftLabel, 0, bh + 2);
  ctx.textAlign = 'right';
  ctx.fillText(rightLabel, w, bh + 2);
  ctx.textAlign = 'center';
  ctx.fillText('0', w / 2, bh + 2);
}
