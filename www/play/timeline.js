// The timeline under the watch/play field (paper Figs 8–13): goal 1–3 on the vertical
// axis over time, the invader's pretended goal (vermillion) and the defender's belief
// (purple, dashed), the outcome marked, a cursor at the row on screen; for a defender that
// keeps a posterior, a band around each goal's line as thick as its probability
// (www/play/posterior.js). Dragging it (or ← → on it) scrubs: `seek(k)` is asked to show
// row k.

import { PALETTE } from '../lib/palette.js';
import { drawPosteriorBand } from './posterior.js';
import { t, num } from '../lib/i18n.js';


/**
 * `state.source` is the game on screen (www/play/source.js); `seek(k)` shows row k.
 * Returns {update(k)}: redraw with row k under the cursor.
 */
export function createTimeline(canvas, state, seek) {
  const tl = canvas.getContext('2d');
  const steps = 1 / state.info.dt; // rows per second of game time

  // A live game scrubs only once it is over.
  const canScrub = () => state.source && !(state.source.live && !state.source.outcome);

  function geometry() {
    const src = state.source;
    const w = canvas.width;
    const h = canvas.height;
    const u = w / Math.max(canvas.getBoundingClientRect().width, 1);
    const left = 34 * u;
    const right = w - 12 * u;
    const tLast = src.at(src.count - 1, 't');
    // A live game's axis grows from 30 s, so the early steps are not squeezed.
    const tEnd = src.live ? Math.max(tLast, 30) : Math.max(tLast, 1);
    const X = (t) => left + ((right - left) * t) / tEnd;
    const Y = (g) => 10 * u + ((h - 30 * u) * (g - 1)) / 2;
    return { w, h, u, left, right, tEnd, tLast, X, Y };
  }

  function update(k) {
    const src = state.source;
    const r = canvas.getBoundingClientRect();
    const dpr = window.devicePixelRatio || 1;
    const pw = Math.round(r.width * dpr);
    const ph = Math.round(r.height * dpr);
    if (pw === 0 || !src) return;
    if (canvas.width !== pw || canvas.height !== ph) {
      canvas.width = pw;
      canvas.height = ph;
    }
    const { w, h, u, left, right, tLast, X, Y } = geometry();
    tl.setTransform(1, 0, 0, 1, 0, 0);
    tl.clearRect(0, 0, w, h);
    tl.fillStyle = PALETTE.field;
    tl.fillRect(0, 0, w, h);
    tl.font = `${Math.round(10 * u)}px system-ui, sans-serif`;
    tl.fillStyle = PALETTE.muted;
    tl.textAlign = 'right';
    tl.textBaseline = 'middle';
    tl.strokeStyle = PALETTE.grid;
    tl.lineWidth = u;
    for (let g = 1; g <= 3; g++) {
      tl.fillText(`G${g}`, left - 6 * u, Y(g));
      tl.beginPath();
      tl.moveTo(left, Y(g));
      tl.lineTo(right, Y(g));
      tl.stroke();
    }
    drawPosteriorBand(tl, src, { X, Y, reach: 0.45 * (Y(2) - Y(1)) });
    // A step line of one goal column over time, offset a little so the two stay apart.
    const series = (column, off, colour, dash) => {
      tl.save();
      tl.strokeStyle = colour;
      tl.lineWidth = 2.5 * u;
      tl.setLineDash(dash.map((d) => d * u));
      tl.beginPath();
      for (let j = 0; j < src.count; j++) {
        const x = X(src.at(j, 't'));
        const y = Y(src.at(j, column)) + off * u;
        if (j === 0) tl.moveTo(x, y);
        else {
          tl.lineTo(x, Y(src.at(j - 1, column)) + off * u);
          tl.lineTo(x, y);
        }
      }
      tl.stroke();
      tl.restore();
    };
    series('goal', -2, PALETTE.invader, []);
    series('belief', 3, PALETTE.belief, [5, 3]);
    // Time axis and the cursor.
    tl.fillStyle = PALETTE.muted;
    tl.textAlign = 'left';
    tl.textBaseline = 'bottom';
    tl.fillText(t('timeline.zero', { time: num(0) }), left, h - 2 * u);
    tl.textAlign = 'right';
    if (src.outcome) {
      tl.fillStyle = PALETTE.ink;
      tl.font = `600 ${Math.round(11 * u)}px system-ui, sans-serif`;
      tl.fillText(t(`timeline.end.${src.outcome}`, { time: num(tLast, 1) }), right, h - 2 * u);
      tl.strokeStyle = PALETTE.ink;
      tl.lineWidth = 2 * u;
      tl.beginPath();
      tl.moveTo(X(tLast), Y(1) - 6 * u);
      tl.lineTo(X(tLast), Y(3) + 6 * u);
      tl.stroke();
    }
    const xc = X(src.at(k, 't'));
    tl.strokeStyle = PALETTE.defender;
    tl.lineWidth = 1.5 * u;
    tl.beginPath();
    tl.moveTo(xc, 2 * u);
    tl.lineTo(xc, h - 16 * u);
    tl.stroke();
    canvas.setAttribute('aria-valuemax', String(Math.max(src.count - 1, 0)));
    canvas.setAttribute('aria-valuenow', String(k));
  }

  // Scrubbing: pointer down and drag (watch mode, or a finished game).
  let scrubbing = false;
  function scrubTo(clientX) {
    if (!canScrub()) return;
    const r = canvas.getBoundingClientRect();
    const { u, tEnd, left, right } = geometry();
    const x = (clientX - r.left) * u;
    const t = Math.max(0, Math.min(tEnd, ((x - left) / (right - left)) * tEnd));
    seek(Math.max(0, Math.min(state.source.count - 1, Math.round(t * steps))));
  }
  canvas.addEventListener('pointerdown', (e) => {
    scrubbing = true;
    try {
      canvas.setPointerCapture(e.pointerId);
    } catch {
      /* a synthetic pointer */
    }
    scrubTo(e.clientX);
  });
  canvas.addEventListener('pointermove', (e) => {
    if (scrubbing) scrubTo(e.clientX);
  });
  const endScrub = () => {
    scrubbing = false;
  };
  canvas.addEventListener('pointerup', endScrub);
  canvas.addEventListener('pointercancel', endScrub);
  canvas.addEventListener('keydown', (e) => {
    if (!canScrub()) return;
    if (e.key === 'ArrowLeft' || e.key === 'ArrowRight') {
      e.preventDefault();
      const k = Math.min(Math.floor(state.idx), state.source.count - 1);
      seek(Math.max(0, Math.min(state.source.count - 1, k + (e.key === 'ArrowLeft' ? -1 : 1))));
    }
  });

  return { update };
}
