// The end card of a game the visitor played (#pl-end over the field): invaded or caught,
// the goal changes m, the terminal distance d, the time, the case's best (best.js), and
// a way to watch the evolved invader play the same case.

import { t, num } from '../lib/i18n.js';

export function createEndCard(el, { again, watch }) {
  const card = document.getElementById('pl-end');
  const title = document.getElementById('pl-end-title');
  const stats = document.getElementById('pl-end-stats');
  const bestLine = document.getElementById('pl-end-best');
  const againBtn = document.getElementById('pl-end-again');
  const watchBtn = document.getElementById('pl-end-watch');
  againBtn.addEventListener('click', again);
  watchBtn.addEventListener('click', watch);

  /** `game` {outcome, m, d, t}; `best` the case's best invasion or null; `isNew`. */
  function show(game, best, isNew) {
    title.textContent = t(`end.title.${game.outcome}`);
    card.dataset.outcome = game.outcome;
    stats.textContent = t('end.stats', { m: game.m, d: num(game.d, 2), time: num(game.t, 1) });
    bestLine.textContent = isNew
      ? t('end.best.new')
      : best
        ? t('end.best', { m: best.m, d: num(best.d, 2) })
        : t('end.best.none');
    card.hidden = false;
    el.panel.dataset.endCard = game.outcome;
  }
  function hide() {
    card.hidden = true;
    delete el.panel.dataset.endCard;
  }
  return { show, hide, get shown() { return !card.hidden; }, focus: () => againBtn.focus() };
}
