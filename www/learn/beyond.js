// Chapter 6, beyond the paper: the same case in the three speed scenarios side by side,
// each the evolved invader's Table 3 game (computed by the core, drawn at its end). The
// try-it asks in which scenarios the evolved invader gets through, judged from the games
// shown.

import { watchGame } from '../pkg/feint.js';
import { createRenderer } from '../draw.js';
import { shippedRuleBase } from '../lib/core.js';
import { errorText } from '../lib/dom.js';
import { caseFronts } from '../play/load.js';

const GOAL = 2;
const INPUT = 1;
const SCENARIOS = [
  ['superior-defender', 'Faster defender'],
  ['equal', 'Equal speeds'],
  ['superior-invader', 'Faster invader'],
];

async function game(speeds) {
  const [rb, fronts] = await Promise.all([shippedRuleBase(speeds), caseFronts(speeds, GOAL)]);
  const k = fronts.selected(INPUT);
  const r = watchGame(rb, GOAL, INPUT, fronts.genes(INPUT, k));
  return { r, m: r.goalChanges, d: r.terminalDistance };
}

export default {
  title: 'Beyond the paper',
  html: `<p>How much deception does a case take? Here is the evolved invader's selected policy (the paper's Table 3) for G2 in each speed scenario, played to its end. Watch any of them on the big field.</p>
<p>Smarter defenders (that remember, or that weigh the race itself) and new starts are the open questions past the paper; the sandbox below lets you try any case.</p>`,
  enter(ctx) {
    const { info } = ctx;
    const grid = document.createElement('div');
    grid.className = 'learn-scenarios';
    const results = new Map();
    const ask = document.createElement('fieldset');
    ask.className = 'learn-choices';
    const legend = document.createElement('legend');
    legend.textContent = 'In which scenario does the evolved invader get through?';
    ask.append(legend);
    for (const [speeds, name] of SCENARIOS) {
      const fig = document.createElement('figure');
      const canvas = document.createElement('canvas');
      canvas.className = 'learn-mini';
      canvas.setAttribute('role', 'img');
      canvas.setAttribute('aria-label', `${name}: the evolved invader's game`);
      const cap = document.createElement('figcaption');
      cap.textContent = `${name}: loading…`;
      const watchBtn = document.createElement('button');
      watchBtn.type = 'button';
      watchBtn.className = 'secondary';
      watchBtn.textContent = 'Watch';
      watchBtn.setAttribute('aria-label', `Watch the ${name.toLowerCase()} game`);
      watchBtn.addEventListener('click', () => ctx.setView({ mode: 'watch', speeds, goal: GOAL, input: INPUT, tier: '4' }));
      fig.append(canvas, cap, watchBtn);
      grid.append(fig);
      const answer = document.createElement('button');
      answer.type = 'button';
      answer.className = 'secondary';
      answer.textContent = name;
      answer.dataset.speeds = speeds;
      answer.addEventListener('click', () => {
        if (results.size < SCENARIOS.length) return;
        const mine = results.get(speeds);
        if (mine.r.outcome === 'invasion') ctx.judge(true, `${name}: the feint (m = ${mine.m}) gets it to G2, ${mine.d.toFixed(2)} from the defender.`);
        else ctx.judge(false, `${name}: the evolved invader feints (m = ${mine.m}) and is still caught. Look at the words under the fields.`);
      });
      ask.append(answer);
      game(speeds).then(
        (g) => {
          results.set(speeds, g);
          const renderer = createRenderer(canvas);
          renderer.resize();
          const L = info.ROW.LEN;
          const rows = g.r.trajectory;
          const n = Math.floor(rows.length / L);
          const trail = { invader: new Float64Array(2 * n), defender: new Float64Array(2 * n), count: n };
          for (let k = 0; k < n; k++) {
            trail.invader[2 * k] = rows[k * L + info.ROW.xI];
            trail.invader[2 * k + 1] = rows[k * L + info.ROW.yI];
            trail.defender[2 * k] = rows[k * L + info.ROW.xD];
            trail.defender[2 * k + 1] = rows[k * L + info.ROW.yD];
          }
          const row = rows.slice((n - 1) * L, n * L);
          renderer.draw({ info, goals: info.goals, trueGoal: GOAL, row, trails: trail, time: row[info.ROW.t], outcome: g.r.outcome, pretend: true });
          cap.textContent = `${name}: ${g.r.outcome}, m = ${g.m}, d = ${g.d.toFixed(2)}`;
          cap.dataset.outcome = g.r.outcome;
        },
        (e) => {
          cap.textContent = `${name}: could not load (${errorText(e)})`;
        }
      );
    }
    ctx.control.append(grid, ask);
    ctx.task('Try it: compare the three games and answer below.');
    ctx.setView({ mode: 'watch', speeds: 'equal', goal: GOAL, input: INPUT, tier: '4' });
    return {};
  },
};
