// The evolve run kept in localStorage, so that it survives a reload: the core's complete
// optimiser state with packed genes (WebEvolve::checkpoint, about 650 KB at population
// 1000), the LLP file it runs with, a small meta record for the resume offer, and the
// last finished run's front (shown again on the next visit).

import { errorText } from '../lib/dom.js';
import { caseLabel } from './display.js';

export const KEYS = {
  checkpoint: 'feint.evolve.v1.checkpoint',
  llp: 'feint.evolve.v1.llp',
  meta: 'feint.evolve.v1.meta',
  front: 'feint.evolve.v1.front',
};

function storage() {
  try {
    return window.localStorage;
  } catch {
    return null; // disabled storage (some privacy modes)
  }
}

/** `el` holds the panel's offer and stats elements; `data` is the panel's dataset. */
export function createSaved(el, data) {
  let broken = false; // the storage refused a checkpoint: this run is not saved

  /** The saved run's meta record, or null when there is no complete saved run. */
  function meta() {
    const ls = storage();
    if (!ls) return null;
    try {
      const m = JSON.parse(ls.getItem(KEYS.meta) || 'null');
      if (m && m.v === 1 && ls.getItem(KEYS.checkpoint) !== null && ls.getItem(KEYS.llp) !== null) return m;
    } catch {
      /* a damaged entry is no saved run */
    }
    return null;
  }

  function forget() {
    const ls = storage();
    if (!ls) return;
    ls.removeItem(KEYS.checkpoint);
    ls.removeItem(KEYS.llp);
    ls.removeItem(KEYS.meta);
    delete data.savedGeneration;
  }

  /** A new run is being saved from now on. */
  function begin() {
    broken = false;
  }

  /** Keep a checkpoint message of the coordinator, run with the LLP file `llp`. */
  function save(m, llp) {
    const ls = storage();
    if (!ls || broken) return;
    try {
      const t = performance.now();
      ls.setItem(KEYS.checkpoint, m.text);
      if (m.generation === 0 || ls.getItem(KEYS.llp) !== llp) ls.setItem(KEYS.llp, llp);
      ls.setItem(KEYS.meta, JSON.stringify({ v: 1, settings: m.settings, generation: m.generation, gens: m.gens, savedAt: Date.now() }));
      const ms = performance.now() - t;
      const saves = (window.__evSaves = window.__evSaves || []);
      if (saves.length < 5000) saves.push([Math.round(t), Math.round(ms), m.text.length]);
      data.savedGeneration = String(m.generation);
    } catch (e) {
      broken = true;
      forget();
      el.stats.textContent = `This run is not saved: the browser's storage refused it (${errorText(e)}).`;
    }
  }

  /** Offer to resume the saved run, if there is one. */
  function offer() {
    const m = meta();
    el.offer.hidden = !m;
    if (m) el.offerText.textContent = `A run was saved at generation ${m.generation} of ${m.gens} (${caseLabel(m.settings)}, population ${m.settings.pop}, seed ${m.settings.seed}).`;
  }

  /** The saved run to resume: {checkpoint, llp}, or null. */
  function resumable() {
    const ls = storage();
    if (!ls || !meta()) return null;
    return { checkpoint: ls.getItem(KEYS.checkpoint), llp: ls.getItem(KEYS.llp) };
  }

  /** Keep a finished run's front (the next visit shows it again). */
  function keepFront(json) {
    const ls = storage();
    try {
      if (ls) ls.setItem(KEYS.front, json);
    } catch {
      /* the front is still on screen and exportable */
    }
  }

  /** The last finished run's front, when no run is waiting to be resumed. */
  function keptFront() {
    const ls = storage();
    return ls && !meta() ? ls.getItem(KEYS.front) : null;
  }

  return { forget, begin, save, offer, resumable, keepFront, keptFront };
}
