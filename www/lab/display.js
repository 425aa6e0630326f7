// What the evolve panel shows of a run: the status line and figures, the member select,
// and the two charts (the front over earlier fronts, the hypervolume per generation),
// all read from the panel's one state (`ui` in evolve.js): {status, view, selected, dirty}.

import { drawFront, drawLines, grouped } from '../lib/charts.js';
import { PALETTE } from '../lib/palette.js';
import { invades } from '../lib/core.js';
import { t, num } from '../lib/i18n.js';

/** "Equal, true goal G1, input set 1": a run's case in words. */
export function caseLabel(s) {
  return t('lab.case', { speeds: t(`speeds.${s.speeds}`), goal: `G${s.goal}`, input: s.input });
}

function memberLabel(m, k) {
  return !invades(m.f1) ? t('lab.member.none', { k: k + 1 }) : t('lab.member', { k: k + 1, m: m.f1, inverse: num(m.f2, 4), d: num(1 / m.f2, 2) });
}

export function createDisplay(el, data, ui, unsaved = () => false) {
  let hits = [];
  let chartFrames = 0;

  function describe() {
    const view = ui.view;
    if (!view) return t('lab.status.idle');
    const s = view.settings;
    const invading = view.members.filter((m) => invades(m.f1)).length;
    const hv = view.hv.length ? view.hv[view.hv.length - 1] : 0;
    const base = t('lab.status.base', { case: caseLabel(s), generation: view.generation, gens: s.gens, games: grouped(view.evaluations), size: view.members.length, invading, hv: num(hv, 4) });
    switch (ui.status) {
      case 'running':
      case 'paused':
      case 'stopped':
      case 'imported':
      case 'restored':
        return t(`lab.status.${ui.status}`, { base });
      case 'done':
        return t('lab.status.done', { base, time: num(view.wallS, 1), rate: grouped(view.evaluations / Math.max(view.wallS, 1e-9)) });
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
      [
        ui.status === 'running' || ui.status === 'paused'
          ? t('lab.stats.running', { rate: grouped(view.evalsPerS), workers: view.workers, time: num(view.wallS, 1) })
          : view.wallS
            ? t('lab.stats', { time: num(view.wallS, 1) })
            : '',
        unsaved() ? t('lab.stats.unsaved') : '',
      ]
        .filter(Boolean)
        .join(' · ');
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
      emptyText: view ? t('lab.front.none') : t('lab.front.idle'),
    });
    // The clickable points, [x, y, member] in CSS px of the canvas (for the e2e tests).
    el.front.dataset.points = JSON.stringify(hits.map((p) => [Math.round(p.x), Math.round(p.y), p.index]));
    const hv = view ? view.hv : [];
    const gens = view ? view.settings.gens : 10;
    drawLines(el.hv, [{ color: PALETTE.defender, points: hv.map((v, i) => [i + 1, v]) }], [1, Math.max(2, gens)], [0, Math.max(0.1, Math.min(1, Math.max(0, ...hv) * 1.15))], {
      xLabel: t('lab.hv.x'),
      yLabel: t('lab.hv.y'),
      emptyText: t('lab.hv.aria'),
    });
    chartFrames++;
    data.chartFrames = String(chartFrames);
  }

  return { updateText, fillMembers, redraw, hits: () => hits };
}
