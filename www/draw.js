// Rendering of the game field on a canvas. Pure drawing: no game logic, no DOM outside the
// canvas it is given. `main.js` and the watch/play panel own their games and call
// `renderer.draw(scene)` with a trajectory row of the core's layout.
//
// Colours: www/lib/palette.js, shared with the charts and the legends.

import { PALETTE } from './lib/palette.js';
import { t, num } from './lib/i18n.js';

// Room around the field for the axis labels, CSS px; toField() inverts the mapping. It
// stays here rather than in the core's fieldInfo(): it is a fact of this drawing, not of
// the model, and this file is the one place that maps field units to pixels and back.
const MARGIN_CSS = 22;

// Trails fade over this many seconds of game time, down to TRAIL_MIN_ALPHA.
const TRAIL_FADE_S = 40;
const TRAIL_MIN_ALPHA = 0.18;

/**
 * A renderer for one canvas. `resize()` matches the backing store to the element's size
 * in device pixels (sharp on high-DPI screens); `draw(scene)` paints a whole frame.
 *
 * scene = {
 *   info,        // fieldInfo() from the wasm: size, goalRadius, captureRadius, dt, ...
 *   goals,       // [[x, y], ...]
 *   trueGoal,    // 1-based, or 0 to hide which goal is true
 *   row,         // the state drawn: a trajectory row in the core's layout (info.ROW)
 *   trails,      // { invader: Float64Array-like [x0, y0, x1, y1, ...], defender: ..., count }
 *   time,        // game time, s
 *   outcome,     // undefined | 'capture' | 'invasion' | 'timeout'
 * }
 */
export function createRenderer(canvas) {
  const ctx = canvas.getContext('2d');
  if (!ctx) throw new Error('this browser gives no 2D canvas context');
  let cssSize = 0;
  let dpr = 1;

  function resize(entry) {
    dpr = window.devicePixelRatio || 1;
    let w;
    let pw;
    if (entry && entry.devicePixelContentBoxSize && entry.devicePixelContentBoxSize[0]) {
      pw = entry.devicePixelContentBoxSize[0].inlineSize;
      w = pw / dpr;
    } else {
      w = canvas.getBoundingClientRect().width;
      pw = Math.round(w * dpr);
    }
    cssSize = w;
    if (canvas.width !== pw || canvas.height !== pw) {
      canvas.width = pw;
      canvas.height = pw;
      return true;
    }
    return false;
  }

  function draw(scene) {
    const px = canvas.width;
    if (px === 0) return;
    const { info } = scene;
    const unit = px / Math.max(cssSize, 1); // device pixels per CSS pixel
    const margin = Math.round(MARGIN_CSS * unit);
    const s = (px - 2 * margin) / info.size; // device pixels per field unit
    const X = (x) => margin + x * s;
    const Y = (y) => px - margin - y * s;
    const lw = (cssPx) => cssPx * unit;

    ctx.setTransform(1, 0, 0, 1, 0, 0);
    ctx.clearRect(0, 0, px, px);
    drawField(ctx, info, X, Y, s, lw, unit);
    drawGoals(ctx, scene, X, Y, s, lw, unit);
    drawTrail(ctx, scene.trails.invader, scene.trails.count, scene, PALETTE.invader, X, Y, lw);
    drawTrail(ctx, scene.trails.defender, scene.trails.count, scene, PALETTE.defender, X, Y, lw);
    const f = scene.row;
    const R = scene.info.ROW;
    drawBelief(ctx, scene, X, Y, lw);
    if (scene.pretend) drawPretend(ctx, scene, X, Y, s, lw); // watch and play (www/play/)
    if (scene.optimal) drawOptimal(ctx, scene.optimal, X, Y, lw); // www/play/ overlay checkbox
    // Capture radius around the defender, to scale.
    ctx.save();
    ctx.setLineDash([lw(4), lw(3)]);
    ctx.strokeStyle = PALETTE.defender;
    ctx.lineWidth = lw(1.5);
    ctx.beginPath();
    ctx.arc(X(f[R.xD]), Y(f[R.yD]), Math.max(info.captureRadius * s, lw(3)), 0, 2 * Math.PI);
    ctx.stroke();
    ctx.restore();
    const carLen = Math.max(1.7 * s, lw(16));
    drawCar(ctx, X(f[R.xD]), Y(f[R.yD]), f[R.hD], carLen, PALETTE.defender, lw);
    drawCar(ctx, X(f[R.xI]), Y(f[R.yI]), f[R.hI], carLen, PALETTE.invader, lw);
    if (scene.outcome) drawOutcome(ctx, scene, X, Y, s, lw, unit, px);
  }

  // The field point [x, y] under a pointer at (clientX, clientY), for steering by pointer
  // and tapping goals: the inverse of draw()'s mapping.
  function toField(clientX, clientY, size) {
    const r = canvas.getBoundingClientRect();
    const s = (r.width - 2 * MARGIN_CSS) / size;
    return [(clientX - r.left - MARGIN_CSS) / s, (r.height - MARGIN_CSS - (clientY - r.top)) / s];
  }

  return { resize, draw, toField, get canvas() { return canvas; } };
}

function drawField(ctx, info, X, Y, s, lw, unit) {
  ctx.fillStyle = PALETTE.field;
  ctx.fillRect(X(0), Y(info.size), info.size * s, info.size * s);
  ctx.strokeStyle = PALETTE.grid;
  ctx.lineWidth = lw(1);
  ctx.beginPath();
  for (let v = 10; v < info.size; v += 10) {
    ctx.moveTo(X(v), Y(0));
    ctx.lineTo(X(v), Y(info.size));
    ctx.moveTo(X(0), Y(v));
    ctx.lineTo(X(info.size), Y(v));
  }
  ctx.stroke();
  ctx.strokeStyle = PALETTE.ink;
  ctx.lineWidth = lw(1.5);
  ctx.strokeRect(X(0), Y(info.size), info.size * s, info.size * s);
  ctx.fillStyle = PALETTE.muted;
  ctx.font = `${Math.round(10 * unit)}px system-ui, sans-serif`;
  ctx.textAlign = 'center';
  ctx.textBaseline = 'top';
  for (let v = 0; v <= info.size; v += 10) ctx.fillText(String(v), X(v), Y(0) + lw(4));
  ctx.textAlign = 'right';
  ctx.textBaseline = 'middle';
  for (let v = 0; v <= info.size; v += 10) ctx.fillText(String(v), X(0) - lw(4), Y(v));
}

function drawGoals(ctx, scene, X, Y, s, lw, unit) {
  const r = Math.max(scene.info.goalRadius * s, lw(4));
  scene.goals.forEach(([gx, gy], i) => {
    const isTrue = scene.trueGoal === i + 1;
    const colour = isTrue ? PALETTE.trueGoal : PALETTE.fakeGoal;
    ctx.save();
    ctx.globalAlpha = 0.3;
    ctx.fillStyle = colour;
    ctx.beginPath();
    ctx.arc(X(gx), Y(gy), r, 0, 2 * Math.PI);
    ctx.fill();
    ctx.restore();
    ctx.strokeStyle = colour;
    ctx.lineWidth = lw(isTrue ? 3 : 2);
    ctx.beginPath();
    ctx.arc(X(gx), Y(gy), r, 0, 2 * Math.PI);
    ctx.stroke();
    if (isTrue) {
      // A second ring: the true goal differs by shape as well as by colour.
      ctx.lineWidth = lw(1.5);
      ctx.beginPath();
      ctx.arc(X(gx), Y(gy), r + lw(5), 0, 2 * Math.PI);
      ctx.stroke();
    }
    ctx.fillStyle = colour;
    ctx.font = `600 ${Math.round(12 * unit)}px system-ui, sans-serif`;
    ctx.textAlign = 'left';
    ctx.textBaseline = 'bottom';
    ctx.fillText(isTrue ? t('field.trueGoal', { goal: `G${i + 1}` }) : `G${i + 1}`, X(gx) + r + lw(6), Y(gy) - lw(2));
  });
}

// Older segments are fainter: alpha falls with the game time since they were drawn.
function drawTrail(ctx, pts, count, scene, colour, X, Y, lw) {
  if (count < 2) return;
  const dt = scene.info.dt;
  const chunk = 8;
  ctx.save();
  ctx.strokeStyle = colour;
  ctx.lineWidth = lw(2);
  ctx.lineCap = 'round';
  ctx.lineJoin = 'round';
  for (let start = 0; start < count - 1; start += chunk) {
    const end = Math.min(start + chunk, count - 1);
    const age = (count - 1 - end) * dt;
    ctx.globalAlpha = Math.max(TRAIL_MIN_ALPHA, 1 - age / TRAIL_FADE_S) * 0.85;
    ctx.beginPath();
    ctx.moveTo(X(pts[2 * start]), Y(pts[2 * start + 1]));
    for (let k = start + 1; k <= end; k++) ctx.lineTo(X(pts[2 * k]), Y(pts[2 * k + 1]));
    ctx.stroke();
  }
  ctx.restore();
}

// The defender's belief (eq. 13): a dotted line to the goal it thinks the invader wants.
function drawBelief(ctx, scene, X, Y, lw) {
  const f = scene.row;
  const R = scene.info.ROW;
  const b = f[R.belief];
  const goal = scene.goals[b - 1];
  if (!goal) return;
  ctx.save();
  ctx.strokeStyle = PALETTE.belief;
  ctx.lineWidth = lw(1.5);
  ctx.setLineDash([lw(2), lw(4)]);
  ctx.beginPath();
  ctx.moveTo(X(f[R.xD]), Y(f[R.yD]));
  ctx.lineTo(X(goal[0]), Y(goal[1]));
  ctx.stroke();
  ctx.restore();
}

// Watch and play modes: the goal the invader pretends to head for (a dashed line in its
// colour and a ring) and a ring on the goal the defender believes in.
function drawPretend(ctx, scene, X, Y, s, lw) {
  const f = scene.row;
  const R = scene.info.ROW;
  const r = Math.max(scene.info.goalRadius * s, lw(4));
  const pretended = scene.goals[f[R.goal] - 1];
  const believed = scene.goals[f[R.belief] - 1];
  ctx.save();
  if (believed) {
    ctx.strokeStyle = PALETTE.belief;
    ctx.lineWidth = lw(3);
    ctx.beginPath();
    ctx.arc(X(believed[0]), Y(believed[1]), r + lw(13), 0, 2 * Math.PI);
    ctx.stroke();
  }
  if (pretended) {
    ctx.strokeStyle = PALETTE.invader;
    ctx.lineWidth = lw(2);
    ctx.setLineDash([lw(8), lw(5)]);
    ctx.beginPath();
    ctx.moveTo(X(f[R.xI]), Y(f[R.yI]));
    ctx.lineTo(X(pretended[0]), Y(pretended[1]));
    ctx.stroke();
    ctx.setLineDash([]);
    ctx.lineWidth = lw(2.5);
    ctx.beginPath();
    ctx.arc(X(pretended[0]), Y(pretended[1]), r + lw(9), 0, 2 * Math.PI);
    ctx.stroke();
  }
  ctx.restore();
}

// A car seen from above, nose along the heading (world frame, y up; the canvas y is down).
// The optimal-strategy overlay: `o` is optimalOverlay()'s flat array (src/web/play.rs):
// the dominance boundary (dotted) and the optimal capture point (a ringed cross).
function drawOptimal(ctx, o, X, Y, lw) {
  ctx.save();
  ctx.strokeStyle = PALETTE.ink;
  ctx.globalAlpha = 0.75;
  ctx.lineWidth = lw(1.4);
  ctx.setLineDash([lw(2), lw(3)]);
  let k = 4;
  for (let p = 0; p < o[3]; p++) {
    const n = o[k++];
    ctx.beginPath();
    for (let j = 0; j < n; j++, k += 2) {
      if (j === 0) ctx.moveTo(X(o[k]), Y(o[k + 1]));
      else ctx.lineTo(X(o[k]), Y(o[k + 1]));
    }
    ctx.stroke();
  }
  if (Number.isFinite(o[1])) {
    const x = X(o[1]);
    const y = Y(o[2]);
    const r = lw(6);
    ctx.setLineDash([]);
    ctx.lineWidth = lw(2);
    ctx.beginPath();
    ctx.moveTo(x - r, y - r);
    ctx.lineTo(x + r, y + r);
    ctx.moveTo(x - r, y + r);
    ctx.lineTo(x + r, y - r);
    ctx.arc(x, y, r * 1.3, 0, 2 * Math.PI);
    ctx.stroke();
  }
  ctx.restore();
}

function drawCar(ctx, x, y, heading, len, colour, lw) {
  const w = len * 0.55;
  ctx.save();
  ctx.translate(x, y);
  ctx.rotate(-heading);
  ctx.fillStyle = colour;
  ctx.strokeStyle = PALETTE.ink;
  ctx.lineWidth = lw(1.2);
  ctx.beginPath();
  ctx.moveTo(len * 0.55, 0); // nose
  ctx.lineTo(len * 0.25, -w / 2);
  ctx.lineTo(-len * 0.45, -w / 2);
  ctx.lineTo(-len * 0.45, w / 2);
  ctx.lineTo(len * 0.25, w / 2);
  ctx.closePath();
  ctx.fill();
  ctx.stroke();
  // Windscreen: shows which end is the front even when the car is small.
  ctx.fillStyle = 'rgba(255, 255, 255, 0.85)';
  ctx.beginPath();
  ctx.moveTo(len * 0.2, -w * 0.32);
  ctx.lineTo(len * 0.32, 0);
  ctx.lineTo(len * 0.2, w * 0.32);
  ctx.lineTo(len * 0.05, w * 0.32);
  ctx.lineTo(len * 0.05, -w * 0.32);
  ctx.closePath();
  ctx.fill();
  ctx.restore();
}

function drawOutcome(ctx, scene, X, Y, s, lw, unit, px) {
  const f = scene.row;
  const R = scene.info.ROW;
  const label = {
    capture: t('field.end.capture', { time: num(scene.time, 1) }),
    invasion: t('field.end.invasion', { goal: `G${scene.trueGoal}`, time: num(scene.time, 1) }),
    timeout: t('field.end.timeout', { time: num(scene.time, 1) }),
  }[scene.outcome];
  if (scene.outcome === 'capture') {
    // Mark the capture point (midway between the cars).
    const cx = X((f[R.xI] + f[R.xD]) / 2);
    const cy = Y((f[R.yI] + f[R.yD]) / 2);
    const r = lw(9);
    ctx.save();
    ctx.strokeStyle = PALETTE.ink;
    ctx.lineWidth = lw(2.5);
    ctx.beginPath();
    ctx.moveTo(cx - r, cy - r);
    ctx.lineTo(cx + r, cy + r);
    ctx.moveTo(cx + r, cy - r);
    ctx.lineTo(cx - r, cy + r);
    ctx.stroke();
    ctx.restore();
  }
  ctx.save();
  ctx.font = `600 ${Math.round(14 * unit)}px system-ui, sans-serif`;
  const tw = ctx.measureText(label).width;
  const bx = (px - tw) / 2 - lw(10);
  const by = lw(28);
  ctx.fillStyle = 'rgba(255, 255, 255, 0.92)';
  ctx.strokeStyle = PALETTE.ink;
  ctx.lineWidth = lw(1);
  ctx.fillRect(bx, by, tw + lw(20), lw(26));
  ctx.strokeRect(bx, by, tw + lw(20), lw(26));
  ctx.fillStyle = PALETTE.ink;
  ctx.textAlign = 'center';
  ctx.textBaseline = 'middle';
  ctx.fillText(label, px / 2, by + lw(13));
  ctx.restore();
}
