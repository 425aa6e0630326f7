// Chapter 5, evolution finds feints: a short NSGA-II run (population 100, 40
// generations) in the Evolve panel's workers grows the front live here; a click on a
// point (or the member list and Watch) plays that policy on the field; the list also
// holds the invader that goes straight to G2, to compare. The try-it asks for a policy
// that invades with at least one goal change.

import { drawFront, hit } from '../lib/charts.js';
import { invades } from '../lib/core.js';
import { t, num } from '../lib/i18n.js';

const RUN = { speeds: 'superior-invader', goal: 2, input: 1, pop: 100, gens: 40, seed: 1 };

export default {
  get title() {
    return t('learn.evolution.title');
  },
  get html() {
    return t('learn.evolution.html');
  },
  enter(ctx) {
    let members = [];
    let status = 'idle';
    const button = document.createElement('button');
    button.type = 'button';
    button.id = 'learn-evolve';
    button.textContent = t('learn.evolution.button', { pop: RUN.pop, gens: RUN.gens });
    const line = document.createElement('p');
    line.className = 'learn-status';
    line.id = 'learn-evolve-status';
    line.textContent = t('common.notStarted');
    const canvas = document.createElement('canvas');
    canvas.id = 'learn-front';
    canvas.className = 'learn-front-chart';
    canvas.setAttribute('role', 'img');
    canvas.setAttribute('aria-label', t('learn.evolution.chart.aria'));
    const pick = document.createElement('label');
    pick.className = 'learn-pick';
    pick.textContent = `${t('learn.evolution.policy')} `;
    const select = document.createElement('select');
    select.id = 'learn-member';
    pick.append(select);
    const watchBtn = document.createElement('button');
    watchBtn.type = 'button';
    watchBtn.id = 'learn-watch';
    watchBtn.textContent = t('lab.watch');
    // The invader that goes straight to its goal, watchable before any run: no feint.
    const STRAIGHT = 'straight';
    const straight = () => new Option(t('learn.evolution.straight', { goal: `G${RUN.goal}` }), STRAIGHT);
    select.append(straight());
    let judgeStraight = false;
    const row = document.createElement('div');
    row.className = 'learn-row';
    row.append(pick, watchBtn);
    ctx.control.append(button, line, canvas, row);
    ctx.task(t('learn.evolution.task', { goal: `G${RUN.goal}` }));
    ctx.setView({ mode: 'watch', speeds: RUN.speeds, goal: RUN.goal, input: RUN.input, tier: '4' });

    let hits = [];
    let settings = RUN;
    const draw = () => {
      hits = drawFront(canvas, [members.map((m) => ({ f1: m.f1, f2: m.f2 }))], Number(select.value), { emptyText: status === 'idle' ? t('learn.evolution.empty.idle') : t('learn.evolution.empty.none') });
    };
    const fill = () => {
      const keep = select.value;
      select.replaceChildren(straight(), ...members.map((m, k) => new Option(!invades(m.f1) ? t('learn.evolution.member.none', { k }) : t('learn.evolution.member', { k, m: m.f1, inverse: num(m.f2, 4) }), String(k))));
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
      const label = !invades(m.f1) ? t('learn.evolution.label.none') : t('learn.evolution.label', { m: m.f1, inverse: num(m.f2, 4) });
      window.dispatchEvent(new CustomEvent('feint:watch', { detail: { speeds: settings.speeds, goal: settings.goal, input: settings.input, genes: m.genes, label, chapter: true } }));
      if (!invades(m.f1)) ctx.judge(false, t('learn.evolution.caught'));
      else if (m.f1 < 1) ctx.judge(false, t('learn.evolution.speed'));
      else ctx.judge(true, t('learn.evolution.yes', { count: m.f1, distance: num(1 / m.f2, 2) }));
    }
    function onFront(e) {
      const d = e.detail || {};
      settings = d.settings || settings;
      members = d.members || [];
      status = d.status || status;
      line.textContent = t(`learn.evolution.status.${status === 'done' || status === 'running' ? status : 'other'}`, { status, generation: d.generation, gens: d.gens, count: members.filter((m) => invades(m.f1)).length });
      fill();
      draw();
    }
    window.addEventListener('feint:front', onFront);
    button.addEventListener('click', () => {
      status = 'starting';
      line.textContent = t('learn.evolution.starting');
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
        if (src.outcome === 'invasion') ctx.judge(false, t('learn.evolution.straight.invades', { goal: `G${RUN.goal}` }));
        else ctx.judge(false, t('learn.evolution.straight.caught', { goal: `G${RUN.goal}` }));
      },
      leave() {
        window.removeEventListener('feint:front', onFront);
        resize.disconnect();
      },
    };
  },
};
