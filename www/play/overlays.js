// The watch/play panel's two overlays, each behind its checkbox: the optimal strategy
// from the current positions (#pl-optimal: dominance boundary and optimal capture point,
// optimalOverlay in src/web/play.rs) and the fuzzy rules firing at the instant on screen
// (#pl-rules: every controller's rule grid, RuleView in src/web/play.rs, drawn by
// www/play/rules.js).

import { optimalOverlay, RuleView } from '../pkg/feint.js';
import { errorText } from '../lib/dom.js';
import { hooks } from '../lib/hooks.js';
import { createRulesDrawer, parseFiring } from './rules.js';

export function createOverlays(el, state, { showError, changed }) {
  const data = el.panel.dataset;
  const R = state.info.ROW;
  const optimalBox = document.getElementById('pl-optimal');
  const rulesBox = document.getElementById('pl-rules');
  const rulesFig = document.getElementById('pl-rules-fig');
  const rulesDrawer = rulesFig ? createRulesDrawer(document.getElementById('pl-rules-map')) : null;
  let spec = null; // what RuleView explains: {rb, goal, input, genes, steer}
  let view = null; // the RuleView of spec, made when first drawn
  let tables = null;
  let last = null; // RuleView.at's flat array of the instant drawn (window.__feint.rules)

  for (const box of [optimalBox, rulesBox]) if (box) box.addEventListener('change', changed);

  /** The game on screen changed: its controllers are explained from now on. */
  function setGame(next) {
    spec = next;
    if (view) view.free();
    view = null;
    tables = null;
  }

  /** The optimal overlay for `row` (the flat array draw.js reads), or undefined when off. */
  function optimal(row) {
    if (!optimalBox || !optimalBox.checked) return undefined;
    const [gx, gy] = state.info.goals[state.trueGoal - 1];
    try {
      const o = optimalOverlay(state.view.speeds, row[R.xI], row[R.yI], row[R.xD], row[R.yD], gx, gy);
      data.optimal = Number.isFinite(o[1]) ? `${o[1].toFixed(2)},${o[2].toFixed(2)}` : 'invader-wins';
      return o;
    } catch {
      data.optimal = 'error';
      return undefined;
    }
  }

  /** Draw the rules firing at `row`, or hide the figure when the overlay is off. */
  function rules(row) {
    const on = !!(rulesBox && rulesBox.checked && rulesDrawer && spec);
    if (rulesFig) rulesFig.hidden = !on;
    if (!on) {
      delete data.rules;
      return;
    }
    try {
      if (!view) {
        view = new RuleView(spec.rb, spec.goal, spec.input, spec.genes);
        tables = [0, 1, 2].map((w) => view.table(w));
      }
      last = view.at(row);
      const ctrls = parseFiring(last);
      const panels = [
        { title: 'Invader LLP', kind: 'llp', k: state.info.llpK, table: tables[0], firing: ctrls[0], note: spec.steer ? 'not driving: you steer' : 'steers toward the pretended goal' },
        { title: 'Defender LLP', kind: 'llp', k: state.info.llpK, table: tables[1], firing: ctrls[1], note: 'steers to defend the believed goal' },
      ];
      if (ctrls[2]) panels.push({ title: `HLP (input set ${spec.input})`, kind: 'hlp', input: spec.input, k: state.info.hlpK, table: tables[2], firing: ctrls[2], note: 'picks the goal to pretend' });
      rulesDrawer.draw(panels);
      data.rules = ctrls.map((c) => c.rules.length).join(',');
    } catch (e) {
      data.rules = 'error';
      showError(`Could not explain the rules: ${errorText(e)}`);
    }
  }

  hooks.rules = () => (last ? Array.from(last) : null);

  return { setGame, optimal, rules };
}
