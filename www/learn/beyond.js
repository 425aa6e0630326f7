// Chapter 6, beyond the paper: the paper's evolved feint (its Table 3 policy for one
// case) replayed against each defender the core knows (docs/MODEL.md, "Defenders"), each
// game computed by the core. The try-it asks which defenders the feint no longer fools,
// judged from the games shown.

import { watchGame } from '../pkg/feint.js';
import { shippedRuleBase } from '../lib/core.js';
import { errorText } from '../lib/dom.js';
import { caseFronts } from '../lib/fronts.js';

const CASE = { speeds: 'superior-invader', goal: 2, input: 1 };

export default {
  title: 'Beyond the paper',
  html: `<p>The paper's defender believes whatever you approached fastest. Smarter defenders read intent differently: <em>smoothed</em> averages the approach over time, <em>Bayesian</em> keeps a probability for each goal, and <em>guard</em> reads no intent at all: it defends the goal it is closest to losing the race for.</p>
<p>Here is the feint evolved against the paper's defender (faster invader, true goal G2), played against each of them. Watch any of them on the field.</p>`,
  enter(ctx) {
    const { info } = ctx;
    const list = document.createElement('ul');
    list.className = 'learn-defenders';
    const ask = document.createElement('fieldset');
    ask.className = 'learn-choices';
    const legend = document.createElement('legend');
    legend.textContent = 'Which defender does the feint fail against?';
    ask.append(legend);
    const results = new Map();
    let genes = null;
    const watch = (d) =>
      ctx.setView({ mode: 'watch', ...CASE, tier: '4', defender: d.spec, custom: { ...CASE, genes, label: `The paper's feint against ${d.label}` } });
    const ready = Promise.all([shippedRuleBase(CASE.speeds), caseFronts(CASE.speeds, CASE.goal)]).then(([rb, fronts]) => {
      genes = fronts.genes(CASE.input, fronts.selected(CASE.input));
      return rb;
    });
    for (const d of info.defenders) {
      const item = document.createElement('li');
      const text = document.createElement('span');
      text.className = 'learn-defender-result';
      text.textContent = `${d.label}: …`;
      const watchBtn = document.createElement('button');
      watchBtn.type = 'button';
      watchBtn.className = 'secondary';
      watchBtn.textContent = 'Watch';
      watchBtn.setAttribute('aria-label', `Watch the feint against ${d.label}`);
      watchBtn.addEventListener('click', () => genes && watch(d));
      item.append(text, watchBtn);
      list.append(item);
      const answer = document.createElement('button');
      answer.type = 'button';
      answer.className = 'secondary';
      answer.textContent = d.label;
      answer.addEventListener('click', () => {
        const r = results.get(d.spec);
        if (!r) return;
        if (r.outcome !== 'invasion') ctx.judge(true, `Against ${d.label} the feint is ${r.outcome === 'capture' ? 'caught' : 'stopped'}: a defender that reads intent differently is not fooled the same way.`);
        else ctx.judge(false, `Against ${d.label} the feint still gets through (m = ${r.m}, d = ${r.d.toFixed(2)}). Look at the results above.`);
      });
      ask.append(answer);
      ready.then(
        (rb) => {
          const r = watchGame(rb, CASE.goal, CASE.input, genes, d.spec);
          results.set(d.spec, { outcome: r.outcome, m: r.goalChanges, d: r.terminalDistance });
          text.textContent = `${d.label}: ${r.outcome === 'invasion' ? 'fooled, the invader gets through' : r.outcome === 'capture' ? 'not fooled, it catches the invader' : 'nobody wins'} (m = ${r.goalChanges}, d = ${r.terminalDistance.toFixed(2)})`;
          item.dataset.outcome = r.outcome;
        },
        (e) => {
          text.textContent = `${d.label}: could not load (${errorText(e)})`;
        }
      );
    }
    ctx.control.append(list, ask);
    ctx.task('Try it: compare the games and answer below.');
    ctx.setView({ mode: 'watch', ...CASE, tier: '4', defender: info.defenders[0].spec });
    return {};
  },
};
