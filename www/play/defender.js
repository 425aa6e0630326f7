// The watch/play panel's defender (#pl-defender): which belief model the defender uses
// (docs/MODEL.md, "Defenders"), and so which shipped fronts the watched invader comes
// from. The select is filled from the core's list (fieldInfo().defenders); a link may name
// other parameters (`defender=bayes:kappa=2`), which the core parses (parseViewState) and
// this module only offers as one more option. Values are the core's canonical strings,
// passed to watchGame and PlayGame as they are.

import { DEFENDER_FRONT_SPEEDS } from '../lib/assets.js';
import { defenderLabel } from '../lib/core.js';
import { t } from '../lib/i18n.js';

/**
 * `select` is #pl-defender, `info` the core's field info. Returns the panel's defender
 * controls: `value()`, `set(spec)` and `frontsFor(speeds)`.
 */
export function createDefender(select, info) {
  const known = info.defenders;
  const paper = known[0].spec;
  select.replaceChildren(...known.map((d) => new Option(t('defender.option', { label: defenderLabel(d), spec: d.spec }), d.spec)));
  select.value = paper;

  const find = (spec) => known.find((d) => d.spec === spec);

  /** Select `spec` (canonical), adding an option for parameters the list does not have. */
  function set(spec) {
    if (!Array.from(select.options).some((o) => o.value === spec)) {
      select.append(new Option(t('defender.fromLink', { spec }), spec));
    }
    select.value = spec;
  }

  /**
   * The fronts a watched invader of `speeds` comes from: those evolved against the chosen
   * defender when they are shipped, else the paper defender's. `{slug, spec, note}`: the
   * folder under policies/fronts/ ('' for the paper's), the defender they were evolved
   * against, and a sentence when they are not the chosen defender's.
   */
  function frontsFor(speeds) {
    const spec = select.value;
    const d = find(spec);
    if (spec === paper) return { slug: '', spec: paper, note: '' };
    if (d && DEFENDER_FRONT_SPEEDS.includes(speeds)) return { slug: d.slug, spec, note: '' };
    return {
      slug: '',
      spec: paper,
      note: t(d ? 'defender.noFronts.speeds' : 'defender.noFronts.params', { spec, speeds: t(`speeds.${speeds}`) }),
    };
  }

  return {
    value: () => select.value,
    set,
    frontsFor,
  };
}
