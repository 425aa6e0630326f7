// The visitor's game on the shipped fronts of its case (#pl-front-fig): the evolved
// fronts of input sets 1, 2 and 3 with the visitor's [m, 1/d] as a star, drawn by the
// charts' one front figure (www/lib/charts.js drawFront).

import { drawFront } from '../lib/charts.js';
import { PALETTE } from '../lib/palette.js';

// Input sets 1, 2, 3 (the figure's caption in index.html names these colours).
const COLOURS = [PALETTE.defender, PALETTE.trueGoal, PALETTE.fakeGoal];

/**
 * `fronts`: a case's three fronts (WebFronts' objectives per input set, [[m, 1/d], …]),
 * or null while they load; `summary` the visitor's finished game (www/play/source.js).
 */
export function createFrontFigure(figure, canvas) {
  function update(fronts, summary) {
    figure.hidden = false;
    const series = (fronts || []).map((objectives) => objectives.map(([f1, f2]) => ({ f1, f2 })));
    const o = summary && summary.objectives;
    drawFront(canvas, series, -1, {
      colours: COLOURS,
      mark: o ? { f1: o[0], f2: o[1] } : null,
      markMissing: 'You did not invade: no point on the front',
      emptyText: 'You did not invade: no point on the front',
    });
  }
  function hide() {
    figure.hidden = true;
  }
  return { update, hide };
}
