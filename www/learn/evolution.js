// Chapter 5, evolution finds feints: a short NSGA-II run (population 100, 40
// generations) in the Evolve panel's workers grows the front live here; a click on a
// point (or the member list and Watch) plays that policy on the field; the list also
// holds the invader that goes straight to G2, to compare. The try-it asks for a policy
// that invades with at least one goal change.

import { drawFront, hit } from '../lib/charts.js';
import { invades } from '../lib/core.js';

const RUN = { speeds: 'superior-invader', goal: 2, input: 1, pop: 100, gens: 40, seed: 1 };

export default {
  title: 'Evolution finds feints',
  html: `<p>Nobody wrote a feint by hand. NSGA-II, a genetic algorithm with two objectives, evolves the higher-level policy: fewer goal changes <var>m</var> (left) and a larger final distance <var>d</var> (lower: it plots 1/<var>d</var>). A capture costs a penalty far above any invader's on both, so only invaders make the front.</p>
<p>Each point is one policy. Run a short evolution (100 policies, 40 generations) right here and watch the front grow.</p>`,
  enter(ctx) {
    let members = [];
    let status = 'idle';
    const button = document.createElement('button');
    button.type = 'button';
    button.id = 'learn-evolve';
    button.textContent = 'Evolve (100 × 40)';
    const line = document.createElement('p');
    line.className = 'learn-status';
    line.id = 'learn-evolve-status';
    line.textContent = 'Not started.';
    const canvas = document.createElement('canvas');
    canvas.id = 'learn-front';
    canvas.className = 'learn-front-chart';
    canvas.setAttribute('role', 'img');
    canvas.setAttribute('aria-label', 'The front of the run: goal changes m against 1 / d; click a point to watch it');
    const pick = document.createElement('label');
    pick.className = 'learn-pick';
    pick.textContent = 'Policy ';
    const select = document.createElement('select');
    select.id = 'learn-member';
    pick.append(select);
    const watchBtn = document.createElement('button');
    watchBtn.type = 'button';
    watchBtn.id = 'learn-watch';
    watchBtn.textContent = 'Watch';
    // The invader that goes straight to its goal, watchable before any run: no feint.
    const STRAIGHT = 'straight';
    const straight = () => new Option(`Straight to G${RUN.goal} (no feint)`, STRAIGHT);
    select.append(straight());
    let judgeStraight = false;
    const row = document.createElement('div');
    row.className = 'learn-row';
    row.append(pick, watchBtn);
    ctx.control.append(button, line, canvas, row);
    ctx.task(`Try it: evolve, then click a point of the front (or pick a policy and press Watch) whose policy invades with at least one goal change. Compare it with the invader that goes straight to G${RUN.goal}.`);
    ctx.setView({ mode: 'watch', speeds: RUN.speeds, goal: RUN.goal, input: RUN.input, tier: '4' });

    let hits = [];
    let settings = RUN;
    const draw = () => {
      hits = drawFront(canvas, [members.map((m) => ({ f1: m.f1, f2: m.f2 }))], Number(select.value), { emptyText: status === 'idle' ? 'Press Evolve to start.' : 'No policy invades yet.' });
    };
    const fill = () => {
      const keep = select.value;
      select.replaceChildren(straight(), ...members.map((m, k) => new Option(!invades(m.f1) ? `#${k}: no invasion` : `#${k}: m = ${m.f1}, 1/d = ${m.f2.toFixed(4)}`, String(k))));
      if (keep === STRAIGHT || (keep && Number(keep) < members.length)) select.value = keep;
    };
    function watch(k) {
      if (k === STRAIGHT) {
        judgeStraight = true;
        ctx.setView({ mode: 'watch', speeds: RUN.speeds, goal: RUN.goal, input: 0, tier: '4' });
        return;
      }
      const m = members[k];
      if (!m) return;
      select.value = String(k);
      draw();
      const label = !invades(m.f1) ? 'Evolved here (no invasion)' : `Evolved here: m = ${m.f1}, 1/d = ${m.f2.toFixed(4)}`;
      window.dispatchEvent(new CustomEvent('feint:watch', { detail: { speeds: settings.speeds, goal: settings.goal, input: settings.input, genes: m.genes, label, chapter: true } }));
      if (!invades(m.f1)) ctx.judge(false, 'That policy is caught: it has no point on the front. Pick a point that is drawn.');
      else if (m.f1 < 1) ctx.judge(false, 'That policy goes straight to G2 (m = 0): it invades by speed, not by a feint. Pick one with m ≥ 1.');
      else ctx.judge(true, `This policy changes goal ${m.f1} times and ends ${(1 / m.f2).toFixed(2)} from the defender. Evolution found that feint by itself.`);
    }
    function onFront(e) {
      const d = e.detail || {};
      settings = d.settings || settings;
      members = d.members || [];
      status = d.status || status;
      line.textContent = `${status === 'done' ? 'Done' : status === 'running' ? 'Running' : status}: generation ${d.generation} of ${d.gens}, ${members.filter((m) => invades(m.f1)).length} invading policies on the front.`;
      fill();
      draw();
    }
    window.addEventListener('feint:front', onFront);
    button.addEventListener('click', () => {
      status = 'starting';
      line.textContent = 'Starting…';
      window.dispatchEvent(new CustomEvent('feint:evolve', { detail: RUN }));
    });
    canvas.addEventListener('click', (e) => {
      const r = canvas.getBoundingClientRect();
      const p = hit(hits, e.clientX - r.left, e.clientY - r.top, 14);
      if (p) watch(p.index);
    });
    watchBtn.addEventListener('click', () => watch(select.value === STRAIGHT ? STRAIGHT : Number(select.value)));
    const resize = new ResizeObserver(draw);
    resize.observe(canvas);
    return {
      started(src) {
        if (!judgeStraight) return;
        judgeStraight = false;
        if (src.outcome === 'invasion') ctx.judge(false, `Going straight to G${RUN.goal} invades by speed alone (m = 0): no feint. Pick a point of the front with m ≥ 1.`);
        else ctx.judge(false, `Going straight to G${RUN.goal}, the invader is caught: the defender reads where it heads. Evolve, then pick a point of the front with m ≥ 1.`);
      },
      leave() {
        window.removeEventListener('feint:front', onFront);
        resize.disconnect();
      },
    };
  },
};
