// The page's wasm core (www/pkg/feint*, src/web/), loaded once for every panel of the
// main thread, and what the page reads from it before anything else: the game's
// constants and layouts (`fieldInfo()`, src/web/mod.rs), the trajectory row layout, and
// the scenario selects of index.html, which are filled from them rather than repeated;
// and the shipped rule bases, parsed once into handles (WebRuleBase, src/web/files.rs).

import init, { fieldInfo, WebRuleBase } from '../pkg/feint.js';
import { shippedLlp } from './assets.js';
import { mark, arrived } from './marks.js';

let loading = null;
let penalty = Infinity; // fieldInfo().penalty, once the core is loaded

/**
 * Whether objective `f` of a front member is an invading game's, that is below the capture
 * penalty (`fieldInfo().penalty`, docs/MODEL.md); meaningful once loadCore() resolved.
 */
export const invades = (f) => f < penalty;

/**
 * Resolves to the field info once the wasm is instantiated (one instantiation, whoever
 * asks first); rejects with the loader's error.
 */
export function loadCore() {
  if (!loading) {
    loading = init().then(() => {
      const at = arrived('pkg/feint_bg.wasm');
      if (at !== undefined) mark('wasm-fetched', at);
      const info = fieldInfo();
      mark('wasm-instantiated');
      info.ROW = rowLayout(info.row);
      penalty = info.penalty;
      return info;
    });
  }
  return loading;
}

// `info.row` names the columns of a trajectory row in order ('t', 'xI', …); the layout
// is {t: 0, xI: 1, …, LEN: 9}.
function rowLayout(columns) {
  const layout = { LEN: columns.length };
  columns.forEach((name, k) => {
    layout[name] = k;
  });
  return Object.freeze(layout);
}

/** "Equal (1.0 / 1.0)": a speed scenario of `info.speedScenarios` in words. */
export function speedsLabel(s) {
  return `${s.label} (${s.invader.toFixed(1)} / ${s.defender.toFixed(1)})`;
}

/**
 * Fill every `<select data-fill="speeds">` and `<select data-fill="goals">` of the page
 * from the core's scenarios and test goals, selecting its `data-selected` value. Options
 * already in the select (a goal select's "Random") stay after the filled ones.
 */
export function fillScenarioSelects(info) {
  const choices = {
    speeds: info.speedScenarios.map((s) => [s.name, speedsLabel(s)]),
    goals: info.goals.map(([x, y], k) => [String(k + 1), `G${k + 1} (${x}, ${y})`]),
  };
  for (const select of document.querySelectorAll('select[data-fill]')) {
    const list = choices[select.dataset.fill];
    if (!list || select.dataset.filled === 'true') continue;
    const extra = Array.from(select.options);
    select.replaceChildren(...list.map(([value, text]) => new Option(text, value)), ...extra);
    select.value = select.dataset.selected || list[0][0];
    select.dataset.filled = 'true';
  }
}

/** A select's value, or before it is filled, the value it will start with. */
export function initialValue(select) {
  return select.value || select.dataset.selected || '';
}

const ruleBases = new Map(); // speeds -> Promise<WebRuleBase>

/**
 * The shipped rule base of a speed scenario, parsed once by the core (a handle shared by
 * the page's field and the watch/play panel); rejects with a sentence saying why it
 * cannot be used. A failure is not kept, so the next call tries again.
 */
export function shippedRuleBase(speeds) {
  if (!ruleBases.has(speeds)) {
    const p = Promise.all([shippedLlp(speeds).then((t) => (mark('policies-fetched'), t)), loadCore()]).then(([text]) => {
      const rb = new WebRuleBase(text);
      mark('policies-parsed');
      if (rb.speeds !== speeds) throw new Error(`the rule-base file for ${speeds} speeds was trained for ${rb.speeds} speeds`);
      return rb;
    });
    p.catch(() => ruleBases.delete(speeds));
    ruleBases.set(speeds, p);
  }
  return ruleBases.get(speeds);
}
