// The front the watched invader comes from (#pl-watch-front-fig), the watched member
// ringed; clicking a point watches that member. A paper's-start front has two objectives,
// m and 1/d, drawn as they are. A robust front has three (docs/MODEL.md, "Evolving over
// many starts"); the chart draws its first two, the share of training starts not invaded
// against the mean goal changes of the invading games, and the caption says so. Members
// that never invade (the penalty) have no point.

import { prepare, axes, message, hit } from '../lib/charts.js';
import { PALETTE } from '../lib/palette.js';
import { invades } from '../lib/core.js';


const AXES = {
  paper: { x: 'f1: goal changes m', y: 'f2: 1 / terminal distance', xFmt: (v) => (Number.isInteger(v) ? String(v) : '') },
  robust: { x: 'f1: training starts not invaded', y: 'f2: mean m', xFmt: (v) => `${Math.round(100 * v)}%` },
};

/**
 * `figure` #pl-watch-front-fig, `canvas` its canvas, `caption` its figcaption; `pick(k)`
 * is called when the visitor clicks member k. Returns {show(front), hide()}, where
 * `front` = {kind: 'paper' | 'robust', objectives, selected, caption}.
 */
export function createWatchFront(figure, canvas, caption, pick) {
  let front = null;
  let hits = [];

  function draw() {
    if (!front || figure.hidden) return;
    const { ctx, w, h } = prepare(canvas);
    const ax = AXES[front.kind];
    const pts = front.objectives.map((o, k) => ({ x: o[0], y: o[1], k })).filter((p) => (front.kind === 'robust' ? p.x < 1 : invades(p.x)) && invades(p.y));
    const span = (vs, floor) => {
      const lo = Math.min(...vs);
      const hi = Math.max(...vs);
      const pad = 0.15 * Math.max(hi - lo, floor);
      return [Math.max(0, lo - pad), hi + pad];
    };
    const xr = pts.length ? (front.kind === 'robust' ? span(pts.map((p) => p.x), 0.1) : [0, Math.max(4, ...pts.map((p) => p.x)) * 1.08]) : [0, 1];
    const yr = pts.length ? span(pts.map((p) => p.y), 0.05) : [0, 1];
    const { X, Y, box } = axes(ctx, w, h, xr, yr, { xLabel: ax.x, yLabel: ax.y, xFormat: ax.xFmt });
    if (!pts.length) message(ctx, box, 'No member of this front invades.');
    const colour = front.kind === 'robust' ? PALETTE.trueGoal : PALETTE.invader;
    ctx.fillStyle = colour;
    hits = pts.map((p) => ({ x: X(p.x), y: Y(p.y), k: p.k }));
    // A front of many members (a robust one may have a hundred) in smaller, lighter dots.
    const many = hits.length > 40;
    ctx.globalAlpha = many ? 0.7 : 1;
    for (const p of hits) {
      ctx.beginPath();
      ctx.arc(p.x, p.y, many ? 2.5 : 4, 0, 2 * Math.PI);
      ctx.fill();
    }
    ctx.globalAlpha = 1;
    const sel = hits.find((p) => p.k === front.selected);
    if (sel) {
      ctx.strokeStyle = PALETTE.ink;
      ctx.lineWidth = 2;
      ctx.beginPath();
      ctx.arc(sel.x, sel.y, 7.5, 0, 2 * Math.PI);
      ctx.stroke();
    }
  }

  canvas.addEventListener('click', (e) => {
    const r = canvas.getBoundingClientRect();
    const best = hit(hits, e.clientX - r.left, e.clientY - r.top, 12);
    if (best && best.k !== front.selected) pick(best.k);
  });
  new ResizeObserver(draw).observe(canvas);

  function show(f) {
    front = f;
    figure.hidden = false;
    caption.textContent = f.caption;
    draw();
  }
  function hide() {
    front = null;
    hits = [];
    figure.hidden = true;
  }
  return { show, hide };
}
