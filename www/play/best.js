// The visitor's best game per case (speeds and true goal) in localStorage: among
// invasions, the fewest goal changes m, then the largest terminal distance d. A stored
// value this page did not write (broken JSON, another format, impossible numbers) is
// ignored with a notice and replaced by the next best; without storage (a sandboxed
// embed) nothing is kept.

import { t } from '../lib/i18n.js';

const KEY = 'feint-best';
const FORMAT = 'feint-best';
const VERSION = 1;

/** Whether game `a` ({m, d}) beats `b`: fewer goal changes, then a larger distance. */
export function better(a, b) {
  return !b || a.m < b.m || (a.m === b.m && a.d > b.d);
}

const validEntry = (e) => !!e && typeof e === 'object' && Number.isInteger(e.m) && e.m >= 0 && e.m < 1000 && Number.isFinite(e.d) && e.d > 0 && Number.isFinite(e.t) && e.t >= 0;

/** The stored bests, or `{cases: {}, problem}` saying why the stored value is not used. */
function read() {
  let text;
  try {
    text = localStorage.getItem(KEY);
  } catch {
    return { cases: {}, storage: false };
  }
  if (text === null) return { cases: {} };
  let v;
  try {
    v = JSON.parse(text);
  } catch {
    return { cases: {}, problem: 'it is not JSON' };
  }
  if (!v || typeof v !== 'object' || v.format !== FORMAT || v.version !== VERSION) return { cases: {}, problem: `it is not a ${FORMAT} v${VERSION} record` };
  if (!v.cases || typeof v.cases !== 'object' || Array.isArray(v.cases)) return { cases: {}, problem: 'it has no cases' };
  const cases = {};
  for (const [k, e] of Object.entries(v.cases)) {
    if (!/^[a-z-]+-G[123]$/.test(k) || !validEntry(e)) return { cases: {}, problem: `its entry ${JSON.stringify(k.slice(0, 40))} is not a game` };
    cases[k] = { m: e.m, d: e.d, t: e.t };
  }
  return { cases };
}

/** `notify(lines)` shows a notice once, when a stored value is ignored. */
export function createBest(notify) {
  let told = false;
  function load() {
    const r = read();
    if (r.problem && !told) {
      told = true;
      notify([t('best.unreadable', { reason: r.problem })]);
    }
    return r;
  }
  const key = (speeds, goal) => `${speeds}-G${goal}`;
  return {
    /** The best invasion of a case, or null. */
    get(speeds, goal) {
      return load().cases[key(speeds, goal)] || null;
    },
    /** Check the stored value now (a notice if it is not usable). */
    check() {
      load();
    },
    /** Record a finished game; returns {best, isNew}. Only invasions count. */
    record(speeds, goal, game) {
      const r = load();
      const k = key(speeds, goal);
      const old = r.cases[k] || null;
      if (!game.invaded || !better(game, old)) return { best: old, isNew: false };
      const best = { m: game.m, d: game.d, t: game.t };
      r.cases[k] = best;
      try {
        localStorage.setItem(KEY, JSON.stringify({ format: FORMAT, version: VERSION, cases: r.cases }));
      } catch {
        /* no storage: the best lasts this page */
      }
      return { best, isNew: true };
    },
  };
}
