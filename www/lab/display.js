// What the evolve panel shows of a run: the status line and figures, the member select,
// and the two charts (the front over earlier fronts, the hypervolume per generation),
// all read from the panel's one state (`ui` in evolve.js): {status, view, selected, dirty}.

import { drawFront, drawLines, grouped } from '../lib/charts.js';
import { PALETTE } from '../lib/palette.js';
import { invades } from '../lib/core.js';

/** "equal speeds, true goal G1, input set 1": a run's case in words. */
export function caseLabel(s) {
  return `${s.speeds} speeds, true goal G${s.goal}, input set ${s.input}`;
}

const capital = (t) => t.charAt(0).toUpperCase() + t.slice(1);

function memberLabel(m, k) {
  return !invades(m.f1) ? `#${k + 1}: no invasion (penalty)` : `#${k + 1}: m = ${m.f1}, 1/d = ${m.f2.toFixed(4)} (d = ${(1 / m.f2).toFixed(2)})`;
}

export function createDisplay(el, data, ui, unsaved = () => false) {
  let hits = [];
  let chartFrames = 0;

  function describe() {
    const view = ui.view;
    if (!view) return 'Not started. Choose a case and press Start.';
    const s = view.settings;
    const invading = view.members.filter((m) => invades(m.f1)).length;
    const hv = view.hv.length ? view.hv[view.hv.length - 1] : 0;
    const base = `${capital(caseLabel(s))}: generation ${view.generation} of ${s.gens}, ${grouped(view.evaluations)} games; front of ${view.members.length} (${invading} invading), hypervolume ${hv.toFixed(4)}.`;
    switch (ui.status) {
      case 'running':
        return `Evolving. ${base}`;
      case 'paused':
        return `Paused. ${base}`;
      case 'done':
        return `Done in ${view.wallS.toFixed(1)} s (${grouped(view.evaluations / Math.max(view.wallS, 1e-9))} games/s). ${base}`;
      case 'stopped':
        return `Stopped. ${base}`;
      case 'imported':
        return `Imported front. ${base}`;
      case 'restored':
        return `Last finished run (restored). ${base}`;
      default:
        return base;
    }
  }

  /** The status line, the progress bar, the figures and the dataset of the e2e contract. */
  function updateText() {
    el.status.textContent = describe();
    const view = ui.view;
    if (!view) return;
    el.progress.max = view.settings.gens;
    el.progress.value = view.generation;
    el.stats.textContent =
      (ui.status === 'running' || ui.status === 'paused'
        ? `${grouped(view.evalsPerS)} games/s on ${view.workers} workers · ${view.wallS.toFixed(1)} s of evaluation`
        : view.wallS
          ? `${view.wallS.toFixed(1)} s of evaluation`
          : '') + (unsaved() ? ' · this run is not saved: the browser’s storage refused it' : '');
    Object.assign(data, {
      generation: String(view.generation),
      gens: String(view.settings.gens),
      evaluations: String(view.evaluations),
      frontSize: String(view.members.length),
      wallS: String(view.wallS),
    });
  }

  function fillMembers() {
    const prev = el.member.value;
    const members = ui.view ? ui.view.members : [];
    el.member.replaceChildren(...members.map((m, k) => new Option(memberLabel(m, k), String(k))));
    if (prev && Number(prev) < el.member.options.length) el.member.value = prev;
    el.watch.disabled = el.member.options.length === 0;
  }

  /** Redraw both charts if something changed since the last frame. */
  function redraw() {
    if (!ui.dirty) return;
    ui.dirty = false;
    const view = ui.view;
    if (view) view.hvDrawn = view.hv.length;
    const fronts = view ? [...view.history, view.members] : [];
    hits = drawFront(el.front, fronts, ui.selected, {
      emptyText: view ? 'No member invades yet: every game so far ended in a capture or a timeout.' : 'Start a run to see its front.',
    });
    // The clickable points, [x, y, member] in CSS px of the canvas (for the e2e tests).
    el.front.dataset.points = JSON.stringify(hits.map((p) => [Math.round(p.x), Math.round(p.y), p.index]));
    const hv = view ? view.hv : [];
    const gens = view ? view.settings.gens : 10;
    drawLines(el.hv, [{ color: PALETTE.defender, points: hv.map((v, i) => [i + 1, v]) }], [1, Math.max(2, gens)], [0, Math.max(0.1, Math.min(1, Math.max(0, ...hv) * 1.15))], {
      xLabel: 'generation',
      yLabel: 'hypervolume',
      emptyText: 'Normalised hypervolume per generation.',
    });
    chartFrames++;
    data.chartFrames = String(chartFrames);
  }

  return { updateText, fillMembers, redraw, hits: () => hits };
}
