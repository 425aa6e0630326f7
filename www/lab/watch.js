// Watching a member of the Evolve panel's front in the playground: a click on a point of
// the front chart (#ev-front), or "Watch" with the member select (#ev-member), sends
// 'feint:watch' {speeds, goal, input, genes, label, objectives} (www/play/events.js
// replays it). On the panel's dataset: `watchCount`, the events sent.

import { hit } from '../lib/charts.js';
import { caseLabel } from './display.js';
import { invades } from '../lib/core.js';

/**
 * `el` holds the panel's controls, `data` its dataset, `ui` its state ({view, selected}); `hits()` the front
 * chart's points as drawn, `invalidate()` asks for a redraw (the ring moves).
 */
export function createWatch(el, data, ui, { hits, invalidate }) {
  let watchCount = 0;

  function watch(k) {
    const view = ui.view;
    if (!view || !view.members[k]) return;
    const m = view.members[k];
    const s = view.settings;
    ui.selected = k;
    el.member.value = String(k);
    invalidate();
    const label =
      !invades(m.f1)
        ? `Evolved HLP (no invasion), ${caseLabel(s)}, seed ${s.seed}`
        : `Evolved HLP: m = ${m.f1}, 1/d = ${m.f2.toFixed(4)}; ${caseLabel(s)}, seed ${s.seed}, generation ${view.generation}`;
    const detail = { speeds: s.speeds, goal: s.goal, input: s.input, genes: m.genes, label, objectives: [m.f1, m.f2] };
    watchCount++;
    data.watchCount = String(watchCount);
    window.dispatchEvent(new CustomEvent('feint:watch', { detail }));
  }

  const pointAt = (e) => {
    const r = el.front.getBoundingClientRect();
    return hit(hits(), e.clientX - r.left, e.clientY - r.top, 14);
  };
  el.front.addEventListener('click', (e) => {
    const p = pointAt(e);
    if (p) watch(p.index);
  });
  el.front.addEventListener('pointermove', (e) => {
    el.front.style.cursor = pointAt(e) ? 'pointer' : '';
  });
  el.watch.addEventListener('click', () => watch(Number(el.member.value)));
  el.member.addEventListener('change', () => {
    ui.selected = Number(el.member.value);
    invalidate();
  });
}
