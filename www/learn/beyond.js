// Chapter 6, beyond the paper: the paper's evolved feint (its Table 3 policy for one
// case) replayed against each defender the core knows (docs/MODEL.md, "Defenders"), each
// game computed by the core. The try-it asks which defenders the feint no longer fools,
// judged from the games shown.

import { watchGame } from '../pkg/feint.js';
import { shippedRuleBase, defenderLabel } from '../lib/core.js';
import { errorText } from '../lib/dom.js';
import { caseFronts } from '../lib/fronts.js';
import { t, num } from '../lib/i18n.js';

const CASE = { speeds: 'superior-invader', goal: 2, input: 1 };

export default {
  get title() {
    return t('learn.beyond.title');
  },
  get html() {
    return t('learn.beyond.html');
  },
  enter(ctx) {
    const { info } = ctx;
    const list = document.createElement('ul');
    list.className = 'learn-defenders';
    const ask = document.createElement('fieldset');
    ask.className = 'learn-choices';
    const legend = document.createElement('legend');
    legend.textContent = t('learn.beyond.ask');
    ask.append(legend);
    const results = new Map();
    let genes = null;
    const watch = (d) =>
      ctx.setView({ mode: 'watch', ...CASE, tier: '4', defender: d.spec, custom: { ...CASE, genes, label: t('learn.beyond.label', { defender: defenderLabel(d) }) } });
    const ready = Promise.all([shippedRuleBase(CASE.speeds), caseFronts(CASE.speeds, CASE.goal)]).then(([rb, fronts]) => {
      genes = fronts.genes(CASE.input, fronts.selected(CASE.input));
      return rb;
    });
    for (const d of info.defenders) {
      const item = document.createElement('li');
      const text = document.createElement('span');
      text.className = 'learn-defender-result';
      text.textContent = t('learn.beyond.pending', { defender: defenderLabel(d) });
      const watchBtn = document.createElement('button');
      watchBtn.type = 'button';
      watchBtn.className = 'secondary';
      watchBtn.textContent = t('lab.watch');
      watchBtn.setAttribute('aria-label', t('learn.beyond.watch.aria', { defender: defenderLabel(d) }));
      watchBtn.addEventListener('click', () => genes && watch(d));
      item.append(text, watchBtn);
      list.append(item);
      const answer = document.createElement('button');
      answer.type = 'button';
      answer.className = 'secondary';
      answer.textContent = defenderLabel(d);
      answer.addEventListener('click', () => {
        const r = results.get(d.spec);
        if (!r) return;
        if (r.outcome !== 'invasion') ctx.judge(true, t(r.outcome === 'capture' ? 'learn.beyond.yes.caught' : 'learn.beyond.yes.stopped', { defender: defenderLabel(d) }));
        else ctx.judge(false, t('learn.beyond.no', { defender: defenderLabel(d), m: r.m, d: num(r.d, 2) }));
      });
      ask.append(answer);
      ready.then(
        (rb) => {
          const r = watchGame(rb, CASE.goal, CASE.input, genes, d.spec);
          results.set(d.spec, { outcome: r.outcome, m: r.goalChanges, d: r.terminalDistance });
          text.textContent = t(`learn.beyond.result.${r.outcome}`, { defender: defenderLabel(d), m: r.goalChanges, d: num(r.terminalDistance, 2) });
          item.dataset.outcome = r.outcome;
        },
        (e) => {
          text.textContent = t('learn.beyond.error', { defender: defenderLabel(d), reason: errorText(e) });
        }
      );
    }
    ctx.control.append(list, ask);
    ctx.task(t('learn.beyond.task'));
    ctx.setView({ mode: 'watch', ...CASE, tier: '4', defender: info.defenders[0].spec });
    return {};
  },
};
