// Chapter 2, who can win: the game is paused at its start; the visitor drags either car
// (or moves it with the arrow keys) and the optimal overlay (the dominance boundary and
// the optimal capture point, computed by the core) follows, for each speed scenario.

import { optimalOverlay } from '../pkg/feint.js';
import { t } from '../lib/i18n.js';

const SCENARIOS = ['equal', 'superior-invader', 'superior-defender'];

export default {
  get title() {
    return t('learn.whoWins.title');
  },
  get html() {
    return t('learn.whoWins.html');
  },
  enter(ctx) {
    const { state, info } = ctx;
    let speeds = 'equal';
    let pose = null;
    const group = document.createElement('fieldset');
    group.className = 'learn-choices';
    const legend = document.createElement('legend');
    legend.textContent = t('common.speeds');
    group.append(legend);
    const show = () => ctx.setView({ mode: 'watch', speeds, goal: 1, input: 0, tier: '1', show: ['optimal'] });
    for (const value of SCENARIOS) {
      const text = t(`learn.whoWins.${value}`);
      const label = document.createElement('label');
      const radio = document.createElement('input');
      radio.type = 'radio';
      radio.name = 'learn-speeds';
      radio.value = value;
      radio.checked = value === speeds;
      radio.id = `learn-speeds-${value}`;
      radio.addEventListener('change', () => {
        speeds = value;
        show();
      });
      label.append(radio, ` ${text}`);
      group.append(label);
    }
    ctx.control.append(group);
    ctx.task(t('learn.whoWins.task'));
    ctx.drag(true);
    show();
    return {
      started() {
        ctx.setPlaying(false);
        if (pose) state.pose = pose;
      },
      dropped(p) {
        pose = p;
        const [gx, gy] = info.goals[0];
        let wins;
        try {
          wins = optimalOverlay(state.view.speeds, p.xI, p.yI, p.xD, p.yD, gx, gy)[0] === 1;
        } catch {
          return;
        }
        if (wins) ctx.judge(true, t('learn.whoWins.yes'));
        else ctx.judge(false, t('learn.whoWins.no'));
      },
    };
  },
};
