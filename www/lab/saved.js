// The evolve run kept in localStorage, so that it survives a reload: the core's complete
// optimiser state with packed genes (WebEvolve::checkpoint, about 650 KB at population
// 1000), the LLP file it runs with, a small meta record for the resume offer, and the
// last finished run's front (shown again on the next visit).

import { errorText } from '../lib/dom.js';
import { hooks } from '../lib/hooks.js';
import { checkSavedRun } from '../pkg/feint.js';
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

/**
 * `el` holds the panel's offer and stats elements; `data` is the panel's dataset;
 * `notice(text)` shows a sentence in the panel's error box.
 */
export function createSaved(el, data, notice) {
  let broken = false; // the storage refused a checkpoint: this run is not saved
  let checked = null; // the last stored triple found to be one run, and its record

  /**
   * The saved run's meta record, checked by the core against its checkpoint and LLP file
   * (checkSavedRun, src/experiment/saved_run.rs), or null when there is none. A damaged,
   * incomplete or mismatched saved run is discarded with a notice, so the panel starts
   * whatever localStorage holds and never offers one run to resume another.
   */
  function meta() {
    const ls = storage();
    if (!ls) return null;
    let parts;
    try {
      parts = [KEYS.meta, KEYS.checkpoint, KEYS.llp].map((k) => ls.getItem(k));
    } catch {
      return null; // storage that cannot be read holds no saved run
    }
    const held = parts.filter((t) => t !== null).length;
    if (held === 0) return null;
    // The checkpoint is large: check a stored triple once, not at every question.
    const [text, checkpoint, llp] = parts;
    if (checked && checked.text === text && checked.checkpoint === checkpoint && checked.llp === llp) return checked.meta;
    try {
      if (held < 3) throw new Error('part of it is missing');
      const m = checkSavedRun(text, checkpoint, llp);
      checked = { text, checkpoint, llp, meta: m };
      return m;
    } catch (e) {
      checked = null;
      discard(e);
      return null;
    }
  }

  /** Drop a damaged saved run (or only `key`), saying so. */
  function discard(e, key) {
    if (key) {
      try {
        storage().removeItem(key);
      } catch {
        /* nothing more to do */
      }
    } else forget();
    data.savedDiscarded = errorText(e);
    notice(`A saved run could not be read and was discarded: ${errorText(e)}`);
  }

  function forget() {
    const ls = storage();
    if (!ls) return;
    try {
      ls.removeItem(KEYS.checkpoint);
      ls.removeItem(KEYS.llp);
      ls.removeItem(KEYS.meta);
    } catch {
      /* storage that refuses even this holds nothing we can use */
    }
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
      const saves = (hooks.evolveSaves = hooks.evolveSaves || []);
      if (saves.length < 5000) saves.push([Math.round(t), Math.round(ms), m.text.length]);
      data.savedGeneration = String(m.generation);
    } catch (e) {
      broken = true;
      data.saveRefused = errorText(e);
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

  /** Whether the storage refused this run's checkpoints (the run goes on, unsaved). */
  const isBroken = () => broken;

  return { forget, discard, begin, save, offer, resumable, keepFront, keptFront, isBroken };
}
