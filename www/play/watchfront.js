// The front the watched invader comes from (#pl-watch-front-fig), the watched member
// ringed; clicking a point watches that member. A paper's-start front has two objectives,
// m and 1/d, drawn as they are. A robust front has three (docs/MODEL.md, "Evolving over
// many starts"); the chart draws its first two, the share of training starts not invaded
// against the mean goal changes of the invading games, and the caption says so. Members
// that never invade (the penalty) have no point.

import { prepare, ticks } from '../evolve/charts.js';
import { PALETTE } from '../lib/palette.js';
import { t, num } from '../lib/i18n.js';

const PENALTY = 1000;
const PAD = { l: 46, r: 20, t: 10, b: 32 };

const AXES = {
  paper: { x: 'watchfront.paper.x', y: 'watchfront.paper.y', xFmt: (v) => (Number.isInteger(v) ? num(v) : '') },
  robust: { x: 'watchfront.robust.x', y: 'watchfront.robust.y', xFmt: (v) => t('common.percent', { value: Math.round(100 * v) }) },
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
    const pts = front.objectives.map((o, k) => ({ x: o[0], y: o[1], k })).filter((p) => p.x < (front.kind === 'robust' ? 1 : PENALTY) && p.y < PENALTY);
    const box = { x: PAD.l, y: PAD.t, w: Math.max(10, w - PAD.l - PAD.r), h: Math.max(10, h - PAD.t - PAD.b) };
    const span = (vs, floor) => {
      const lo = Math.min(...vs);
      const hi = Math.max(...vs);
      const pad = 0.15 * Math.max(hi - lo, floor);
      return [Math.max(0, lo - pad), hi + pad];
    };
    const xr = pts.length ? (front.kind === 'robust' ? span(pts.map((p) => p.x), 0.1) : [0, Math.max(4, ...pts.map((p) => p.x)) * 1.08]) : [0, 1];
    const yr = pts.length ? span(pts.map((p) => p.y), 0.05) : [0, 1];
    const X = (v) => box.x + ((v - xr[0]) / (xr[1] - xr[0])) * box.w;
    const Y = (v) => box.y + box.h - ((v - yr[0]) / (yr[1] - yr[0])) * box.h;
    ctx.lineWidth = 1;
    ctx.strokeStyle = PALETTE.grid;
    ctx.fillStyle = PALETTE.muted;
    ctx.textAlign = 'center';
    ctx.textBaseline = 'top';
    for (const v of ticks(xr[0], xr[1], Math.max(2, Math.floor(box.w / 60)))) {
      const x = Math.round(X(v)) + 0.5;
      ctx.beginPath();
      ctx.moveTo(x, box.y);
      ctx.lineTo(x, box.y + box.h);
      ctx.stroke();
      ctx.fillText(ax.xFmt(v), x, box.y + box.h + 3);
    }
    ctx.textAlign = 'right';
    ctx.textBaseline = 'middle';
    for (const v of ticks(yr[0], yr[1], Math.max(2, Math.floor(box.h / 36)))) {
      const y = Math.round(Y(v)) + 0.5;
      ctx.beginPath();
      ctx.moveTo(box.x, y);
      ctx.lineTo(box.x + box.w, y);
      ctx.stroke();
      ctx.fillText(String(+v.toPrecision(3)), box.x - 4, y);
    }
    ctx.strokeStyle = PALETTE.muted;
    ctx.strokeRect(box.x + 0.5, box.y + 0.5, box.w, box.h);
    ctx.fillStyle = PALETTE.ink;
    ctx.textAlign = 'center';
    ctx.textBaseline = 'bottom';
    ctx.fillText(t(ax.x), box.x + box.w / 2, h - 1);
    ctx.save();
    ctx.translate(10, box.y + box.h / 2);
    ctx.rotate(-Math.PI / 2);
    ctx.textBaseline = 'middle';
    ctx.fillText(t(ax.y), 0, 0);
    ctx.restore();
    if (!pts.length) {
      ctx.fillStyle = PALETTE.muted;
      ctx.textBaseline = 'middle';
      ctx.fillText(t('watchfront.none'), box.x + box.w / 2, box.y + box.h / 2);
    }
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
    const x = e.clientX - r.left;
    const y = e.clientY - r.top;
    let best = null;
    let bestD = 12 * 12;
    for (const p of hits) {
      const d = (p.x - x) ** 2 + (p.y - y) ** 2;
      if (d <= bestD) [best, bestD] = [p, d];
    }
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
