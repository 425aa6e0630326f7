// Where the watch/play panel's game starts: the paper's test start, a start drawn from a
// seeded distribution ("New start": `box:SEED`), or explicit poses
// (`xI,yI,hI,xD,yD,hD`, as a link or a dragged car gives them). The text is the one
// `feint play --start` reads; the core parses it (parseViewState for the link) and turns
// it into poses (resolveStart, src/web/starts.rs), so the page plays the native game.

import { resolveStart } from '../pkg/feint.js';
import { errorText } from '../lib/dom.js';

/** The distribution "New start" draws from. */
const NEW_START_DIST = 'box';

/**
 * `state.view.start` holds the start's text (null: the paper's). `restart()` starts the game
 * again, `notify(lines)` shows notices. Returns {poses(rb, goal, defender), label(),
 * fromPose(row, pose)}.
 */
export function createStart(el, state, { restart, notify }) {
  const data = el.panel.dataset;

  el.newStart.addEventListener('click', () => {
    state.view.start = `${NEW_START_DIST}:${1 + Math.floor(Math.random() * 2 ** 31)}`;
    restart();
  });
  el.paperStart.addEventListener('click', () => {
    state.view.start = null;
    restart();
  });

  /**
   * The poses `[xI, yI, hI, xD, yD, hD]` of the start in this case, or null for the
   * paper's; a start the core cannot use gets a notice and the paper's.
   */
  function poses(rb, goal, defender) {
    const text = state.view.start;
    data.start = text || 'paper';
    el.paperStart.disabled = !text;
    if (!text) return null;
    try {
      return resolveStart(text, rb, goal, defender);
    } catch (e) {
      notify([`The start ${text} cannot be used (${errorText(e)}); starting from the paper's start.`]);
      state.view.start = null;
      data.start = 'paper';
      el.paperStart.disabled = true;
      return null;
    }
  }

  /** The start in words, for the panel's info line. */
  function label(p) {
    if (!p) return 'From the paper\u2019s test start.';
    const f = (x) => x.toFixed(1);
    return `From the start ${state.view.start}: the invader at (${f(p[0])}, ${f(p[1])}), the defender at (${f(p[3])}, ${f(p[4])}).`;
  }

  /**
   * The start of a game whose cars stand as in `row` (a trajectory row, its headings kept)
   * but at the dragged positions `pose` ({xI, yI, xD, yD}), written with 3 decimals.
   */
  function fromPose(row, pose, R) {
    const n = (x) => String(Number(x.toFixed(3)));
    return [pose.xI, pose.yI, row[R.hI], pose.xD, pose.yD, row[R.hD]].map(n).join(',');
  }

  return { poses, label, fromPose };
}
