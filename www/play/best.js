// The visitor's best game per case (speeds and true goal) in localStorage: among
// invasions, the fewest goal changes m, then the largest terminal distance d. A stored
// value this page did not write (broken JSON, another format) is ignored with a notice
// and replaced by the next best; one bad entry (an unknown case, impossible numbers) is
// named in the notice and dropped alone, the other cases' bests kept; without storage (a
// sandboxed embed) nothing is kept.

import { t } from '../lib/i18n.js';

const KEY = 'feint-best';
const FORMAT = 'feint-best';
const VERSION = 1;

/** Whether game `a` ({m, d}) beats `b`: fewer goal changes, then a larger distance. */
export function better(a, b) {
  return !b || a.m < b.m || (a.m === b.m && a.d > b.d);
}

const validEntry = (e) => !!e && typeof e === 'object' && Number.isInteger(e.m) && e.m >= 0 && e.m < 1000 && Number.isFinite(e.d) && e.d > 0 && Number.isFinite(e.t) && e.t >= 0;

/** The stored bests, with `problem` saying why the stored value, or which entries of it, are not used. */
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
  const bad = [];
  for (const [k, e] of Object.entries(v.cases)) {
    if (/^[a-z-]+-G[123]$/.test(k) && validEntry(e)) cases[k] = { m: e.m, d: e.d, t: e.t };
    else bad.push(JSON.stringify(k.slice(0, 40)));
  }
  if (bad.length === 0) return { cases };
  const named = bad.slice(0, 3).join(', ') + (bad.length > 3 ? ` and ${bad.length - 3} more` : '');
  return { cases, dropped: bad.length, problem: `${bad.length === 1 ? 'its entry' : 'its entries'} ${named} ${bad.length === 1 ? 'is not a game' : 'are not games'}` };
}

/** `notify(lines)` shows a notice once, when a stored value is ignored. */
export function createBest(notify) {
  let told = false;
  function load() {
    const r = read();
    if (r.problem && !told) {
      told = true;
      notify([r.dropped ? t('best.partlyUnreadable', { reason: r.problem, count: r.dropped }) : t('best.unreadable', { reason: r.problem })]);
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
