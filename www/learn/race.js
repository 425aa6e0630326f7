// Chapter 1, the race: the visitor steers the invader to G1 at equal speeds; the learned
// defender reads the heading and usually wins. The game waits for the first input.

import { t, num } from '../lib/i18n.js';

export default {
  get title() {
    return t('learn.race.title');
  },
  get html() {
    return t('learn.race.html');
  },
  enter(ctx) {
    ctx.setView({ mode: 'steer', speeds: 'equal', goal: 1, tier: '1' });
    ctx.task(t('learn.race.task'));
    return {
      ended(game) {
        if (game.outcome === 'invasion') ctx.judge(true, t('learn.race.invasion', { time: num(game.t, 1) }));
        else if (game.outcome === 'capture') ctx.judge(false, t('learn.race.capture', { time: num(game.t, 1) }));
        else ctx.judge(false, t('learn.race.timeout'));
      },
    };
  },
};
