// The end card of a game the visitor played (#pl-end over the field): invaded or caught,
// the goal changes m, the terminal distance d, the time, the case's best (best.js), and
// a way to watch the evolved invader play the same case.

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
    title.textContent = { invasion: 'Invaded! You reached your true goal.', capture: 'Caught: the defender got you.', timeout: 'Time is up: nobody won.' }[game.outcome];
    card.dataset.outcome = game.outcome;
    stats.textContent = `Goal changes m = ${game.m} · terminal distance d = ${game.d.toFixed(2)} · time ${game.t.toFixed(1)} s`;
    bestLine.textContent = isNew
      ? 'A new best for this case (fewest goal changes, then the largest distance).'
      : best
        ? `Your best invasion of this case: m = ${best.m}, d = ${best.d.toFixed(2)}.`
        : 'No invasion of this case yet: your best will be kept here.';
    card.hidden = false;
    el.panel.dataset.endCard = game.outcome;
  }
  function hide() {
    card.hidden = true;
    delete el.panel.dataset.endCard;
  }
  return { show, hide, get shown() { return !card.hidden; }, focus: () => againBtn.focus() };
}
