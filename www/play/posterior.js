// The defender's posterior over the goals, for a belief model that keeps one (`bayes`,
// docs/MODEL.md, "Defenders"): three bars beside the field (#pl-posterior) at the row on
// screen, and a band on the timeline around each goal's line, as thick as that goal's
// probability over time. The numbers are the core's (watchGame's `posterior`, or
// PlayGame.posterior() step by step), kept per row by the source (www/play/source.js).

import { PALETTE } from '../lib/palette.js';

/**
 * `box` is #pl-posterior, holding one `.pl-post-bar` per goal (each with a `.pl-post-fill`
 * and a `.pl-post-value`). Returns {update(src, k)}: show row k of `src`, or hide the box
 * when the game's defender keeps no posterior.
 */
export function createPosteriorBars(box, panelData) {
  const bars = Array.from(box.querySelectorAll('.pl-post-bar'));
  let shown = { src: null, k: -1 };

  function update(src, k) {
    const p = src && src.posteriorAt(k);
    box.hidden = !p;
    if (!p) {
      delete panelData.posterior;
      shown = { src: null, k: -1 };
      return;
    }
    if (shown.src === src && shown.k === k) return;
    shown = { src, k };
    // The defender's belief at this row (the posterior's argmax after the first step).
    const best = src.at(k, 'belief') - 1;
    bars.forEach((bar, j) => {
      const v = j < p.length ? p[j] : 0;
      bar.style.setProperty('--p', String(v));
      bar.classList.toggle('pl-post-best', j === best);
      bar.querySelector('.pl-post-value').textContent = `${Math.round(100 * v)} %`;
      bar.setAttribute('aria-label', `G${j + 1}: probability ${v.toFixed(2)}`);
    });
    panelData.posterior = Array.from(p, (v) => v.toFixed(4)).join(',');
  }

  return { update };
}

/**
 * Draw the posterior band on the timeline's 2D context `tl`: around each goal's line
 * `Y(g)`, a band of half-height `p_g(t) * reach` from the first row to the last, in the
 * belief's colour. `X(t)` and `Y(g)` are the timeline's axes, `reach` the largest
 * half-height (half the gap between two goal lines).
 */
export function drawPosteriorBand(tl, src, { X, Y, reach }) {
  if (!src || !src.posteriorAt(0)) return;
  const n = src.posteriorAt(0).length;
  tl.save();
  tl.fillStyle = PALETTE.belief;
  tl.globalAlpha = 0.28;
  for (let g = 0; g < n; g++) {
    const y = Y(g + 1);
    tl.beginPath();
    for (let j = 0; j < src.count; j++) tl.lineTo(X(src.at(j, 't')), y - src.posteriorAt(j)[g] * reach);
    for (let j = src.count - 1; j >= 0; j--) tl.lineTo(X(src.at(j, 't')), y + src.posteriorAt(j)[g] * reach);
    tl.closePath();
    tl.fill();
  }
  tl.restore();
}
